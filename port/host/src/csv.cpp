#include "incontact/host/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace incontact::host {

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  std::size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

bool read_numeric_csv(const std::string& path, CsvTable& table, std::string& error) {
  std::ifstream file(path);
  if (!file) {
    error = path + ": cannot open";
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parse_numeric_csv(path, text.str(), table, error);
}

bool parse_numeric_csv(const std::string& path, const std::string& text, CsvTable& table, std::string& error) {
  std::istringstream in(text);
  table = CsvTable{};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    if (table.header.empty()) {
      table.header = split(line);
      continue;
    }
    auto fields = split(line);
    if (fields.size() != table.header.size()) {
      error = path + ":" + std::to_string(line_no) + ": expected " +
              std::to_string(table.header.size()) + " fields, got " + std::to_string(fields.size());
      return false;
    }
    std::vector<double> row(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& f = fields[c];
      double v = 0;
      auto res = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || res.ec != std::errc() || res.ptr != f.data() + f.size() || !std::isfinite(v)) {
        error = path + ":" + std::to_string(line_no) + ": column " + table.header[c] + ": '" + f +
                "' is not a finite number";
        return false;
      }
      row[c] = v;
    }
    table.rows.push_back(std::move(row));
  }
  if (table.header.empty()) {
    error = path + ": empty file (no header row)";
    return false;
  }
  return true;
}

bool expect_columns(const std::string& path, const CsvTable& table,
                    const std::vector<std::string>& expected, std::string& error) {
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (i >= table.header.size() || table.header[i] != expected[i]) {
      error = path + ":1: column " + std::to_string(i + 1) + ": expected '" + expected[i] + "', got '" +
              (i < table.header.size() ? table.header[i] : std::string("(missing)")) + "'";
      return false;
    }
  }
  if (table.header.size() != expected.size()) {
    error = path + ":1: unexpected extra column '" + table.header[expected.size()] + "'";
    return false;
  }
  return true;
}

}  // namespace incontact::host
