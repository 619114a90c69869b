#include "telemetry/trace_reader.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace telemetry {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    f.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return f;
    start = comma + 1;
  }
}

}  // namespace

CsvTable CsvTable::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  CsvTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::invalid_argument(path + ":1: expected a header row");
  t.header_ = split(line);
  for (size_t k = 0; k < t.header_.size(); ++k) t.index_[t.header_[k]] = static_cast<int>(k);
  for (size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    t.rows_.push_back(split(line));
    if (t.rows_.back().size() != t.header_.size())
      throw std::invalid_argument(path + ":" + std::to_string(n) + ": " + std::to_string(t.rows_.back().size()) +
                               " fields, the header has " + std::to_string(t.header_.size()));
  }
  return t;
}

int CsvTable::column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw std::invalid_argument(path_ + ": no column '" + name + "'");
  return it->second;
}

double CsvTable::number(size_t row, int col) const {
  const std::string& s = rows_[row][col];
  if (s.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end)
    throw std::invalid_argument(path_ + ":" + std::to_string(row + 2) + ": column '" + header_[col] + "': expected a number, got '" + s + "'");
  return v;
}

}  // namespace telemetry
