// history.csv of a results folder read back, for `macrocrash plot` and `macrocrash report`
// alike, so that both accept the same files and refuse the others with the same message. A run
// writes a header and rows of as many finite numbers, so anything else (a row cut short or too
// long, a cell that is no number, nan or inf) is a damaged file: HistoryFileError names its
// line and column.
#pragma once

#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace macrocrash::output {

// "FILE:LINE: ..." (line 1 the header), as the project's other input errors.
class HistoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Numbers by column rather than rows of strings: a long run's history is tens of megabytes of
// text, and a cell kept as a string costs several times its number.
class HistoryTable {
 public:
  std::vector<std::string> header;
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(const std::string& column) const { return index_.count(column) > 0; }
  // Throws std::out_of_range for a column the header does not have.
  const std::vector<double>& at(const std::string& column) const;

 private:
  friend HistoryTable read_history_file(const std::string& path);
  std::vector<std::vector<double>> columns_;  // in the header's order
  std::unordered_map<std::string, std::size_t> index_;
};

// Throws HistoryFileError (a file that cannot be read is "FILE: ...").
HistoryTable read_history_file(const std::string& path);

// The name a wall, barrier, part or rigid body has inside history.csv's column names
// (wall_<NAME>_force_kN ...): model::history_name, every ASCII character but a letter or digit
// made '_', UTF-8 characters kept.
std::string history_column_name(const std::string& name);

}  // namespace macrocrash::output
