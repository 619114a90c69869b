#include "app/diff.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "telemetry/trace_diff.h"

namespace walksim {
namespace {

namespace fs = std::filesystem;

// A run's trace: the folder's trace.csv, or the file itself.
fs::path tracePath(const std::string& x) {
  const fs::path p = x;
  if (fs::is_directory(p)) return p / "trace.csv";
  if (!fs::exists(p)) throw std::invalid_argument(x + ": no such run folder or trace file");
  return p;
}

telemetry::DiffOptions options(const DiffCommand& c) {
  telemetry::DiffOptions o;
  o.columns = c.columns;
  for (const std::string& t : c.tol) {
    const auto eq = t.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? NAN : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end || !(v >= 0))
      throw std::invalid_argument("--tol " + t + ": expected COLUMN=VALUE with a tolerance >= 0 (e.g. com_x=1e-6, meas_*=1e-3)");
    const std::string col = t.substr(0, eq);
    if (col == "*") o.tolerance = v;
    else o.tolerances[col] = v;
  }
  return o;
}

}  // namespace

int diffRuns(const DiffCommand& c) {
  const telemetry::DiffOptions o = options(c);
  const fs::path ta = tracePath(c.a), tb = tracePath(c.b);
  using telemetry::CsvTable;
  telemetry::DiffResult r = telemetry::diffTraces(CsvTable::load(ta.string()), CsvTable::load(tb.string()), o);
  const fs::path fa = ta.parent_path() / "footsteps.csv", fb = tb.parent_path() / "footsteps.csv";
  if (fs::is_directory(c.a) && fs::is_directory(c.b) && fs::exists(fa) && fs::exists(fb))
    telemetry::diffFootsteps(CsvTable::load(fa.string()), CsvTable::load(fb.string()), o, r);
  if (c.json) std::printf("%s\n", r.json().dump(2).c_str());
  else std::fputs(r.text(c.a, c.b).c_str(), stdout);
  return r.ok() ? 0 : 1;
}

}  // namespace walksim
