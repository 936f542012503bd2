#include "tools/scenario/csv_table.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "tools/scenario/yaml_errors.h"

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

// Row by row: the header first, then each row with its line (blank lines skipped); an error is
// thrown where it is met, after the rows before it were handed on.
TEST(ReadCsvRows, HandsOnTheHeaderThenEachRowAndStopsAtTheFirstError) {
  std::vector<std::string> names;
  std::vector<std::string> seen;
  const auto on_header = [&names](const std::vector<std::string>& header) { names = header; };
  std::vector<std::string> records;
  const auto on_row = [&](const CsvRow& row, std::string_view record) {
    EXPECT_EQ(names, (std::vector<std::string>{"a", "b"}));  // the header came first
    seen.push_back(std::to_string(row.line) + ":" + row.fields[0].text + "," + row.fields[1].text);
    records.emplace_back(record);
  };
  read_csv_rows("a,b\n1,2\n\n\"x,\ny\",3\r\n", "r.csv", on_header, on_row);
  EXPECT_EQ(seen, (std::vector<std::string>{"2:1,2", "4:x,\ny,3"}));
  // Each record's text as in the file, a quoted line end in it, without its own line end.
  EXPECT_EQ(records, (std::vector<std::string>{"1,2", "\"x,\ny\",3"}));
  records.clear();
  seen.clear();
  try {
    read_csv_rows("a,b\n1,2\n3\n4,5\n", "r.csv", on_header, on_row);
    ADD_FAILURE() << "no error";
  } catch (const InputErrorException& e) {
    EXPECT_STREQ(e.what(), "r.csv:3:2: error: expected 2 fields as in the header, got 1");
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"2:1,2"}));
}

TEST(CsvTableTest, MissingFileIsNamed) {
  try {
    CsvTable::read_file("/nonexistent/log.csv");
    FAIL() << "expected an error";
  } catch (const InputErrorException& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/log.csv: error: cannot open file: " + std::string(std::strerror(ENOENT)));
  }
}


// RFC 4180: a field with a comma, a quote or a line end is quoted, a quote inside it doubled.
TEST(CsvQuoting, FieldsAreQuotedOnlyWhenTheyNeedIt) {
  EXPECT_EQ(csv_field("plain_name=1.5"), "plain_name=1.5");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");  // blanks around an unquoted field are not kept
}

TEST(CsvQuoting, QuotedFieldsReadBackAsWritten) {
  const std::vector<std::string> texts{"a, b", "say \"hi\"", "two\r\nlines", " padded ", "", "x"};
  std::string header, row;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    header += (i ? "," : "") + std::string(1, static_cast<char>('a' + i));
    row += (i ? "," : "") + csv_field(texts[i]);
  }
  const CsvText csv = parse_csv_text(header + "\n" + row + "\nnext,1,2,3,4,5\n", "t.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  for (std::size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(csv.rows[0].fields[i].text, texts[i]) << i;
  EXPECT_EQ(csv.rows[0].line, 2);
  EXPECT_EQ(csv.rows[1].line, 4);  // the quoted line end counts as a line
  EXPECT_EQ(csv.rows[1].fields[0].text, "next");
}

TEST(CsvQuoting, BadQuotingIsAnErrorAtItsLineAndColumn) {
  EXPECT_EQ(error_of("a,b\n1,\"open\n"), "log.csv:2:3: error: quoted field has no closing quote");
  EXPECT_EQ(error_of("a,b\n1,\"x\"y\n"),
            "log.csv:2:6: error: text after a quoted field's closing quote (a quote inside a quoted field is "
            "written twice)");
  // A quoted number is a number.
  EXPECT_EQ(CsvTable::parse("a\n\"1.5\"\n", "log.csv").column("a"), std::vector<double>{1.5});
}

}  // namespace
}  // namespace ltsim::tools
