#pragma once
// Two runs compared, for regression: their traces row by row at the sparser one's times (every
// one of them must be a time of the other, and both must end together), each column common to
// both (or those asked for) within its tolerance, text columns equal; and their footsteps.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "telemetry/trace_reader.h"

namespace telemetry {

struct DiffOptions {
  double tolerance = 1e-9;                  // absolute, every numeric column
  std::map<std::string, double> tolerances;  // by column name, or a prefix ending in '*'
  std::vector<std::string> columns;          // only these (empty: every common column)
  double toleranceOf(const std::string& column) const;
};

struct ColumnDiff {
  std::string name;
  double max = 0;         // max |A - B| (text: 0 equal, 1 not)
  double t_at_max = 0;
  bool over = false;      // past its tolerance somewhere
};

struct Deviation {  // the first one past tolerance, in time
  bool found = false;
  double t = 0;
  std::string column, a, b;
  double tolerance = 0;
};

struct DiffResult {
  size_t rows_a = 0, rows_b = 0, compared = 0;
  std::vector<ColumnDiff> columns;           // the compared ones
  std::vector<std::string> only_a, only_b;   // columns in one trace only
  std::string rows_problem;                  // times that do not match; empty when they do
  Deviation first;
  bool steps_compared = false;
  size_t steps_a = 0, steps_b = 0;
  std::vector<ColumnDiff> steps;             // per footsteps column
  Deviation first_step;
  bool ok() const;
  nlohmann::json json() const;
  std::string text(const std::string& a_name, const std::string& b_name) const;
};

// Throws std::invalid_argument when a column asked for is in neither trace.
DiffResult diffTraces(const CsvTable& a, const CsvTable& b, const DiffOptions& o);
// Adds the footsteps' comparison (by index: every common column within tolerance, the same count).
void diffFootsteps(const CsvTable& a, const CsvTable& b, const DiffOptions& o, DiffResult& r);

}  // namespace telemetry
