#pragma once
// A parameter sweep (`walksim sweep SPEC.yaml`): a base session, robot and config, and axes to
// vary, as a full grid or seeded random samples. Each run is an ordinary `walksim run` whose
// inputs (session, config, robot description) are written into its own folder.
//
//   session: ../sessions/paper-fig4-slow.yaml      # paths relative to the spec
//   robot: ../robots/walksim_humanoid.yaml         # optional (default: the walksim humanoid)
//   config: walker.yaml                            # optional walker parameters
//   physics: true                                  # false: open loop (--no-physics)
//   push: {step: 7, phase: 0.5, duration: 0.1, direction: 0, impulse: 0, link: trunk}
//   fixed: {session.duration: 9}                   # values set in every run (axis names)
//   axes:
//     - {name: push.impulse, from: 0, to: 40, step: 5}
//     - {name: push.direction, values: [0, 45, 90]}
//     - {name: walker.alpha, values: [0.5, 1, 2]}
//   sample: {count: 50, seed: 1}                   # optional: random samples, not the grid
//
// Axis names: walker.<parameter> (walker/mpc/params.h), robot.<a.b.c> (a field of the robot
// description), session.<a.0.b> (a field of the session: map keys and list indices, e.g.
// session.events.0.set.vx), push.<impulse|force|direction|duration|time|phase|step>.
// Bad input throws SweepError naming the file, line and field.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "walker/mpc/input_error.h"

namespace walksim {

struct SweepError : walker::InputError {  // bad input (walker/mpc/input_error.h): exit 2
  using walker::InputError::InputError;
  const char* kind() const noexcept override { return "sweep error"; }
};

struct SweepAxis {
  std::string name;
  int line = 0;                     // in the spec
  std::vector<std::string> values;  // the grid points, as YAML scalars
  std::optional<std::pair<double, double>> range;  // from/to without step: random samples only
};

// The push the push.* axes describe, one per run, added to the session's events. Its start is
// `time`, or, with `step`, within that footstep's single support (footsteps.csv's index):
// phase 0 starts it at the lift-off, 1 ends it at the touch-down. Direction: degrees in the
// ground plane from the world x axis (the robot's heading at the start), counterclockwise.
struct SweepPush {
  bool used = false;
  double impulse = 0, force = 0;  // [N s], [N]: impulse wins when given (force = impulse / duration)
  bool by_impulse = false;
  double direction = 0, duration = 0.1, time = 0, phase = 0.5;
  int step = 0;  // 0: at `time`
  std::string link;
};

struct SweepSpec {
  std::string path;  // the spec file
  std::string session_path, robot_path, config_path;  // absolute; robot, config empty: defaults
  bool physics = true, stabilizer = true, foot_feedback = true, feedforward = true, plots = false;
  bool com_feedback = true, state_truth = false;  // com_feedback: (true by default), state: estimated (the default) | truth
  double trace_rate = 200.0;
  SweepPush push;
  std::vector<std::pair<std::string, std::string>> fixed;  // axis name, value
  std::vector<SweepAxis> axes;
  int samples = 0;  // 0: the full grid
  uint64_t seed = 1;
  uint64_t hash = 0;  // of the spec's text
};

// One run of the sweep: its values in the axes' order.
struct SweepRun {
  int index = 0;
  std::string id;  // zero-padded index: the run's folder name
  std::vector<std::string> values;
};

SweepSpec loadSweepSpec(const std::string& path);
SweepSpec parseSweepSpec(const std::string& text, const std::string& path);
// The most runs one sweep holds (its sweep.json lists them all, its results.csv a row each).
constexpr size_t kMaxSweepRuns = 100000;

// Every run, in a fixed order (the grid with the last axis fastest, or the samples drawn).
std::vector<SweepRun> sweepRuns(const SweepSpec& s);

// What a run is given: the texts of its session, config and robot description (empty: the
// spec's own file, unchanged) and where its push starts.
struct RunFiles {
  std::string session_yaml, config_yaml, robot_yaml;
  std::optional<double> push_time;
};
// The run's inputs. step_times: the single supports (lift-off, touch-down) by footstep index of
// the same run without its push, for push.step; throws SweepError naming the axis.
RunFiles runFiles(const SweepSpec& s, const SweepRun& r,
                  const std::vector<std::pair<double, double>>* step_times = nullptr);
// The same without the push (what a push.step run is timed on).
RunFiles unpushedFiles(const SweepSpec& s, const SweepRun& r);

}  // namespace walksim
