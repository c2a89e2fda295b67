// Reads a CSV as FlexTeach writes it ('#' comment lines, one header row, %.17g values, ','
// separated) into named columns, for the tests that check the CLI's CSV outputs.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace flexteach::test {

inline std::map<std::string, std::vector<double>> readCsvColumns(
    const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    if (names.empty()) {
      while (std::getline(ss, cell, ',')) names.push_back(cell);
      continue;
    }
    for (std::size_t k = 0; std::getline(ss, cell, ','); ++k) {
      cols[names.at(k)].push_back(std::stod(cell));
    }
  }
  return cols;
}

}  // namespace flexteach::test
