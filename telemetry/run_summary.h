#pragma once
// run.json, and the one place that keeps a run's statistics: QP solves and failures, the
// planned CoP's worst violation, and where each tick's wall time goes (the walker with its
// MPC, the controller's IK, the physics step, the other sinks), in memory that does not grow
// with the run's length. Written when the run ends.
#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/sink.h"
#include "telemetry/fall_leads.h"
#include "telemetry/timing_stats.h"

namespace telemetry {

class RunSummary : public walksim::Sink {
 public:
  using Clock = std::chrono::steady_clock;
  // head: what the driver knows (the session, the parameters, ...), kept as run.json's top
  // level; started: when the run began (its wall time counts from there).
  RunSummary(const std::string& path, nlohmann::json head, Clock::time_point started);
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override;
  // The wall time the other sinks took on the last tick.
  void addSinkTime(double us) { telemetry_.add(us); }
  void onEnd(const walksim::Simulation& sim) override { onEnd(sim, {}); }
  // With the reports of these sinks in the summary.
  void onEnd(const walksim::Simulation& sim, const std::vector<walksim::Sink*>& reporting);

  // The run was stopped by this signal (SIGINT, SIGTERM) at a tick boundary.
  void interrupted(const std::string& signal) { interrupted_ = signal; }
  const nlohmann::json& json() const { return j_; }
  // The two summary lines on stdout: what ran, and the mean time per tick of each part; on
  // stderr a warning when the walker fell short of the command on average.
  void print(const std::string& name, const std::string& out_dir) const;

 private:
  std::string path_;
  nlohmann::json j_;
  Clock::time_point started_;
  TimingStats walker_, ik_, physics_, telemetry_, qp_, mpc_;  // [us] per tick; qp_, mpc_ per sample
  int failures_ = 0, iters_max_ = 0, saturated_ = 0;
  int short_ = 0, short_x_ = 0, short_y_ = 0;  // samples whose command was not reached on average
  double T_ = 0.0;                             // the MPC's sample period [s]
  double max_violation_ = 0.0;
  double est_com_error_ = 0.0, est_vel_error_ = 0.0;  // the state estimate's worst, against the truth (physics)
  std::string interrupted_;
  FallLeads fall_;  // what the run saw before a fall
};

// The video's line on stdout (its run.json section).
void printVideo(const nlohmann::json& video);


}  // namespace telemetry
