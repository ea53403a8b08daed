// Small CSV helpers for host tools: a strict numeric table reader (header row, then numbers)
// with errors naming the file, line and column.
#pragma once

#include <string>
#include <vector>

namespace incontact::host {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
};

// Reads a numeric CSV file. Every row must have as many fields as the header, every field
// must be a finite number. On failure returns false and sets error to "FILE:LINE: column
// NAME: MESSAGE".
bool read_numeric_csv(const std::string& path, CsvTable& table, std::string& error);
// The same from the file's text in memory; `path` names it in the messages.
bool parse_numeric_csv(const std::string& path, const std::string& text, CsvTable& table, std::string& error);

// Checks that the header is exactly `expected` (in order).
bool expect_columns(const std::string& path, const CsvTable& table,
                    const std::vector<std::string>& expected, std::string& error);

}  // namespace incontact::host
