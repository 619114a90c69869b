#include "telemetry/run_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <sys/resource.h>

namespace telemetry {
namespace {

nlohmann::json vertices(const walker::ConvexPolygon& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& v : p.vertices) a.push_back({v.x(), v.y()});
  return a;
}


}  // namespace


RunSummary::RunSummary(const std::string& path, nlohmann::json head, Clock::time_point started)
    : path_(path), j_(std::move(head)), started_(started) {}

void RunSummary::onTick(const walksim::Simulation& sim, const walksim::Tick& tick) {
  walker_.add(tick.times.walker);
  if (sim.physics()) {
    ik_.add(tick.times.ik);
    physics_.add(tick.times.physics);
    fall_.watch(sim);
    const walksim::Simulation::EstimateError err = sim.estimateError();
    est_com_error_ = std::max(est_com_error_, err.com);
    est_vel_error_ = std::max(est_vel_error_, err.com_vel);
  }
  if (tick.sample) {
    qp_.add(tick.times.qp);
    mpc_.add(tick.times.walker);
    const walker::MpcSample& s = sim.walker().lastSample();
    failures_ += s.status != walker::QpStatus::Optimal;
    saturated_ += s.saturated;
    short_ += s.short_x || s.short_y;
    short_x_ += s.short_x;
    short_y_ += s.short_y;
    iters_max_ = std::max(iters_max_, s.iterations);
  }
  max_violation_ = std::max(max_violation_, tick.cop_outside);
}

void RunSummary::onEnd(const walksim::Simulation& sim, const std::vector<walksim::Sink*>& reporting) {
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  const double sim_time = sim.last().t;  // less than the session's after a fall
  const walker::PatternGenerator& pg = sim.walker();
  const bool physics = sim.physics();
  T_ = sim.params().T;
  j_["mode"] = physics ? (sim.drivesRobot() ? "physics_ik" : "physics") : "open_loop";
  if (sim.drivesRobot()) {  // which of the switchable loops ran
    const walksim::WholeBodyController& c = *sim.controller();
    j_["control"] = {{"stabilizer", c.stabilizing()},
                     {"foot_feedback", c.options().foot_feedback},
                     {"feedforward", c.options().feedforward}};
  }
  if (physics) j_["robot"] = walksim::describe(sim.robot()->description(), sim.params().com_height);
  j_["cop_polygon"] = {{"left", vertices(pg.copPolygons().single)},
                       {"right", vertices(pg.copPolygons().single)},
                       {"double_left_stance", vertices(pg.copPolygons().double_left)},
                       {"double_right_stance", vertices(pg.copPolygons().double_right)}};
  j_["placement_polygon"] = vertices(pg.placement().right_from_left);
  const walker::ReferenceLimits& lim = pg.referenceLimits();
  j_["reference_limits"] = {{"vx_forward", lim.vx_forward}, {"vx_backward", lim.vx_backward}, {"vy", lim.vy}, {"wz", lim.wz}, {"accel", lim.accel}, {"yaw_accel", lim.yaw_accel}};
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : pg.events()) events.push_back({{"t", e.t}, {"what", e.what}});
  j_["walker_events"] = events;
  j_["walker_events_dropped"] = pg.eventsDropped();
  nlohmann::json tick = {{"mpc", walker_.json(true)}, {"telemetry", telemetry_.json(true)}};
  double total = tick["mpc"]["mean"].get<double>() + tick["telemetry"]["mean"].get<double>();
  if (physics) {
    tick["ik"] = ik_.json(true);
    tick["physics"] = physics_.json(true);
    total += tick["ik"]["mean"].get<double>() + tick["physics"]["mean"].get<double>();
  }
  tick["total_mean"] = total;
  j_["summary"] = {{"sim_time_s", sim_time},
                   {"wall_time_s", wall},
                   {"steps", static_cast<int>(pg.footsteps().size()) - 2},
                   {"qp", {{"solves", qp_.count()}, {"failures", failures_}, {"iters_max", iters_max_},
                           {"solve_us", qp_.json()}}},
                   {"saturated_samples", saturated_},
                   // MPC samples at which the mean velocity over whole gait periods fell short of
                   // the (saturated) command, in all and by axis
                   {"short_of_command_samples", {{"any", short_}, {"vx", short_x_}, {"vy", short_y_}}},
                   {"mpc_step_us", mpc_.json()},
                   {"tick_us", tick},
                   {"max_cop_violation_m", std::max(0.0, max_violation_)}};
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  j_["summary"]["peak_rss_mb"] = ru.ru_maxrss / 1024.0;  // the process's high-water mark
  j_["summary"]["interrupted"] = interrupted_.empty() ? nlohmann::json(nullptr) : nlohmann::json(interrupted_);
  j_["summary"]["diverged"] = sim.diverged();
  j_["summary"]["diverged_at_s"] = sim.diverged() ? nlohmann::json(sim.divergeTime()) : nlohmann::json(nullptr);
  if (physics) {
    j_["summary"]["fallen"] = sim.fallen();
    j_["summary"]["fall_time_s"] = sim.fallen() ? nlohmann::json(sim.fallTime()) : nlohmann::json(nullptr);
    // what the run saw in the second before the fall: a lead for the user
    if (sim.fallen()) j_["summary"]["fall_leads"] = fall_.leads(sim.fallTime());
    j_["summary"]["realtime_factor"] = sim_time / wall;
    j_["summary"]["physics_tick_us"] = physics_.json();
    // which state the controller and the walker took, and how far the estimate was from the truth
    j_["summary"]["state"] = {{"source", sim.stateSource() == walksim::StateSource::Truth ? "truth" : "estimated"},
                              {"com_error_max_m", est_com_error_},
                              {"com_vel_error_max_m", est_vel_error_}};
    // the landed feet against their plan (not the initial stances): where the simulator measures
    // them, and where the robot's own estimate put them (the frame a plan made on it lives in)
    double worst = 0, worst_estimated = 0;
    int n = 0;
    for (const walker::Footstep& s : sim.walker().footsteps()) {
      if (s.index < 2) continue;
      const Eigen::Vector3d &m = sim.landings()[s.index], &e = sim.estimatedLandings()[s.index];
      worst = std::max(worst, std::hypot(m.x() - s.x, m.y() - s.y));
      worst_estimated = std::max(worst_estimated, std::hypot(e.x() - s.x, e.y() - s.y));
      ++n;
    }
    j_["summary"]["landings"] = {{"count", n}, {"error_max_m", worst}, {"estimated_error_max_m", worst_estimated}};
  }
  for (const walksim::Sink* s : reporting) s->report(j_["summary"]);
  std::ofstream f(path_);
  f << j_.dump(2) << "\n";
  f.close();
  if (!f) throw std::runtime_error(path_ + ": cannot write");
}

