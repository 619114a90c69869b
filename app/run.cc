#include "app/run.h"

#include "app/run_options.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "walker/robot/params_reader.h"
#include "walker/robot/description_reader.h"
#include "app/outputs.h"
#include "app/visual_servo.h"
#include "app/signals.h"
#include "sim/driver.h"
#include "sim/simulation.h"

namespace walksim {
namespace {

// Everything a run reads, checked before any output is written.
struct RunInputs {
  Session session;
  WalkerSetup setup;          // the walker's parameters, the robot, their warnings and sources
  int64_t every = 1;          // control ticks per trace row
  std::filesystem::path out;
};

}  // namespace

int64_t traceEvery(double rate, double control_dt) {
  if (!(rate > 0) || !std::isfinite(rate)) throw std::invalid_argument("--trace-rate: expected a positive rate in Hz");
  const double every_d = 1.0 / (rate * control_dt);
  const int64_t every = std::llround(every_d);
  if (every < 1 || std::abs(every_d - every) > 1e-9)
    throw std::invalid_argument("--trace-rate: expected a divisor of the control rate (" +
                             std::to_string(1.0 / control_dt) + " Hz), got " + std::to_string(rate));
  return every;
}

namespace {

RunInputs readInputs(const RunOptions& opt) {
  RunInputs in;
  in.session = loadSession(opt.session_path);
  in.setup = readWalkerSetup(opt);
  if (in.setup.robot)
    for (const auto& e : in.session.events)
      if (e.kind == SessionEvent::Kind::Push && !e.link.empty() && in.setup.robot->model.linkIndex(e.link) < 0)
        throw SessionError(in.session.path, e.line, std::string("push: no link '") + e.link +
                           "' in the robot " + in.setup.robot->model.name());
  in.every = traceEvery(opt.trace_rate, in.setup.params.control_dt);
  in.out = opt.out_dir.empty() ? std::filesystem::path("out") / in.session.name : std::filesystem::path(opt.out_dir);
  for (double t : opt.video.snapshots)
    if (!(t >= 0 && t <= in.session.duration))
      throw std::invalid_argument("--snapshot " + std::to_string(t) + ": expected a time within the session (0 to " +
                                  std::to_string(in.session.duration) + " s)");
  return in;
}

}  // namespace

WalkerSetup readWalkerSetup(const RunOptions& opt) {
  if (!opt.physics) {  // a flag that would change nothing is a mistake worth hearing about
    const std::pair<bool, const char*> physics_only[] = {{!opt.drive_robot, "--hold"},
                                                         {!opt.stabilizer, "--no-stabilizer"},
                                                         {!opt.foot_feedback, "--no-foot-feedback"},
                                                         {!opt.feedforward, "--no-feedforward"}};
    for (const auto& [given, flag] : physics_only)
      if (given) throw std::invalid_argument(std::string(flag) + ": only with physics, not with --no-physics");
  }
  WalkerSetup w;
  std::set<std::string> keys, robot_keys;
  // open loop with --robot: the walker plans for that robot (its CoM height, stance and soles)
  // and nothing simulates it
  if (opt.physics || !opt.robot_path.empty()) {
    w.robot = std::make_unique<RobotDescription>(loadRobot(opt.robot_path.empty() ? defaultRobotPath() : opt.robot_path));
    w.params = w.robot->walker;  // its walker: section on the defaults
    robot_keys = w.robot->walker_keys;
  }
  if (!opt.config_path.empty()) loadConfig(opt.config_path, w.params, &keys);
  if (w.robot) {
    // the walker plans for the robot's CoM height, stance and soles unless the config or the
    // robot's walker section says otherwise; a value of that section unfit for the robot is the
    // robot file's fault
    std::set<std::string> given = keys;
    given.insert(robot_keys.begin(), robot_keys.end());
    try {
      w.warnings = adaptToRobot(*w.robot, w.params, given);
    } catch (const walker::ParamError& e) {
      if (!robot_keys.count(e.field) || keys.count(e.field)) throw;
      throw walker::RobotModelError(w.robot->path + ": walker." + e.field + " does not suit this robot: " + e.what());
    }
    if (opt.physics && std::abs(w.params.control_dt - w.robot->physics.dt) > 1e-12)
      throw ConfigError(opt.config_path, 0, std::string("control_dt: expected ") + std::to_string(w.robot->physics.dt) +
                        " s in physics (the control tick is the physics step), got " + std::to_string(w.params.control_dt));
  }
  walker::validate(w.params);
  const nlohmann::json defaults = toJson(walker::WalkerParams{}), resolved = toJson(w.params);
  for (const auto& [name, value] : resolved.items()) {
    std::string from = "default";
    if (keys.count(name)) from = "config " + opt.config_path;
    else if (robot_keys.count(name)) from = "robot " + w.robot->path + " (walker:)";
    else if (w.robot && value != defaults[name]) from = "robot " + w.robot->path + " (adapted to it)";
    w.sources[name] = from;
  }
  return w;
}

SimulationOptions simulationOptions(const RunOptions& opt) {
  SimulationOptions o;
  o.drive_robot = opt.drive_robot;
  o.control = {opt.stabilizer, opt.foot_feedback, opt.feedforward, opt.com_feedback};
  o.state = opt.state_truth ? StateSource::Truth : StateSource::Estimated;
  return o;
}

namespace {

// The options as the run took them: its output folder and robot named, not left to defaults,
// so that run.json's run_options make the same run from any folder.
RunOptions resolved(const RunOptions& opt, const RunInputs& in) {
  RunOptions o = opt;
  o.out_dir = in.out.string();
  if (o.physics && o.robot_path.empty()) o.robot_path = in.setup.robot->path;
  return o;
}

}  // namespace

int runSession(const RunOptions& opt) {
  const auto started = Outputs::Clock::now();
  const RunInputs in = readInputs(opt);
  const OutputFolder folder = makeOutputFolder(in.out);
  SimulationOptions so = simulationOptions(opt);
  so.world = &in.session.world;
  Simulation sim(simulatedRobot(in.setup, opt), in.setup.params, so);
  const int64_t ticks = std::llround(in.session.duration / in.setup.params.control_dt);
  OutputOptions oo{in.out, in.session.name, in.every, opt.plots, opt.video, opt.dump_qp,
                   !opt.quiet && telemetry::ProgressLine::isTerminal(stderr), in.session.duration};
  oo.video.world = &in.session.world;
  oo.servo = in.session.servo.has_value();
  std::unique_ptr<VisualServo> servo;  // a servo session's command source (below); its camera in the video's corner
  oo.video.inset = [&servo]() -> const cv::Mat* { return servo ? servo->lastFrame() : nullptr; };
  for (const auto& w : in.setup.warnings) std::fprintf(stderr, "walksim: warning: %s\n", w.c_str());
  Outputs out(oo, sim,
              {{"session", toJson(in.session)}, {"params", toJson(in.setup.params)}, {"params_source", in.setup.sources},
               {"warnings", in.setup.warnings}, {"run_options", toJson(resolved(opt, in))}},
              started);

  // the session's commands and pushes, one tick at a time, until its end, a fall, a non-finite
  // state or a stop signal
  const StopSignals signals;
  SessionPlayer player(in.session, in.setup.params.control_dt);
  if (!opt.camera_video.empty() && !in.session.servo)
    throw std::invalid_argument("--camera-video " + opt.camera_video + ": the session has no servo, so nothing looks through the camera");
  std::optional<RobotDescription> camera_robot;  // open loop without --robot: the default one's camera
  if (in.session.servo) {
    const RobotDescription& r = in.setup.robot ? *in.setup.robot : camera_robot.emplace(loadRobot(defaultRobotPath()));
    out.sinks().add(*(servo = std::make_unique<VisualServo>(in.session, sim, r, (in.out / "servo.csv").string(), opt.camera_video,
                                                            opt.plots ? in.out.string() : "")));
  }
  DriveOptions d;
  d.last_tick = ticks;
  d.stop = [] { return StopSignals::received() != 0; };
  drive(sim, servo ? static_cast<CommandSource&>(*servo) : player, out.sinks(), d);
  const int signal = StopSignals::received();
  if (signal) out.summary().interrupted(signal == SIGINT ? "SIGINT" : "SIGTERM");
  out.end(sim);
  return exitCode(sim, signal);
}

OutputFolder makeOutputFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::invalid_argument("--out " + dir.string() + ": cannot make that folder (" +
                                (ec ? ec.message() : std::string("a file is in the way")) + ")");
  // one writer at a time: two runs into one folder would leave one's run.json beside the
  // other's trace. The lock is on the folder itself (nothing is left in it) and goes with the
  // process, however it ends.
  OutputFolder f;
  f.fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (f.fd < 0)
    throw std::invalid_argument("--out " + dir.string() + ": cannot open that folder (" + std::strerror(errno) + ")");
  if (flock(f.fd, LOCK_EX | LOCK_NB) != 0)
    throw std::invalid_argument("--out " + dir.string() +
                                ": another walksim is writing into that folder now: give another --out, or wait for it");
  return f;
}

OutputFolder::~OutputFolder() {
  if (fd >= 0) close(fd);
}

int exitCode(const Simulation& sim, int signal) {
  if (sim.diverged()) return kExitDiverged;
  if (sim.fallen()) return kExitFell;
  if (signal) return kExitInterrupted + signal;
  if (const int64_t n = sim.walker().qpFailures()) {
    std::fprintf(stderr, "walksim: the walker failed: %lld translation QPs had no solution (it followed its previous plan; "
                 "run.json's walker_events says when)\n", static_cast<long long>(n));
    return kExitWalkerFailed;
  }
  return kExitOk;
}

}  // namespace walksim
