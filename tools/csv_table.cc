#include "tools/csv_table.h"

#include <algorithm>
#include <charconv>
#include <limits>

#include "tools/input_file.h"
#include "tools/yaml_errors.h"

namespace ltsim::tools {

namespace {

bool parse_double(std::string_view text, double* value) {
  if (text == "null") {  // how tools/results.cc writes a non-finite value
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, *value);
  return error == std::errc() && stop == end && !text.empty();
}

}  // namespace

bool CsvLine::blank() const { return text.find_first_not_of(" \t") == std::string_view::npos; }

std::vector<CsvLine> csv_lines(std::string_view text) {
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) text.remove_prefix(kUtf8Bom.size());
  std::vector<CsvLine> lines;
  int number = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({++number, line});
  }
  return lines;
}

std::vector<CsvField> split_csv_line(std::string_view line) {
  std::vector<CsvField> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(',', start);
    std::string_view field = line.substr(start, end == std::string_view::npos ? end : end - start);
    const std::size_t first = field.find_first_not_of(" \t");
    const std::size_t last = field.find_last_not_of(" \t");
    const std::size_t offset = first == std::string_view::npos ? 0 : first;
    field = first == std::string_view::npos ? std::string_view()
                                            : field.substr(first, last - first + 1);
    fields.push_back({field, static_cast<int>(start + offset + 1)});
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

CsvTable CsvTable::read_file(const std::string& file) {
  return parse(read_input_file(file, kMaxCsvFileBytes), file);
}

CsvTable CsvTable::parse(std::string_view text, const std::string& file) {
  CsvTable table;
  table.file_ = file;
  for (const CsvLine& csv_line : csv_lines(text)) {
    const std::string_view line = csv_line.text;
    const int line_number = csv_line.number;
    if (line_number == 1) {
      for (const CsvField& field : split_csv_line(line)) {
        const std::string name(field.text);
        if (name.empty())
          throw InputErrorException({file, 1, field.column, "", "empty column name"});
        if (std::find(table.names_.begin(), table.names_.end(), name) != table.names_.end()) {
          throw InputErrorException({file, 1, field.column, name, "column appears twice"});
        }
        table.names_.push_back(name);
      }
      table.columns_.resize(table.names_.size());
      continue;
    }
    if (csv_line.blank()) continue;
    const std::vector<CsvField> fields = split_csv_line(line);
    if (fields.size() != table.names_.size()) {
      const int column = fields.size() < table.names_.size() ? static_cast<int>(line.size()) + 1
                                                             : fields[table.names_.size()].column;
      throw InputErrorException({file, line_number, column, "",
                                 "expected " + std::to_string(table.names_.size()) +
                                     " fields as in the header, got " +
                                     std::to_string(fields.size())});
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double value = 0.0;
      if (!parse_double(fields[i].text, &value)) {
        throw InputErrorException({file, line_number, fields[i].column, table.names_[i],
                                   "expected a number, got '" + std::string(fields[i].text) + "'"});
      }
      table.columns_[i].push_back(value);
    }
    ++table.row_count_;
  }
  if (table.names_.empty()) throw InputErrorException({file, 1, 1, "", "no header row"});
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
