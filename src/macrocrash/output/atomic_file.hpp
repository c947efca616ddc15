// Writes an output file under a temporary name and renames it into place, so that a failed run
// never leaves a half-written or truncated file (architecture.md, "Errors and exit codes").
#pragma once

#include <string>
#include <vector>

namespace macrocrash::output {

// Throws std::runtime_error when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

// Several files: all are written under temporary names first, and renamed only when every one
// was written, so a failure leaves none of them.
struct FileContent {
  std::string path, content;
};
void write_files_atomically(const std::vector<FileContent>& files);

// Whether a path ends in one of the extensions (".svg"; letter case ignored): the commands that
// write one kind of file refuse other names, which could be a results folder's own files.
bool has_extension(const std::string& path, const std::vector<std::string>& extensions);

}  // namespace macrocrash::output
