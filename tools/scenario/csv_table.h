#pragma once
// A numeric CSV file with a header row (a run's log.csv), read by column name, and the RFC 4180
// reading and writing of CSV fields that every CSV file of ltsim uses. Bad input is an
// InputErrorException pointing at FILE:LINE:COL like every other loader. Same reading rules as
// `ltsim replay`'s input: a UTF-8 byte order mark is skipped, blank lines are skipped, blanks
// around fields are removed.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ltsim::tools {

// CSV as RFC 4180 writes it: a field holding a comma, a double quote, a line end or blanks at
// either end is quoted ("a ""b"", c"), everything else is written as it is.
std::string csv_field(std::string_view text);

// One comma-separated field of a line: blanks around it removed, a quoted field unquoted.
struct CsvField {
  std::string text;
  int column = 1;  // 1-based character column of the text (of the field when it is empty)
};
// An unterminated quote, or text after a closing quote, is an error at FILE:LINE:COL.
std::vector<CsvField> split_csv_line(std::string_view line, const std::string& file = "",
                                     int line_number = 0);

// The records of a CSV text after a UTF-8 byte order mark (spreadsheets write one), each without
// its line end (\n or \r\n), numbered by the line it starts on; a quoted field may hold line ends.
struct CsvLine {
  int number = 1;
  std::string_view text;
  bool blank() const;  // nothing but blanks
};
std::vector<CsvLine> csv_lines(std::string_view text);

// A CSV text's header and rows as text, every row with the header's number of fields (else an
// error at the first missing or extra field); blank lines are skipped. The header's names must be
// non-empty and distinct.
struct CsvRow {
  int line = 0;
  std::vector<CsvField> fields;
};
struct CsvText {
  std::vector<std::string> names;
  std::vector<CsvRow> rows;
};
CsvText parse_csv_text(std::string_view text, const std::string& file);
// The same reading without holding the rows: on_header gets the checked names, then on_row each
// row in turn with its record's text in `text` (a file too large to hold as fields). Errors as
// parse_csv_text's, thrown as they are met, so rows before one have been seen.
void read_csv_rows(std::string_view text, const std::string& file,
                   const std::function<void(const std::vector<std::string>&)>& on_header,
                   const std::function<void(const CsvRow&, std::string_view record)>& on_row);

class CsvTable {
 public:
  // Every field after the header must be a number; "null" (a non-finite value in ltsim's CSV
  // files), "nan" and "inf" read as NaN and infinity.
  static CsvTable read_file(const std::string& file);
  // `file` names the text in error messages.
  static CsvTable parse(std::string_view text, const std::string& file);
  // A table of values already in memory, one column per name, each with the same number of rows;
  // `file` names it in error messages.
  static CsvTable of_columns(const std::string& file, std::vector<std::string> names,
                             std::vector<std::vector<double>> columns);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t row_count() const { return row_count_; }

  // The column's values, one per row. A missing column is an error at the header (line 1)
  // naming the column, with the closest header name as a suggestion.
  const std::vector<double>& column(const std::string& name) const;

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t row_count_ = 0;
};

}  // namespace ltsim::tools
