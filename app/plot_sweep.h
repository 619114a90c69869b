#pragma once
// `walksim plot-sweep DIR`: a heat map of a sweep's results.csv, one result column over two of
// its axes; the runs that share a cell (the other axes) are reduced to one value.
#include <string>
#include <vector>

#include "telemetry/heat_map.h"

namespace walksim {

struct PlotSweepOptions {
  std::string dir;
  std::string x, y;                // axes; empty: the sweep's first and second
  std::string value = "fallen";    // a column of results.csv
  std::string reduce = "mean";     // mean, min, max: of the runs in a cell
  std::vector<std::string> where;  // AXIS=VALUE: only the runs with that value
  std::string out;                 // empty: DIR/<value>-<x>-<y>.png
};

// The heat map of the results, without drawing it; throws std::invalid_argument naming the
// file and column for bad input.
telemetry::HeatMap sweepHeatMap(const PlotSweepOptions& o);
int plotSweep(const PlotSweepOptions& o);

}  // namespace walksim
