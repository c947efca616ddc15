// Atomic output files; see atomic_file.hpp.
#include "macrocrash/output/atomic_file.hpp"

#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace macrocrash::output {

namespace {

std::filesystem::path temporary_for(const std::string& path) {
  const std::filesystem::path target(path);
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
}

}  // namespace

void write_files_atomically(const std::vector<FileContent>& files) {
  std::vector<std::filesystem::path> written;
  auto clean = [&] {
    std::error_code ec;
    for (const auto& t : written) std::filesystem::remove(t, ec);
  };
  for (const auto& f : files) {
    const auto tmp = temporary_for(f.path);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) written.push_back(tmp);
    out << f.content;
    out.flush();
    if (!out) {
      clean();
      throw std::runtime_error("cannot write " + f.path);
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    std::filesystem::rename(written[i], files[i].path, ec);
    if (ec) {
      clean();
      throw std::runtime_error("cannot write " + files[i].path + ": " + ec.message());
    }
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_files_atomically({{path, content}});
}

bool has_extension(const std::string& path, const std::vector<std::string>& extensions) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

}  // namespace macrocrash::output
