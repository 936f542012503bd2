#include "tools/csv_table.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>

#include "tools/yaml_errors.h"

namespace ltsim::tools {
namespace {

std::string error_of(const std::string& text) {
  try {
    const CsvTable table = CsvTable::parse(text, "log.csv");
    return "";
  } catch (const InputErrorException& e) {
    return e.what();
  }
}

TEST(CsvTableTest, ReadsColumnsByName) {
  // A byte order mark, CRLF line ends, blanks around fields and a blank line are all fine.
  const CsvTable table =
      CsvTable::parse("\xEF\xBB\xBFt_s, F1x_N\r\n0,1.5\r\n\r\n0.004 ,-2e3\r\n", "log.csv");
  EXPECT_EQ(table.row_count(), 2u);
  EXPECT_EQ(table.names(), (std::vector<std::string>{"t_s", "F1x_N"}));
  EXPECT_EQ(table.column("t_s"), (std::vector<double>{0.0, 0.004}));
  EXPECT_EQ(table.column("F1x_N"), (std::vector<double>{1.5, -2000.0}));
}

TEST(CsvTableTest, NullAndNanReadAsNaN) {
  const CsvTable table = CsvTable::parse("a,b\nnull,nan\n", "log.csv");
  EXPECT_TRUE(std::isnan(table.column("a")[0]));
  EXPECT_TRUE(std::isnan(table.column("b")[0]));
}

TEST(CsvTableTest, MissingColumnIsAnErrorAtTheHeaderWithASuggestion) {
  const CsvTable table = CsvTable::parse("t_s,F2x_N\n0,1\n", "run/log.csv");
  try {
    table.column("F2y_N");
    FAIL() << "expected an error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(std::string(e.what()),
              "run/log.csv:1:1: error: F2y_N: missing column (did you mean 'F2x_N'?)");
  }
}

TEST(CsvTableTest, BadNumberPointsAtItsLineAndColumn) {
  // Line 3, the field after "0.004," starts at character 7.
  EXPECT_EQ(error_of("t_s,F1x_N\n0,1\n0.004,1.2.3\n"),
            "log.csv:3:7: error: F1x_N: expected a number, got '1.2.3'");
  // An empty field: its column is where it would start.
  EXPECT_EQ(error_of("t_s,a\n1,\n"), "log.csv:2:3: error: a: expected a number, got ''");
}

TEST(CsvTableTest, WrongFieldCountPointsAtTheFirstMissingOrExtraField) {
  EXPECT_EQ(error_of("a,b,c\n1,2\n"),
            "log.csv:2:4: error: expected 3 fields as in the header, got 2");
  EXPECT_EQ(error_of("a,b\n1,2,33\n"),
            "log.csv:2:5: error: expected 2 fields as in the header, got 3");
}

TEST(CsvTableTest, BadHeaderIsRefused) {
  EXPECT_EQ(error_of("a,b,a\n"), "log.csv:1:5: error: a: column appears twice");
  EXPECT_EQ(error_of("a,,b\n"), "log.csv:1:3: error: empty column name");
  EXPECT_EQ(error_of(""), "log.csv:1:1: error: no header row");
}

TEST(CsvTableTest, MissingFileIsNamed) {
  try {
    CsvTable::read_file("/nonexistent/log.csv");
    FAIL() << "expected an error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/log.csv: error: cannot open file: " + std::string(std::strerror(ENOENT)));
  }
}

}  // namespace
}  // namespace ltsim::tools
