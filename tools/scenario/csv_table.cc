#include "tools/scenario/csv_table.h"

#include <algorithm>
#include <charconv>
#include <functional>
#include <limits>
#include <utility>

#include "tools/scenario/input_file.h"
#include "tools/scenario/yaml_errors.h"

namespace ltsim::tools {

namespace {

bool parse_double(std::string_view text, double* value) {
  if (text == "null") {  // how tools/harness/results.cc writes a non-finite value
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, *value);
  return error == std::errc() && stop == end && !text.empty();
}

}  // namespace

bool CsvLine::blank() const { return text.find_first_not_of(" \t") == std::string_view::npos; }

std::string csv_field(std::string_view text) {
  const bool plain = text.find_first_of(",\"\r\n") == std::string_view::npos &&
                     (text.empty() || (text.front() != ' ' && text.front() != '\t' && text.back() != ' ' &&
                                       text.back() != '\t'));
  if (plain) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<CsvLine> csv_lines(std::string_view text) {
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
  std::vector<CsvLine> lines;
  int number = 0;
  for (std::size_t start = 0; start < text.size();) {
    // A record ends at the first line end outside quotes; a doubled quote toggles twice.
    std::size_t end = start;
    bool quoted = false;
    int line_ends = 0;
    for (; end < text.size() && (quoted || text[end] != '\n'); ++end) {
      if (text[end] == '"') quoted = !quoted;
      if (text[end] == '\n') ++line_ends;
    }
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({++number, line});
    number += line_ends;
  }
  return lines;
}

std::vector<CsvField> split_csv_line(std::string_view line, const std::string& file, int line_number) {
  std::vector<CsvField> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t first = line.find_first_not_of(" \t", start);
    if (first != std::string_view::npos && line[first] == '"') {
      CsvField field{"", static_cast<int>(first + 1)};
      std::size_t i = first + 1;
      for (;; ++i) {
        if (i >= line.size()) {
          throw InputErrorException({file, line_number, field.column, "", "quoted field has no closing quote"});
        }
        if (line[i] != '"') {
          field.text += line[i];
        } else if (i + 1 < line.size() && line[i + 1] == '"') {
          field.text += '"';
          ++i;
        } else {
          break;
        }
      }
      const std::size_t after = line.find_first_not_of(" \t", i + 1);
      if (after != std::string_view::npos && line[after] != ',') {
        throw InputErrorException({file, line_number, static_cast<int>(after + 1), "",
                                   "text after a quoted field's closing quote (a quote inside a quoted field "
                                   "is written twice)"});
      }
      fields.push_back(std::move(field));
      if (after == std::string_view::npos) return fields;
      start = after + 1;
      continue;
    }
    const std::size_t end = line.find(',', start);
    std::string_view field = line.substr(start, end == std::string_view::npos ? end : end - start);
    first = field.find_first_not_of(" \t");
    const std::size_t last = field.find_last_not_of(" \t");
    const std::size_t offset = first == std::string_view::npos ? 0 : first;
    field = first == std::string_view::npos ? std::string_view() : field.substr(first, last - first + 1);
    fields.push_back({std::string(field), static_cast<int>(start + offset + 1)});
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

void read_csv_rows(std::string_view text, const std::string& file,
                   const std::function<void(const std::vector<std::string>&)>& on_header,
                   const std::function<void(const CsvRow&, std::string_view record)>& on_row) {
  std::vector<std::string> names;
  for (const CsvLine& csv_line : csv_lines(text)) {
    const std::string_view line = csv_line.text;
    const int line_number = csv_line.number;
    if (line_number == 1) {
      for (const CsvField& field : split_csv_line(line, file, 1)) {
        if (field.text.empty()) throw InputErrorException({file, 1, field.column, "", "empty column name"});
        if (std::find(names.begin(), names.end(), field.text) != names.end()) {
          throw InputErrorException({file, 1, field.column, field.text, "column appears twice"});
        }
        names.push_back(field.text);
      }
      if (!names.empty()) on_header(names);
      continue;
    }
    if (csv_line.blank()) continue;
    CsvRow row{line_number, split_csv_line(line, file, line_number)};
    if (row.fields.size() != names.size()) {
      const int column = row.fields.size() < names.size() ? static_cast<int>(line.size()) + 1
                                                          : row.fields[names.size()].column;
      throw InputErrorException({file, line_number, column, "",
                                 "expected " + std::to_string(names.size()) + " fields as in the header, got " +
                                     std::to_string(row.fields.size())});
    }
    on_row(row, line);
  }
  if (names.empty()) throw InputErrorException({file, 1, 1, "", "no header row"});
}

CsvText parse_csv_text(std::string_view text, const std::string& file) {
  CsvText table;
  read_csv_rows(
      text, file, [&table](const std::vector<std::string>& names) { table.names = names; },
      [&table](const CsvRow& row, std::string_view) { table.rows.push_back(row); });
  return table;
}

CsvTable CsvTable::read_file(const std::string& file) {
  return parse(read_input_file(file, kMaxCsvFileBytes), file);
}

CsvTable CsvTable::parse(std::string_view text, const std::string& file) {
  const CsvText csv = parse_csv_text(text, file);
  CsvTable table;
  table.file_ = file;
  table.names_ = csv.names;
  table.columns_.resize(table.names_.size());
  for (const CsvRow& row : csv.rows) {
    for (std::size_t i = 0; i < row.fields.size(); ++i) {
      double value = 0.0;
      if (!parse_double(row.fields[i].text, &value)) {
        throw InputErrorException({file, row.line, row.fields[i].column, table.names_[i],
                                   "expected a number, got '" + row.fields[i].text + "'"});
      }
      table.columns_[i].push_back(value);
    }
  }
  table.row_count_ = csv.rows.size();
  return table;
}

CsvTable CsvTable::of_columns(const std::string& file, std::vector<std::string> names,
                              std::vector<std::vector<double>> columns) {
  CsvTable table;
  table.file_ = file;
  table.row_count_ = columns.empty() ? 0 : columns.front().size();
  table.names_ = std::move(names);
  table.columns_ = std::move(columns);
  return table;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    std::string message = "missing column";
    const std::string suggestion = did_you_mean(name, names_);
    if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
    throw InputErrorException({file_, 1, 1, name, message});
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

}  // namespace ltsim::tools
