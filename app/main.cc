// walksim: a humanoid driven by velocity, walking "without thinking about it".
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <set>
#include <string>

#include <CLI/CLI.hpp>

#include "app/diff.h"
#include "app/render.h"
#include "app/run.h"
#include "app/run_options.h"
#include "app/serve.h"
#include "app/teleop.h"
#include "app/robot_info.h"
#include "app/session.h"
#include "app/plot_sweep.h"
#include "app/sweep.h"
#include "app/sweep_spec.h"
#include "walker/mpc/input_error.h"
#include "walker/robot/description_reader.h"
#include "walker/robot/params_reader.h"

namespace {

// The flags of `walksim run` that are switched off, named for what they switch off.
struct RunFlags {
  bool no_physics = false, hold = false, drive = false, no_stabilizer = false, no_foot_feedback = false,
       no_feedforward = false, com_feedback = false, no_com_feedback = false, no_plots = false;
  std::string state;  // --state: estimated (the default, in physics) or truth
  std::string options;  // run --options FILE
};

// The robot, control and output flags `run` and `teleop` share.
void addSimulationFlags(CLI::App* cmd, walksim::RunOptions& opt, RunFlags& f) {
  cmd->add_flag("--no-physics", f.no_physics, "Run the walker alone, open loop (no simulated robot)");
  cmd->add_flag("--hold", f.hold, "Physics: the servo holds the half-sitting posture while the walker plans");
  cmd->add_flag("--drive-robot", f.drive, "Physics: the walker drives the robot through whole-body IK (the default)");
  cmd->add_flag("--no-stabilizer", f.no_stabilizer, "Physics: drive the robot open loop, without the DCM stabiliser");
  cmd->add_flag("--no-foot-feedback", f.no_foot_feedback,
                "Physics: the walker plans from its own feet, not from the measured soles on the ground");
  cmd->add_flag("--no-feedforward", f.no_feedforward,
                "Physics: the joint servo without the static torques of the planned ground reaction (PD alone)");
  cmd->add_flag("--com-feedback", f.com_feedback,
                "Physics: the walker's MPC starts each sample from the robot's CoM state beyond "
                "com_feedback_band, so that its footsteps react to a push, a swing lands early when the "
                "measured DCM runs beyond the stance sole (early_touchdown), and a foot stays down while it lies "
                "far beyond the other sole (late_liftoff) (the default)");
  cmd->add_flag("--no-com-feedback", f.no_com_feedback,
                "Physics: the walker plans from its own CoM state, the robot's reaching it only through the "
                "measured soles and the DCM stabiliser (to measure what the feedback does)");
  cmd->add_option("--state", f.state,
                  "Physics: the robot's state the controller and walker use: estimated (the default: the state "
                  "estimator's, from its IMU, encoders and sole force sensors, as a real robot knows it) or truth "
                  "(the simulator's own); the estimate and its error are traced either way")
      ->check(CLI::IsMember({"estimated", "truth"}));
  cmd->add_option("--robot", opt.robot_path, "Robot description YAML (default: the walksim humanoid)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opt.out_dir, "Output folder (default: out/<session name>/)");
  cmd->add_option("--config", opt.config_path, "YAML file overriding walker parameters")->check(CLI::ExistingFile);
  cmd->add_option("--trace-rate", opt.trace_rate, "Trace rows per simulated second (a divisor of 1000)")
      ->capture_default_str();
  cmd->add_option("--dump-qp", opt.dump_qp, "Write every translation QP of the run to this file");
  cmd->add_flag("--no-plots", f.no_plots, "Skip the PNG plots");
}

void applyFlags(const RunFlags& f, walksim::RunOptions& opt) {
  opt.plots = !f.no_plots;
  opt.physics = !f.no_physics;
  opt.drive_robot = !f.hold;
  opt.stabilizer = !f.no_stabilizer;
  opt.foot_feedback = !f.no_foot_feedback;
  opt.feedforward = !f.no_feedforward;
  if (f.com_feedback && f.no_com_feedback) throw std::invalid_argument("--com-feedback and --no-com-feedback: give one");
  // a flag that would change nothing is a mistake worth hearing about
  for (const auto& [given, flag] : {std::pair{f.com_feedback, "--com-feedback"}, std::pair{f.no_com_feedback, "--no-com-feedback"}})
    if (given && f.no_physics) throw std::invalid_argument(std::string(flag) + ": only with physics, not with --no-physics");
  opt.com_feedback = !f.no_physics && !f.no_com_feedback;  // open loop there is no measured CoM
  if (!f.state.empty() && f.no_physics)
    throw std::invalid_argument("--state " + f.state + ": only with physics, not with --no-physics");
  opt.state_truth = f.state == "truth";
}

CLI::App* addRun(CLI::App& app, walksim::RunOptions& opt, RunFlags& f) {
  CLI::App* run = app.add_subcommand("run", "Run a session: writes trace.csv, footsteps.csv, run.json and plots");
  run->add_option("session", opt.session_path, "Session YAML (duration and timed velocity events)")
      ->check(CLI::ExistingFile);
  addSimulationFlags(run, opt, f);
  run->add_option("--options", f.options,
                  "Run what this file says (a run's run.json, or the options.json a sweep gives each run): its "
                  "session, robot, config and flags; beside it only --out, --quiet and the video options");
  run->add_flag("--quiet", opt.quiet, "No progress line on stderr (it shows only on a terminal)");
  run->add_option("--camera-video", opt.camera_video,
                  "A servo session: write an H.264 MP4 of what the robot's camera saw, the detection and the goal drawn");
  return run;
}

// The key layout and the bounds and ramp of the target it steps (teleop's, serve's).
void addKeyOptions(CLI::App* cmd, walksim::TeleopParams& k) {
  cmd->add_option("--keys", k.keys, "Key layout besides the arrows: ros (teleop_twist_keyboard) or wasd")
      ->check(CLI::IsMember({"ros", "wasd"}))
      ->capture_default_str();
  cmd->add_option("--max-vx", k.max_vx, "Forward speed bound [m/s]")->capture_default_str();
  cmd->add_option("--max-vy", k.max_vy, "Sideways speed bound [m/s]")->capture_default_str();
  cmd->add_option("--max-wz", k.max_wz, "Turning rate bound [rad/s]")->capture_default_str();
  cmd->add_option("--accel", k.accel_linear, "The command's ramp [m/s^2]")->capture_default_str();
}

CLI::App* addTeleop(CLI::App& app, walksim::TeleopOptions& opt, RunFlags& f) {
  CLI::App* t = app.add_subcommand("teleop", "Drive the robot from the keyboard, paced to real time");
  addSimulationFlags(t, opt.run, f);
  addKeyOptions(t, opt.keys);
  t->add_option("--record", opt.record, "Write the keystrokes as a session that walksim run replays");
  t->add_flag("--live", opt.live, "A window with the 3-D view (needs a display)");
  t->add_option("--max-duration", opt.max_duration, "End the session by itself after this long [s]")
      ->capture_default_str();
  return t;
}

CLI::App* addServe(CLI::App& app, walksim::ServeOptions& opt, RunFlags& f) {
  CLI::App* s = app.add_subcommand("serve", "Serve the simulation paced to real time: a browser console and a WebSocket API");
  addSimulationFlags(s, opt.run, f);
  s->add_option("--session", opt.session_path, "Start from this session: its events play at their times")
      ->check(CLI::ExistingFile);
  s->add_option("--record", opt.record, "Write what the driver did as a session that walksim run replays");
  s->add_option("--max-duration", opt.max_duration, "End by itself after this long [s]")->capture_default_str();
  s->add_option("--listen", opt.listen, "ADDRESS:PORT to serve on (port 0: any free one)")->capture_default_str();
  s->add_option("--token", opt.token, "A token every client must give (?token=...); auto: make one. Required "
                                      "off the loopback address");
  s->add_option("--allow-origin", opt.origins, "A browser page origin allowed besides the server's own (repeatable)")
      ->take_all();
  s->add_option("--deadman", opt.deadman, "A driver silent this long brings the command to zero [s]")
      ->capture_default_str();
  s->add_option("--rate-limit", opt.rate_limit, "Messages per second taken from each client")->capture_default_str();
  s->add_option("--stream-size", opt.stream_size, "The streamed frames' size WIDTHxHEIGHT")->capture_default_str();
  s->add_option("--jpeg-quality", opt.jpeg_quality, "The streamed frames' JPEG quality (1-100)")->capture_default_str();
  addKeyOptions(s, opt.keys);
  return s;
}

// The video options `run` and `render` share; the size is parsed after the command line.
void addVideoOptions(CLI::App* cmd, telemetry::VideoOptions& v, std::string& size) {
  cmd->add_option("--video", v.path, "Write an H.264 MP4 of the run (the 3-D view with its overlays, HUD, top view)");
  cmd->add_option("--video-size", size, "Video and stills size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--fps", v.fps, "Video frames per second")->capture_default_str();
  cmd->add_option("--camera", v.view.camera, "follow, side, top, or camera (the robot's head camera)")
      ->capture_default_str();
  cmd->add_option("--fov", v.view.fov_deg, "Vertical field of view [degrees]")->capture_default_str();
  cmd->add_option("--snapshot", v.snapshots, "Write a PNG still of time T [s] (repeatable)")->take_all();
}

// The flag of each option the libraries check by name (walker::OptionError's field).
std::string flagOf(const std::string& field) {
  static const std::map<std::string, std::string> flags = {
      {"video", "--video"},   {"video size", "--video-size"}, {"fps", "--fps"},         {"snapshot", "--snapshot"},
      {"camera", "--camera"}, {"field of view", "--fov"},     {"columns", "--columns"},
  };
  const auto it = flags.find(field);
  return it != flags.end() ? it->second : field;
}

// `run --options FILE`: the run FILE says, with what may be said beside it (the output folder,
// the progress line, the video) taken from the command line.
walksim::RunOptions fromOptionsFile(const std::string& file, const CLI::App& run, const walksim::RunOptions& given) {
  static const std::set<std::string> beside = {"--options", "--out", "--quiet", "--video", "--video-size",
                                               "--fps", "--camera", "--fov", "--snapshot"};
  if (!given.session_path.empty())
    throw std::invalid_argument("--options " + file + ": the session is the file's, not given beside it");
  for (const CLI::Option* o : run.get_options())
    if (o->count() > 0 && !o->get_lnames().empty() && !beside.count("--" + o->get_lnames()[0]))
      throw std::invalid_argument("--options " + file + ": --" + o->get_lnames()[0] +
                                  " is the file's to say (beside it only --out, --quiet and the video options)");
  walksim::RunOptions o = walksim::loadRunOptions(file);
  if (!given.out_dir.empty()) o.out_dir = given.out_dir;
  o.quiet = given.quiet;
  o.video = given.video;
  return o;
}

// Runs the chosen command; bad input becomes exit code 2 with the message naming where.
int dispatch(const std::function<int()>& command) {
  using namespace walksim;
  try {
    return command();
  } catch (const walker::OptionError& e) {  // a library's option, said as its flag
    std::fprintf(stderr, "walksim: %s%s: %s\n", flagOf(e.field).c_str(), e.value.empty() ? "" : (" " + e.value).c_str(),
                 e.expected.c_str());
    return kExitBadInput;
  } catch (const walker::InputError& e) {
    std::fprintf(stderr, "walksim: %s%s%s\n", e.kind(), *e.kind() ? ": " : "", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "walksim: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::logic_error& e) {  // walker::InvariantError and the standard library's own
    std::fprintf(stderr, "walksim: internal error (a bug; please report it with the command): %s\n", e.what());
    return kExitInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walksim: error: %s\n", e.what());
    return kExitError;
  }
}

// A run's folder, as the argument of render and plot.
void addRunFolder(CLI::App* cmd, std::string& dir) {
  cmd->add_option("dir", dir, "The run's output folder (trace.csv, footsteps.csv, run.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
}

CLI::App* addDiff(CLI::App& app, walksim::DiffCommand& dc) {
  CLI::App* diff = app.add_subcommand("diff", "Compare two runs (folders or trace files): exit 0 within tolerance, 1 not");
  diff->add_option("a", dc.a, "A run's folder or its trace.csv")->required();
  diff->add_option("b", dc.b, "Another")->required();
  diff->add_option("--tol", dc.tol, "COLUMN=VALUE: that column's absolute tolerance (COLUMN may end in *; * is every "
                                    "column; default 1e-9)")
      ->take_all();
  diff->add_option("--columns", dc.columns, "Compare only these columns (comma-separated)")->delimiter(',');
  diff->add_flag("--json", dc.json, "Print the comparison as JSON");
  return diff;
}

// A whole number of at least `least`, said plainly (CLI11's own range message prints DBL_MAX).
CLI::Validator atLeast(int least) {
  return CLI::Validator(
      [least](std::string& v) -> std::string {
        try {
          size_t used = 0;
          const long n = std::stol(v, &used);
          if (used == v.size() && n >= least) return {};
        } catch (const std::exception&) {
        }
        return "expected a whole number of at least " + std::to_string(least) + ", got " + v;
      },
      "INT>=" + std::to_string(least));
}

CLI::App* addSweep(CLI::App& app, walksim::SweepOptions& so, std::string& collect) {
  CLI::App* sw = app.add_subcommand("sweep", "Run a parameter sweep: every run its own process, results.csv a row each");
  sw->add_option("spec", so.spec_path, "Sweep spec YAML (base session, robot, config, axes)")->check(CLI::ExistingFile);
  sw->add_option("--jobs", so.jobs, "Runs at once (default: the cores available)")->check(atLeast(1));
  sw->add_option("--out", so.out_dir, "Output folder (default: out/<spec name>/)");
  sw->add_flag("--resume", so.resume, "Go on with the sweep in --out, skipping the runs finished");
  sw->add_flag("--quiet", so.quiet, "No progress on stderr");
  sw->add_flag("--slurm", so.slurm, "Submit the sweep to Slurm as a job array and a dependent collect job");
  sw->add_option("--partition", so.partition, "Slurm: the partition to submit to");
  sw->add_option("--array-max", so.array_max, "Slurm: at most this many tasks in the job array")->check(atLeast(1));
  sw->add_option("--task", so.task, "Run this task's share of the runs (index % K == I)")->check(atLeast(0));
  sw->add_option("--of", so.of, "The number of tasks K the runs are shared among")->check(atLeast(1));
  sw->add_option("--collect", collect, "Merge a sweep's task results into DIR/results.csv")->check(CLI::ExistingDirectory);
  return sw;
}

CLI::App* addPlotSweep(CLI::App& app, walksim::PlotSweepOptions& po) {
  CLI::App* ps = app.add_subcommand("plot-sweep", "Draw a heat map of a sweep's results over two axes");
  addRunFolder(ps, po.dir);
  ps->add_option("--x", po.x, "The axis across (default: the sweep's first)");
  ps->add_option("--y", po.y, "The axis up (default: the sweep's second)");
  ps->add_option("--value", po.value, "The results.csv column to colour by")->capture_default_str();
  ps->add_option("--reduce", po.reduce, "mean, min or max of the runs in a cell")->capture_default_str();
  ps->add_option("--where", po.where, "AXIS=VALUE: only these runs (repeatable)")->take_all();
  ps->add_option("--out", po.out, "The PNG (default: DIR/<value>-<x>-<y>.png)");
  return ps;
}

// Which of sweep's modes the flags ask for; std::invalid_argument when they do not fit.
int sweepCommand(const walksim::SweepOptions& so, const std::string& collect) {
  if (!collect.empty()) {
    if (!so.spec_path.empty()) throw std::invalid_argument("sweep --collect DIR: expected no spec");
    return walksim::collectSweep(collect);
  }
  if (so.spec_path.empty()) throw std::invalid_argument("sweep: expected a spec (SPEC.yaml), or --collect DIR");
  if ((so.task >= 0) != (so.of > 0)) throw std::invalid_argument("sweep: --task I and --of K go together");
  if (so.slurm && so.task >= 0) throw std::invalid_argument("sweep: --slurm submits the tasks, --task runs one: not both");
  if (!so.slurm && (!so.partition.empty() || so.array_max > 0))
    throw std::invalid_argument("sweep: --partition and --array-max are for --slurm");
  return so.slurm ? walksim::submitSweep(so) : walksim::runSweep(so);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"walksim: the linear MPC walker of Herdt, Perrin and Wieber (2010), driven by velocity"};
  app.require_subcommand(1);
  walksim::RunOptions opt;
  walksim::TeleopOptions topt;
  walksim::RenderOptions ropt;
  walksim::DiffCommand dc;
  RunFlags f, tf, sf;
  walksim::ServeOptions sopt;
  std::string run_size = "1280x720", render_size = "1280x720", teleop_size = "1280x720", serve_size = "1280x720", plot_dir;
  CLI::App* run_cmd = addRun(app, opt, f);
  addVideoOptions(run_cmd, opt.video, run_size);
  CLI::App* teleop = addTeleop(app, topt, tf);
  addVideoOptions(teleop, topt.run.video, teleop_size);
  CLI::App* serve = addServe(app, sopt, sf);
  addVideoOptions(serve, sopt.run.video, serve_size);
  CLI::App* render = app.add_subcommand("render", "Re-render a finished run's video and stills from its files");
  addRunFolder(render, ropt.dir);
  addVideoOptions(render, ropt.video, render_size);
  CLI::App* plot = app.add_subcommand("plot", "Redraw every figure of a finished run from its files");
  addRunFolder(plot, plot_dir);
  CLI::App* diff = addDiff(app, dc);
  walksim::SweepOptions so;
  std::string collect;
  CLI::App* sweep = addSweep(app, so, collect);
  walksim::PlotSweepOptions po;
  CLI::App* plot_sweep = addPlotSweep(app, po);
  std::string robot_path = walksim::defaultRobotPath();
  CLI::App* info = app.add_subcommand("robot-info", "Describe a robot: joints and limits, mass, CoM, feet");
  info->add_option("robot", robot_path, "Robot description YAML, or a URDF (with its .yaml beside it, or bare)")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  bool describe = false;
  info->add_flag("--describe", describe, "Print a starter robot description guessed from the URDF (> ROBOT.yaml)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // any bad option is bad input, said as walksim says it
    std::fprintf(stderr, "walksim: %s\nRun with --help for more information.\n", e.what());
    return walksim::kExitBadInput;
  }
  if ((f.hold && f.drive) || (tf.hold && tf.drive) || (sf.hold && sf.drive)) {
    std::fprintf(stderr, "walksim: --hold and --drive-robot: expected one of them, not both\n");
    return walksim::kExitBadInput;
  }
  if (info->parsed()) return dispatch([&] { return walksim::robotInfo(robot_path, describe); });
  if (sweep->parsed()) return dispatch([&] { return sweepCommand(so, collect); });
  if (plot_sweep->parsed()) return dispatch([&] { return walksim::plotSweep(po); });
  if (diff->parsed()) return dispatch([&] { return walksim::diffRuns(dc); });
  if (plot->parsed()) return dispatch([&] { return walksim::plotRun(plot_dir); });
  if (render->parsed())
    return dispatch([&] {
      telemetry::parseVideoSize(render_size, ropt.video.view.width, ropt.video.view.height);
      ropt.video_given = !ropt.video.path.empty();
      return walksim::renderRun(ropt);
    });
  if (teleop->parsed())
    return dispatch([&] {
      applyFlags(tf, topt.run);
      telemetry::parseVideoSize(teleop_size, topt.run.video.view.width, topt.run.video.view.height);
      return walksim::runTeleop(topt);
    });
  if (serve->parsed())
    return dispatch([&] {
      applyFlags(sf, sopt.run);
      telemetry::parseVideoSize(serve_size, sopt.run.video.view.width, sopt.run.video.view.height);
      return walksim::runServe(sopt);
    });
  return dispatch([&] {
    applyFlags(f, opt);
    if (!f.options.empty()) opt = fromOptionsFile(f.options, *run_cmd, opt);
    else if (opt.session_path.empty()) throw std::invalid_argument("run: a session file (or --options FILE) is required");
    telemetry::parseVideoSize(run_size, opt.video.view.width, opt.video.view.height);
    return walksim::runSession(opt);
  });
}
