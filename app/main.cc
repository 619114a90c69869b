// walksim: a humanoid driven by velocity, walking "without thinking about it".
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/config.h"
#include "app/run.h"
#include "app/robot_description.h"
#include "app/robot_info.h"
#include "app/session.h"

int main(int argc, char** argv) {
  CLI::App app{"walksim: the linear MPC walker of Herdt, Perrin and Wieber (2010), driven by velocity"};
  app.require_subcommand(1);

  walksim::RunOptions opt;
  bool no_physics = false;
  CLI::App* run = app.add_subcommand("run", "Run a session: writes trace.csv, footsteps.csv, run.json and plots");
  run->add_option("session", opt.session_path, "Session YAML (duration and timed velocity events)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_flag("--no-physics", no_physics, "Run the walker alone, open loop (no simulated robot)");
  bool hold = false, drive = false, no_stabilizer = false, no_foot_feedback = false, no_feedforward = false;
  run->add_flag("--hold", hold, "Physics: the servo holds the half-sitting posture while the walker plans");
  run->add_flag("--drive-robot", drive, "Physics: the walker drives the robot through whole-body IK (the default)");
  run->add_flag("--no-stabilizer", no_stabilizer, "Physics: drive the robot open loop, without the DCM stabiliser");
  run->add_flag("--no-foot-feedback", no_foot_feedback,
                "Physics: the walker plans from its own feet, not from the measured soles on the ground");
  run->add_flag("--no-feedforward", no_feedforward,
                "Physics: the joint servo without the static torques of the planned ground reaction (PD alone)");
  run->add_option("--robot", opt.robot_path, "Robot description YAML (default: the walksim humanoid)")
      ->check(CLI::ExistingFile);
  run->add_option("--out", opt.out_dir, "Output folder (default: out/<session name>/)");
  run->add_option("--config", opt.config_path, "YAML file overriding walker parameters")->check(CLI::ExistingFile);
  run->add_option("--trace-rate", opt.trace_rate, "Trace rows per simulated second (a divisor of 1000)")
      ->capture_default_str();
  run->add_option("--dump-qp", opt.dump_qp, "Write every translation QP of the run to this file");
  bool no_plots = false;
  run->add_flag("--no-plots", no_plots, "Skip the PNG plots");
  run->add_flag("--quiet", opt.quiet, "No progress line on stderr (it shows only on a terminal)");

  std::string robot_path = walksim::defaultRobotPath();
  CLI::App* info = app.add_subcommand("robot-info", "Describe a robot: joints and limits, mass, CoM, feet");
  info->add_option("robot", robot_path, "Robot description YAML, or a URDF with its .yaml beside it")
      ->check(CLI::ExistingFile)
      ->capture_default_str();

  CLI11_PARSE(app, argc, argv);
  if (hold && drive) {
    std::fprintf(stderr, "walksim: --hold and --drive-robot: expected one of them, not both\n");
    return 2;
  }
  opt.plots = !no_plots;
  try {
    if (info->parsed()) return walksim::robotInfo(robot_path);
    opt.physics = !no_physics;
    opt.drive_robot = !hold;
    opt.stabilizer = !no_stabilizer;
    opt.foot_feedback = !no_foot_feedback;
    opt.feedforward = !no_feedforward;
    return walksim::runSession(opt);
  } catch (const walksim::SessionError& e) {
    std::fprintf(stderr, "walksim: session error: %s\n", e.what());
    return 2;
  } catch (const walksim::ConfigError& e) {
    std::fprintf(stderr, "walksim: config error: %s\n", e.what());
    return 2;
  } catch (const walker::RobotModelError& e) {
    std::fprintf(stderr, "walksim: robot error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walksim: error: %s\n", e.what());
    return 1;
  }
}
