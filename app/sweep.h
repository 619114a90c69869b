#pragma once
// `walksim sweep SPEC.yaml`: every run of a sweep (app/sweep_spec.h) as its own `walksim run`
// process, --jobs at a time, each into DIR/runs/<id>/ (its inputs, trace, footsteps, run.json
// and log.txt), one DIR/results.csv row per run appended as it finishes. DIR/sweep.json lists
// the runs; --resume goes on with the runs not in results.csv yet. On a Slurm cluster
// (--slurm) one job array runs the runs by index (--task I --of K, each into
// DIR/tasks/results-I.csv) and a dependent job merges them (--collect DIR).
#include <string>
#include <vector>

namespace walksim {

struct SweepOptions {
  std::string spec_path;
  std::string out_dir;  // empty: out/<spec name>/
  int jobs = 0;         // 0: the cores this process may use
  bool resume = false;
  bool quiet = false;
  int task = -1, of = 0;  // --task I --of K: runs whose index % K == I
  bool slurm = false;
  std::string partition;
  int array_max = 0;  // 0: one task per run, up to 1000
};

// The columns of results.csv after the id and the axes' values.
extern const std::vector<std::string> kSweepResultColumns;

// The results of one finished run from its folder: kSweepResultColumns' fields, in order.
std::vector<std::string> runResults(const std::string& run_dir, int exit_code);

// Runs (or, with task, runs its share of) the sweep; the exit code: 0 when every run finished
// (falls included), 1 when some run ended in an error, 2 bad input, 128 + signal interrupted.
int runSweep(const SweepOptions& o);
// Submits the sweep to Slurm (sbatch): the job array and the collect job.
int submitSweep(const SweepOptions& o);
// Merges DIR's results (results.csv and tasks/*.csv) into DIR/results.csv, sorted by id; 0 when
// every run is there, 1 when some are missing.
int collectSweep(const std::string& dir);

}  // namespace walksim
