#pragma once
/// @file
/// The fields of one CSV line as RFC 4180 writes them (quoted fields may hold commas and
/// doubled quotes; no line break inside a field): how the export tests read a table back.

#include <string>
#include <vector>

namespace ctrlbench::testing {

inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

}  // namespace ctrlbench::testing