void RunSummary::print(const std::string& name, const std::string& out_dir) const {
  const auto& s = j_["summary"];
  const bool physics = j_["mode"] != "open_loop";
  const char* ended = physics && s["fallen"].get<bool>() ? ", FELL"
                      : s["diverged"].get<bool>()      ? ", DIVERGED (a non-finite state)"
                      : !s["interrupted"].is_null()    ? ", INTERRUPTED"
                                                       : "";
  std::printf("walksim: %s: %.1f s simulated in %.2f s wall (%s), %d steps, %d QP failures%s; outputs in %s\n",
              name.c_str(), s["sim_time_s"].get<double>(), s["wall_time_s"].get<double>(),
              physics ? "physics" : "open loop", s["steps"].get<int>(), s["qp"]["failures"].get<int>(), ended,
              out_dir.c_str());
  if (physics && s["fallen"].get<bool>() && s.contains("fall_leads") && !s["fall_leads"].empty())
    std::fprintf(stderr, "walksim: the robot fell at %.3f s; in the second before it: %s\n", s["fall_time_s"].get<double>(),
                 FallLeads::words(s["fall_leads"]).c_str());
  const auto& tu = s["tick_us"];
  std::printf("walksim: mean per tick: walker %.1f us", tu["mpc"]["mean"].get<double>());
  if (physics)
    std::printf(", IK %.1f us, physics %.1f us", tu["ik"]["mean"].get<double>(), tu["physics"]["mean"].get<double>());
  std::printf(", telemetry %.1f us\n", tu["telemetry"]["mean"].get<double>());
  if (s.contains("video")) printVideo(s["video"]);
  const auto& sh = s["short_of_command_samples"];
  if (const int n = sh["any"].get<int>(); n > 0) {
    const int x = sh["vx"].get<int>(), y = sh["vy"].get<int>();
    const std::string axes = x > 0 && y > 0 ? "vx and vy" : x > 0 ? "vx" : "vy";
    std::fprintf(stderr,
                 "walksim: warning: the command was beyond what the walker makes on average for %.1f s (%s short over "
                 "whole gait periods; run.json's summary.short_of_command_samples)\n",
                 n * T_, axes.c_str());
  }
}

void printVideo(const nlohmann::json& v) {
  const auto& f = v["frame_ms"];
  std::printf("walksim: video %s: %d frames %dx%d at %g fps, %.1f frames/s (per frame: render %.1f ms, readback %.1f, "
              "overlay %.1f, encode %.1f)\n",
              v["path"].get<std::string>().empty() ? "(stills only)" : v["path"].get<std::string>().c_str(),
              v["frames"].get<int>(), v["size"][0].get<int>(), v["size"][1].get<int>(), v["fps"].get<double>(),
              v["frames_per_s"].get<double>(), f["render"].get<double>(), f["readback"].get<double>(),
              f["overlay"].get<double>(), f["encode"].get<double>());
}

}  // namespace telemetry
