#pragma once
// What a run is, as a file: its session, robot, config, control loops, trace rate and outputs
// (run.json keeps it as run_options). `walksim run --options FILE` runs it again, and the sweep
// hands each of its runs one (options.json in the run's folder). The video options are not in
// it: they say how a run is watched, not what it is.
#include <string>

#include <nlohmann/json.hpp>

#include "app/run.h"

namespace walksim {

// Paths made absolute, so that the file means the same run from any folder.
nlohmann::json toJson(const RunOptions& o);

// The run options in `j` on top of `o`; throws walker::InputError naming `path` and the field.
void applyJson(const nlohmann::json& j, const std::string& path, RunOptions& o);

// A file of run options, or a run's run.json (its run_options); throws walker::InputError.
RunOptions loadRunOptions(const std::string& path);

}  // namespace walksim
