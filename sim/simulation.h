#pragma once
// The simulation loop, one control tick at a time, for every front end (`walksim run`, and any
// other driver): the walker plans; with a robot, the controller turns its reference into servo
// targets and Bullet steps the humanoid; the robot's measurement goes back to the controller
// and, through the foot feedback, to the walker. Without a robot the walker runs open loop.
//
//   command --> PatternGenerator::tick --> WalkingReference
//                   ^                           |
//                   | foot feedback             v
//               Measurement <-- SimulatedRobot::step <-- WholeBodyController::track
//
// Each step() returns what happened on that tick; sinks (sim/sink.h) read the rest of the
// state from the Simulation. Single-threaded and fixed-step: a run is a pure function of the
// robot, the parameters and the commands, bit for bit.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "walker/control/controller.h"
#include "walker/control/state_estimator.h"
#include "sim/robot.h"
#include "sim/tick_record.h"
#include "sim/world.h"
#include "walker/mpc/pattern_generator.h"

namespace walksim {

// What the controller and the walker take as the robot's state.
enum class StateSource {
  Estimated,  // the state estimator's, from the robot's sensors (walker/control/state_estimator.h)
  Truth,      // Bullet's own (the default, until the estimated loop takes pushes as well)
};

struct SimulationOptions {
  bool drive_robot = true;  // walker -> IK -> servo targets; false: the servo holds half-sitting
  ControllerOptions control;
  StateSource state = StateSource::Estimated;
  const World* world = nullptr;  // its boxes stand (or slide) in physics as solid obstacles; must outlive it
};

// The robot's state as the controller and the walker see it: the estimate's or the truth's.
struct ObservedState {
  Eigen::Vector3d com{0, 0, 0}, com_vel{0, 0, 0};
  Eigen::Vector4d sole[2];  // x, y, z, yaw
};

// Wall time of one tick's parts [us] (diagnostics: never traced).
struct TickTimes {
  double walker = 0;   // interpolation, and the MPC at a sample
  double ik = 0;       // the controller: stabiliser, IK, servo targets (physics only)
  double physics = 0;  // the Bullet step with its sensors (physics only)
  double qp = 0;       // the translation QP's solve, at a sample
};

// What one step() did.
struct Tick {
  int64_t n = 0;         // the tick's number: t = n * control_dt
  double t = 0.0;
  bool sample = false;   // an MPC sample (the QPs were solved on this tick)
  bool fell = false;     // the robot fell on this tick (it stays fallen())
  bool diverged = false; // a non-finite state appeared on this tick (it stays diverged())
  size_t landed = 0;     // footsteps that touched down on this tick (the last ones of footsteps())
  double cop_outside = 0.0;  // how far the planned CoP lies outside the soles on the ground [m]
  TickTimes times;
};

class Simulation {
 public:
  // robot: null for the walker alone, open loop; otherwise it must outlive the Simulation.
  // params: validated, and adapted to the robot (adaptToRobot).
  Simulation(const RobotDescription* robot, const walker::WalkerParams& params, const SimulationOptions& o = {});
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // A force at the CoM of `link` (world frame [N]) for `duration` seconds from the next tick;
  // ignored open loop.
  void push(int link, const Eigen::Vector3d& force, double duration);
  // The pushes applied so far (physics), when they began, for the figures.
  struct AppliedPush {
    double t;
    Eigen::Vector3d force;  // world frame [N]
    double duration;
  };
  const std::vector<AppliedPush>& pushLog() const { return push_log_; }
  // What the command source's visual servo knew at the next step, for its record (the walker
  // never reads it).
  void noteServo(const ServoRecord& s) { servo_ = s; }
  const ServoRecord& servo() const { return servo_; }
  // Advance one control tick under this velocity command (trunk frame); the first step is t = 0.
  const Tick& step(const walker::VelocityCommand& cmd);

  int64_t nextTick() const { return n_; }
  double nextTime() const { return n_ * p_.control_dt; }
  const Tick& last() const { return tick_; }
  // The record of the last tick (sim/tick_record.h): made when first asked for after a step,
  // so that a tick nobody records costs nothing, and every sink reads the same one.
  const FrameState& record() const {
    if (record_at_ != n_) {
      fillRecord(*this, record_);
      record_at_ = n_;
    }
    return record_;
  }
  const walker::WalkerParams& params() const { return p_; }
  const walker::PatternGenerator& walker() const { return *pg_; }
  const walker::WalkingReference& reference() const { return pg_->reference(); }
  const walker::VelocityCommand& command() const { return pg_->command(); }
  bool physics() const { return robot_ != nullptr; }
  bool drivesRobot() const { return robot_ && o_.drive_robot; }
  // physics only (null open loop)
  const SimulatedRobot* robot() const { return robot_.get(); }
  const WholeBodyController* controller() const { return controller_.get(); }
  const Measurement& measured() const { return robot_->measured(); }  // the truth
  const StateEstimate& estimate() const { return estimator_->estimate(); }
  // How far the estimate is from the truth now: the CoM (m), its horizontal velocity (m/s), and
  // the angle between the estimated and the true "up" of the base (rad). The trace and the run's
  // summary both report it.
  struct EstimateError {
    double com = 0, com_vel = 0, tilt = 0;
  };
  EstimateError estimateError() const;
  // What the controller and the walker took as the robot's state on the last tick (physics).
  const ObservedState& observed() const { return observed_; }
  StateSource stateSource() const { return o_.state; }
  // the measured sole (x, y, yaw) of each footstep when it touched down, by its index
  const std::vector<Eigen::Vector3d>& landings() const { return landed_; }
  // and where the robot's own state estimator put it then (the frame its plan lives in when it
  // walks on its estimate: against the plan, this is how well it put its foot where it meant to,
  // without the odometry's drift)
  const std::vector<Eigen::Vector3d>& estimatedLandings() const { return landed_est_; }
  bool fallen() const { return fall_tick_ >= 0; }
  double fallTime() const { return fall_tick_ * p_.control_dt; }
  // A non-finite number in the walker's reference or the robot's measurement: the run must end.
  bool diverged() const { return diverge_tick_ >= 0; }
  double divergeTime() const { return diverge_tick_ * p_.control_dt; }

 private:
  bool finite(const walker::WalkingReference& r) const;
  void observe();
  const walker::WalkerParams p_;
  const SimulationOptions o_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<WholeBodyController> controller_;
  std::unique_ptr<StateEstimator> estimator_;
  ObservedState observed_;
  std::unique_ptr<walker::PatternGenerator> pg_;
  struct Push {
    int link;
    Eigen::Vector3d force;
    double duration;
  };
  std::vector<Push> pushes_;  // to apply at the next tick
  std::vector<AppliedPush> push_log_;
  std::vector<Eigen::Vector3d> landed_, landed_est_;
  size_t footsteps_ = 0;  // footsteps() seen by the last tick
  int64_t n_ = 0;
  int64_t fall_tick_ = -1;
  int64_t diverge_tick_ = -1;
  Tick tick_;
  ServoRecord servo_;
  mutable FrameState record_;
  mutable int64_t record_at_ = -1;  // nextTick() when record_ was made
};

}  // namespace walksim
