// history.csv read back for plot and report: a run's table comes back as numbers by column, and
// every damage a full disk, an interrupted copy or a hand edit can do is refused with the file,
// the line and (for a cell) the column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "macrocrash/output/history_file.hpp"

namespace {

using macrocrash::output::history_column_name;
using macrocrash::output::HistoryFileError;
using macrocrash::output::read_history_file;

class HistoryFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("macrocrash-test-history." + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string file_with(const std::string& text) {
    const std::string path = (dir_ / "history.csv").string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // The message reading `text` fails with, or "" when it is read.
  std::string error_of(const std::string& text) {
    try {
      read_history_file(file_with(text));
    } catch (const HistoryFileError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

constexpr const char* kHeader = "time_ms,kinetic_J,internal_J\n";

TEST_F(HistoryFile, ReadsTheColumnsAsNumbers) {
  const auto h = read_history_file(file_with(std::string(kHeader) + "0,10,0\r\n0.5,4.5,-6e-3\n"));
  ASSERT_EQ(h.header.size(), 3u);
  ASSERT_EQ(h.rows(), 2u);
  EXPECT_EQ(h.at("kinetic_J"), (std::vector<double>{10, 4.5}));
  EXPECT_EQ(h.at("internal_J")[1], -6e-3);
  EXPECT_FALSE(h.has("wall_J"));
  EXPECT_THROW(h.at("wall_J"), std::out_of_range);
  // A last row without its newline is whole when it has every value.
  EXPECT_EQ(read_history_file(file_with(std::string(kHeader) + "0,1,2")).rows(), 1u);
  // The header only: the columns, no rows.
  const auto empty = read_history_file(file_with(kHeader));
  EXPECT_EQ(empty.rows(), 0u);
  EXPECT_TRUE(empty.at("time_ms").empty());
}

TEST_F(HistoryFile, RefusesRowsOfAnotherLength) {
  const std::string path = (dir_ / "history.csv").string();
  EXPECT_EQ(error_of(std::string(kHeader) + "0,10,0\n0.5,100\n"),
            path +
                ":3: 2 values for the header's 3 columns (a row cut short or run together: a "
                "damaged file)");
  EXPECT_TRUE(error_of(std::string(kHeader) + "0,10,0,7\n").starts_with(path + ":2: 4 values for"));
  // Cut in the middle of a row, as by a full disk.
  EXPECT_TRUE(
      error_of(std::string(kHeader) + "0,10,0\n0.5,9").starts_with(path + ":3: 2 values for"));
  // The line counts blank lines too, as an editor does.
  EXPECT_TRUE(error_of(std::string(kHeader) + "0,10,0\n\n1,2\n").starts_with(path + ":4:"));
}

TEST_F(HistoryFile, RefusesCellsThatAreNotFiniteNumbers) {
  const std::string path = (dir_ / "history.csv").string();
  EXPECT_EQ(error_of(std::string(kHeader) + "0,10,0\n0.5,abc,1\n"),
            path + ":3: kinetic_J: 'abc' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,,0\n"), path + ":2: kinetic_J: '' is not a number");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,1.5x,0\n"),
            path + ":2: kinetic_J: '1.5x' is not a number");
  EXPECT_EQ(
      error_of(std::string(kHeader) + "0,1,nan\n"),
      path + ":2: internal_J: 'nan' is not a finite number (a run writes none: a damaged file)");
  EXPECT_TRUE(error_of(std::string(kHeader) + "0,1,2\n1,-inf,2\n")
                  .starts_with(path + ":3: kinetic_J: '-inf' is not"));
  EXPECT_EQ(error_of(std::string(kHeader) + "0,1e400,0\n"),
            path +
                ":2: kinetic_J: '1e400' is beyond a double's range (a run writes none: a "
                "damaged file)");
}

TEST_F(HistoryFile, RefusesAFileWithoutAHeader) {
  const std::string path = (dir_ / "history.csv").string();
  EXPECT_EQ(error_of(""), path + ":1: no header (an empty file)");
  EXPECT_EQ(error_of("time_ms,,internal_J\n0,1,2\n"), path + ":1: column 2 has no name");
  std::filesystem::remove(path);
  std::filesystem::create_directory(path);
  EXPECT_EQ(error_of(""), path + ": a directory, not a file");
}

TEST(HistoryColumnName, KeepsLettersAndDigitsOnly) {
  EXPECT_EQ(history_column_name("w<&>\"'1"), "w_____1");
  EXPECT_EQ(history_column_name("B-pillar 2"), "B_pillar_2");
}

}  // namespace
