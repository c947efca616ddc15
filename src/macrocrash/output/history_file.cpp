// history.csv read back; see history_file.hpp.
#include "macrocrash/output/history_file.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "macrocrash/model/model.hpp"

namespace macrocrash::output {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The cells of a line, split at every comma (a run's names and numbers hold none to quote).
void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

// A cell quoted in a message, cut short: the line stays one line of reasonable length.
std::string quoted(std::string_view cell) {
  std::string s(cell.substr(0, 24));
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return "'" + s + (cell.size() > 24 ? "...'" : "'");
}

}  // namespace

const std::vector<double>& HistoryTable::at(const std::string& column) const {
  const auto found = index_.find(column);
  if (found == index_.end()) throw std::out_of_range(column + ": no such column");
  return columns_[found->second];
}

HistoryTable read_history_file(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw HistoryFileError(path + ": a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw HistoryFileError(path + ": cannot read it");
  HistoryTable table;
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty())
    throw HistoryFileError(path + ":1: no header (an empty file)");
  std::vector<std::string_view> cells;
  split_cells(line, cells);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (cells[k].empty())
      throw HistoryFileError(fmt::format("{}:1: column {} has no name", path, k + 1));
    table.header.emplace_back(cells[k]);
    table.index_.emplace(table.header.back(), k);  // a repeated name: the first is found
  }
  table.columns_.resize(table.header.size());
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (trimmed(line).empty()) continue;  // no data in it to misread
    split_cells(line, cells);
    if (cells.size() != table.header.size())
      throw HistoryFileError(fmt::format(
          "{}:{}: {} values for the header's {} columns (a row cut short or run together: a "
          "damaged file)",
          path, number, cells.size(), table.header.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      std::string_view cell = cells[k];
      // from_chars takes no '+', which a hand-edited table may hold.
      if (cell.size() > 1 && cell.front() == '+' && cell[1] != '-') cell.remove_prefix(1);
      double value = 0;
      const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      const bool whole = end == cell.data() + cell.size();
      if (whole && error == std::errc::result_out_of_range)
        throw HistoryFileError(fmt::format(
            "{}:{}: {}: {} is beyond a double's range (a run writes none: a damaged file)", path,
            number, table.header[k], quoted(cells[k])));
      if (cell.empty() || error != std::errc() || !whole)
        throw HistoryFileError(fmt::format("{}:{}: {}: {} is not a number", path, number,
                                           table.header[k], quoted(cells[k])));
      if (!std::isfinite(value))
        throw HistoryFileError(
            fmt::format("{}:{}: {}: {} is not a finite number (a run writes none: a damaged file)",
                        path, number, table.header[k], quoted(cells[k])));
      table.columns_[k].push_back(value);
    }
  }
  return table;
}

std::string history_column_name(const std::string& name) {
  return model::history_name(name);
}

}  // namespace macrocrash::output
