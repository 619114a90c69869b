#include "telemetry/trace_diff.h"

#include "walker/mpc/input_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace telemetry {
namespace {

bool numeric(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0';
}

// How far apart two fields are: numbers by their difference, anything else 0 or infinite.
double distance(const std::string& a, const std::string& b) {
  double x, y;
  if (numeric(a, x) && numeric(b, y)) return std::abs(x - y);
  return a == b ? 0.0 : INFINITY;
}

// Compares the named common columns of rows ra (of a) and rb (of b) at time t.
void compareRow(const CsvTable& a, size_t ra, const CsvTable& b, size_t rb, double t, const DiffOptions& o,
                std::vector<ColumnDiff>& cols, Deviation& first) {
  for (ColumnDiff& c : cols) {
    const std::string& x = a.text(ra, a.column(c.name));
    const std::string& y = b.text(rb, b.column(c.name));
    const double d = distance(x, y);
    if (d > c.max || (std::isinf(d) && !std::isinf(c.max))) {
      c.max = d;
      c.t_at_max = t;
    }
    const double tol = o.toleranceOf(c.name);
    if (d > tol) {
      c.over = true;
      if (!first.found) first = {true, t, c.name, x, y, tol};
    }
  }
}

std::vector<ColumnDiff> commonColumns(const CsvTable& a, const CsvTable& b, const DiffOptions& o,
                                      std::vector<std::string>* only_a, std::vector<std::string>* only_b) {
  std::vector<ColumnDiff> cols;
  if (!o.columns.empty()) {
    for (const std::string& c : o.columns) {
      if (!a.has(c) || !b.has(c))
        throw walker::OptionError("columns", "", "no column '" + c + "' in " + (a.has(c) ? b.path() : a.path()));
      cols.push_back({c});
    }
    return cols;
  }
  for (const std::string& c : a.header())
    if (b.has(c)) cols.push_back({c});
    else if (only_a) only_a->push_back(c);
  if (only_b)
    for (const std::string& c : b.header())
      if (!a.has(c)) only_b->push_back(c);
  return cols;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

double DiffOptions::toleranceOf(const std::string& column) const {
  if (auto it = tolerances.find(column); it != tolerances.end()) return it->second;
  double best = tolerance;
  size_t best_len = 0;
  for (const auto& [k, v] : tolerances)  // the longest matching prefix
    if (!k.empty() && k.back() == '*' && column.compare(0, k.size() - 1, k, 0, k.size() - 1) == 0 &&
        k.size() - 1 >= best_len) {
      best = v;
      best_len = k.size() - 1;
    }
  return best;
}

DiffResult diffTraces(const CsvTable& a, const CsvTable& b, const DiffOptions& o) {
  DiffResult r;
  r.rows_a = a.rows();
  r.rows_b = b.rows();
  r.columns = commonColumns(a, b, o, &r.only_a, &r.only_b);
  if (!a.has("t") || !b.has("t")) throw std::invalid_argument("diff: a trace without its 't' column");
  // at the sparser trace's times
  const bool a_sparse = a.rows() <= b.rows();
  const CsvTable& s = a_sparse ? a : b;
  const CsvTable& d = a_sparse ? b : a;
  const int ts = s.column("t"), td = d.column("t");
  size_t j = 0;
  for (size_t i = 0; i < s.rows(); ++i) {
    const double t = s.number(i, ts);
    while (j < d.rows() && d.number(j, td) < t - 1e-9) ++j;
    if (j >= d.rows() || std::abs(d.number(j, td) - t) > 1e-9) {
      r.rows_problem = "t = " + std::to_string(t) + " of " + s.path() + " is not a time of " + d.path();
      break;
    }
    compareRow(a, a_sparse ? i : j, b, a_sparse ? j : i, t, o, r.columns, r.first);
    ++r.compared;
  }
  if (r.rows_problem.empty() && s.rows() > 0 && d.rows() > 0 &&
      std::abs(s.number(s.rows() - 1, ts) - d.number(d.rows() - 1, td)) > 1e-9)
    r.rows_problem = "they end apart: " + a.path() + " at t = " + std::to_string(a.number(a.rows() - 1, a.column("t"))) +
                     ", " + b.path() + " at t = " + std::to_string(b.number(b.rows() - 1, b.column("t")));
  return r;
}

void diffFootsteps(const CsvTable& a, const CsvTable& b, const DiffOptions& o, DiffResult& r) {
  r.steps_compared = true;
  r.steps_a = a.rows();
  r.steps_b = b.rows();
  DiffOptions so = o;
  so.columns.clear();
  r.steps = commonColumns(a, b, so, nullptr, nullptr);
  for (size_t k = 0; k < std::min(a.rows(), b.rows()); ++k)
    compareRow(a, k, b, k, static_cast<double>(k), so, r.steps, r.first_step);
}

bool DiffResult::ok() const {
  if (!rows_problem.empty() || first.found) return false;
  return !steps_compared || (steps_a == steps_b && !first_step.found);
}

nlohmann::json DiffResult::json() const {
  auto cols = [](const std::vector<ColumnDiff>& v) {
    nlohmann::json j = nlohmann::json::object();
    for (const ColumnDiff& c : v)
      j[c.name] = {{"max", std::isinf(c.max) ? nlohmann::json("differs") : nlohmann::json(c.max)},
                   {"t", c.t_at_max}, {"over", c.over}};
    return j;
  };
  auto dev = [](const Deviation& d) {
    return d.found ? nlohmann::json{{"t", d.t}, {"column", d.column}, {"a", d.a}, {"b", d.b}, {"tolerance", d.tolerance}}
                   : nlohmann::json(nullptr);
  };
  nlohmann::json j = {{"ok", ok()},
                      {"rows", {{"a", rows_a}, {"b", rows_b}, {"compared", compared}}},
                      {"rows_problem", rows_problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(rows_problem)},
                      {"columns", cols(columns)},
                      {"only_a", only_a},
                      {"only_b", only_b},
                      {"first", dev(first)}};
  if (steps_compared)
    j["footsteps"] = {{"a", steps_a}, {"b", steps_b}, {"columns", cols(steps)}, {"first", dev(first_step)}};
  return j;
}

std::string DiffResult::text(const std::string& an, const std::string& bn) const {
  std::string s = "walksim diff " + an + " " + bn + ": " + std::to_string(compared) + " rows compared (" +
                  std::to_string(rows_a) + " and " + std::to_string(rows_b) + "), " + std::to_string(columns.size()) +
                  " columns\n";
  int same = 0;
  for (const ColumnDiff& c : columns) {
    if (c.max == 0) {
      ++same;
      continue;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "  %-20s max |A-B| %-10s at t = %-8g%s\n", c.name.c_str(),
                  std::isinf(c.max) ? "differs" : fmt(c.max).c_str(), c.t_at_max, c.over ? "  past tolerance" : "");
    s += buf;
  }
  s += "  " + std::to_string(same) + " columns identical\n";
  if (!only_a.empty()) s += "  only in A: " + std::to_string(only_a.size()) + " columns (" + only_a.front() + ", ...)\n";
  if (!only_b.empty()) s += "  only in B: " + std::to_string(only_b.size()) + " columns (" + only_b.front() + ", ...)\n";
  if (!rows_problem.empty()) s += "  rows: " + rows_problem + "\n";
  if (first.found)
    s += "  first past tolerance: t = " + fmt(first.t) + ", " + first.column + ": A " + first.a + ", B " + first.b +
         " (tolerance " + fmt(first.tolerance) + ")\n";
  if (steps_compared) {
    s += "  footsteps: " + std::to_string(steps_a) + " and " + std::to_string(steps_b);
    if (first_step.found)
      s += "; first past tolerance: step " + fmt(first_step.t) + ", " + first_step.column + ": A " + first_step.a +
           ", B " + first_step.b;
    s += "\n";
  }
  s += ok() ? "within tolerance\n" : "DIFFERENT\n";
  return s;
}

}  // namespace telemetry
