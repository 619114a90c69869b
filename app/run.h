#pragma once
// `walksim run SESSION`: the walker plans and, unless --no-physics, the humanoid is simulated
// in Bullet; writes trace.csv, footsteps.csv, run.json and the plots into the output folder.
// By default the walker drives the simulated robot through whole-body IK, with the DCM
// stabiliser, the foot feedback and the servo's feed-forward torques; with hold the servo
// holds the half-sitting posture while the walker plans.
#include <string>
#include <vector>

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/exit_codes.h"
#include "walker/robot/description_reader.h"
#include "app/session.h"
#include "sim/simulation.h"
#include "telemetry/video.h"
#include "walker/mpc/params.h"

namespace walksim {

struct RunOptions {
  std::string session_path;
  std::string out_dir;       // empty: out/<session name>/
  std::string config_path;   // empty: defaults
  double trace_rate = 200.0; // rows per simulated second
  std::string dump_qp;       // empty: no dump
  bool plots = true;
  bool physics = true;
  bool drive_robot = true;   // walker -> IK -> servo targets; false: hold half-sitting
  bool stabilizer = true;    // the DCM stabiliser (when the robot description enables it)
  bool foot_feedback = true; // the walker plans from the measured soles on the ground
  bool feedforward = true;   // the servo adds the static torques of the planned ground reaction
  bool com_feedback = true;  // the MPC starts each sample from the robot's CoM state (beyond its dead band)
  // the controller and the walker take Bullet's state, not the estimator's (the simulation's default)
  bool state_truth = SimulationOptions{}.state == StateSource::Truth;
  std::string robot_path;    // empty: the default humanoid
  bool quiet = false;        // no progress line on a terminal
  telemetry::VideoOptions video;  // path empty and no snapshots: no rendering
  std::string camera_video;  // a servo session: an MP4 of what the robot's camera saw; empty: none
};


// The walker's parameters and the robot (null: open loop): the defaults, then the robot
// description's `walker:` section, then the config, then what adaptToRobot derives for any
// parameter neither set.
struct WalkerSetup {
  walker::WalkerParams params;
  std::unique_ptr<RobotDescription> robot;  // planned for (and simulated in physics); null: open loop without --robot
  std::vector<std::string> warnings;  // where a default stood in for what the robot did not say
  // where each parameter's value came from, by name: "default", "config FILE", "robot FILE
  // (walker:)" or "robot FILE (adapted to it)"; in run.json as params_source
  nlohmann::json sources;
};
WalkerSetup readWalkerSetup(const RunOptions& opt);
// Control ticks per trace row at `rate` rows per second; std::invalid_argument unless a divisor.
int64_t traceEvery(double rate, double control_dt);
SimulationOptions simulationOptions(const RunOptions& opt);
// The robot the run simulates: the setup's, in physics; none open loop (where the walker still
// plans for it).
inline const RobotDescription* simulatedRobot(const WalkerSetup& w, const RunOptions& opt) {
  return opt.physics ? w.robot.get() : nullptr;
}

// Returns the process exit code; throws SessionError / ConfigError / std::runtime_error
// for bad input.
int runSession(const RunOptions& opt);

// The output folder, made if need be and locked for this process while the returned object
// lives; std::invalid_argument naming it when it cannot be made, or another process holds it.
struct OutputFolder {
  int fd = -1;
  OutputFolder() = default;
  OutputFolder(OutputFolder&& o) noexcept : fd(o.fd) { o.fd = -1; }
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder();
};
OutputFolder makeOutputFolder(const std::filesystem::path& dir);

// The exit code of a run that ended this way (signal: StopSignals::received()).
int exitCode(const Simulation& sim, int signal);

}  // namespace walksim
