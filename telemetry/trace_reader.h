#pragma once
// Reads back the CSV files walksim writes (trace.csv, footsteps.csv, timings.csv): a header
// row, then rows of fields; numbers printed with %.17g read back to the same doubles.
#include <map>
#include <string>
#include <vector>

namespace telemetry {

class CsvTable {
 public:
  // Throws std::invalid_argument (bad input) naming the file, and the line, when it cannot be
  // read, or (column, number) asked for what it does not have.
  static CsvTable load(const std::string& path);

  bool has(const std::string& column) const { return index_.count(column) > 0; }
  // The column's index; throws naming the file and the column when there is none.
  int column(const std::string& name) const;
  size_t rows() const { return rows_.size(); }
  const std::string& text(size_t row, int col) const { return rows_[row][col]; }
  // The field as a number; NaN when it is empty.
  double number(size_t row, int col) const;
  const std::vector<std::string>& header() const { return header_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::map<std::string, int> index_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace telemetry
