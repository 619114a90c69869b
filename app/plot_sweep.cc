#include "app/plot_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "telemetry/trace_reader.h"

namespace walksim {
namespace fs = std::filesystem;
namespace {

bool numeric(const std::string& s, double& v) {
  try {
    size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

// The distinct values of a column, in numeric order when all are numbers, else as they come.
std::vector<std::string> levels(const telemetry::CsvTable& t, int col, const std::vector<size_t>& rows) {
  std::vector<std::string> out;
  for (size_t r : rows)
    if (std::find(out.begin(), out.end(), t.text(r, col)) == out.end()) out.push_back(t.text(r, col));
  bool all = true;
  double v = 0;
  for (const auto& s : out) all = all && numeric(s, v);
  if (all)
    std::stable_sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) {
      return std::stod(a) < std::stod(b);
    });
  return out;
}

}  // namespace

telemetry::HeatMap sweepHeatMap(const PlotSweepOptions& o) {
  const fs::path dir(o.dir);
  const std::string csv = (dir / "results.csv").string();
  if (!fs::exists(csv)) throw std::invalid_argument(csv + ": no results (run walksim sweep, or --collect, first)");
  const telemetry::CsvTable t = telemetry::CsvTable::load(csv);
  std::vector<std::string> axes;
  if (fs::exists(dir / "sweep.json")) {
    std::ifstream in(dir / "sweep.json");
    axes = nlohmann::json::parse(in).at("axes").get<std::vector<std::string>>();
  }
  const std::string x = !o.x.empty() ? o.x : axes.size() > 0 ? axes[0] : "";
  const std::string y = !o.y.empty() ? o.y : axes.size() > 1 ? axes[1] : "";
  if (x.empty() || y.empty()) throw std::invalid_argument(csv + ": expected two axes (--x, --y): the sweep has fewer");
  for (const auto& c : {x, y, o.value})
    if (!t.has(c)) {
      std::string cols;
      for (const auto& h : t.header()) cols += (cols.empty() ? "" : ", ") + h;
      throw std::invalid_argument(csv + ": no column '" + c + "' (it has " + cols + ")");
    }
  if (o.reduce != "mean" && o.reduce != "min" && o.reduce != "max")
    throw std::invalid_argument("--reduce: expected mean, min or max, got '" + o.reduce + "'");
  std::vector<std::pair<int, std::string>> filters;
  for (const auto& w : o.where) {
    const size_t eq = w.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--where " + w + ": expected AXIS=VALUE");
    const std::string c = w.substr(0, eq);
    if (!t.has(c)) throw std::invalid_argument("--where " + w + ": " + csv + " has no column '" + c + "'");
    filters.emplace_back(t.column(c), w.substr(eq + 1));
  }
  std::vector<size_t> rows;
  for (size_t r = 0; r < t.rows(); ++r) {
    bool keep = true;
    for (const auto& [c, v] : filters) {
      double a = 0, b = 0;
      keep = keep && (t.text(r, c) == v || (numeric(t.text(r, c), a) && numeric(v, b) && a == b));
    }
    if (keep) rows.push_back(r);
  }
  if (rows.empty()) throw std::invalid_argument(csv + ": no runs" + (filters.empty() ? "" : " with those --where values"));
  const int cx = t.column(x), cy = t.column(y), cv = t.column(o.value);
  telemetry::HeatMap m;
  m.xs = levels(t, cx, rows);
  m.ys = levels(t, cy, rows);
  m.xlabel = x;
  m.ylabel = y;
  m.value_label = o.value;
  m.title = o.value + " (" + o.reduce + " over the other axes' runs)";
  for (const auto& w : o.where) m.title += ", " + w;
  std::vector<double> sum(m.xs.size() * m.ys.size(), 0.0);
  std::vector<int> count(sum.size(), 0);
  for (size_t r : rows) {
    const double v = t.number(r, cv);
    if (!std::isfinite(v)) continue;
    const size_t i = std::find(m.xs.begin(), m.xs.end(), t.text(r, cx)) - m.xs.begin();
    const size_t j = std::find(m.ys.begin(), m.ys.end(), t.text(r, cy)) - m.ys.begin();
    const size_t k = j * m.xs.size() + i;
    if (count[k] == 0) sum[k] = v;
    else if (o.reduce == "mean") sum[k] += v;
    else if (o.reduce == "min") sum[k] = std::min(sum[k], v);
    else sum[k] = std::max(sum[k], v);
    ++count[k];
  }
  m.values.resize(sum.size());
  for (size_t k = 0; k < sum.size(); ++k)
    m.values[k] = count[k] == 0 ? std::numeric_limits<double>::quiet_NaN() : o.reduce == "mean" ? sum[k] / count[k] : sum[k];
  return m;
}

int plotSweep(const PlotSweepOptions& o) {
  const telemetry::HeatMap m = sweepHeatMap(o);
  const std::string out =
      !o.out.empty() ? o.out : (fs::path(o.dir) / (o.value + "-" + m.xlabel + "-" + m.ylabel + ".png")).string();
  telemetry::plotHeatMap(out, m);
  std::printf("plot-sweep: %s\n", out.c_str());
  return 0;
}

}  // namespace walksim
