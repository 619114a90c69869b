#include "app/open_loop_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/config.h"
#include "telemetry/csv_writer.h"
#include "telemetry/plots.h"
#include "telemetry/qp_dump.h"
#include "walker/pattern_generator.h"

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json percentiles(std::vector<double> v) {
  if (v.empty()) return {{"median", 0.0}, {"p99", 0.0}, {"max", 0.0}};
  std::sort(v.begin(), v.end());
  auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * (v.size() - 1) + 0.5))]; };
  return {{"median", q(0.5)}, {"p99", q(0.99)}, {"max", v.back()}};
}

nlohmann::json vertices(const walker::ConvexPolygon& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& v : p.vertices) a.push_back({v.x(), v.y()});
  return a;
}

// Distance of the planned CoP outside the support polygon at this tick (<= 0 inside):
// the stance sole in single support, the hull of both soles in double support.
double copViolation(const walker::WalkingReference& r, const walker::CopPolygons& cop) {
  auto sole = [&](int f) {
    std::vector<Eigen::Vector2d> pts;
    const Eigen::Matrix2d R = walker::rot2(r.foot[f].yaw);
    for (const auto& v : cop.single.vertices) pts.push_back(Eigen::Vector2d(r.foot[f].x, r.foot[f].y) + R * v);
    return pts;
  };
  if (r.foot[0].contact && r.foot[1].contact) {
    auto pts = sole(0);
    const auto b = sole(1);
    pts.insert(pts.end(), b.begin(), b.end());
    return walker::convexHull(pts).violation(r.cop);
  }
  const int f = r.foot[0].contact ? 0 : 1;
  return walker::ConvexPolygon::fromVertices(sole(f)).violation(r.cop);
}

const std::vector<std::string> kTraceColumns = {
    "t", "phase", "ref_vx", "ref_vy", "ref_wz", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_ax", "com_ay",
    "trunk_yaw", "trunk_wz", "cop_x", "cop_y", "lfoot_x", "lfoot_y", "lfoot_z", "lfoot_yaw", "rfoot_x", "rfoot_y",
    "rfoot_z", "rfoot_yaw", "qp_iters", "qp_active", "qp_status",
    // extra columns
    "yaw_qp_iters", "yaw_qp_status", "lcontact", "rcontact"};

}  // namespace

int runOpenLoop(const RunOptions& opt) {
  const auto wall0 = Clock::now();
  const Session session = loadSession(opt.session_path);
  walker::WalkerParams params;
  if (!opt.config_path.empty()) loadConfig(opt.config_path, params);
  walker::validate(params);
  if (!(opt.trace_rate > 0) || !std::isfinite(opt.trace_rate))
    throw std::runtime_error("--trace-rate: expected a positive rate in Hz");
  const double every_d = 1.0 / (opt.trace_rate * params.control_dt);
  const int64_t every = std::llround(every_d);
  if (every < 1 || std::abs(every_d - every) > 1e-9)
    throw std::runtime_error("--trace-rate: expected a divisor of the control rate (" +
                             std::to_string(1.0 / params.control_dt) + " Hz), got " + std::to_string(opt.trace_rate));

  const std::filesystem::path out = opt.out_dir.empty() ? std::filesystem::path("out") / session.name : std::filesystem::path(opt.out_dir);
  std::filesystem::create_directories(out);

  walker::PatternGenerator pg(params);
  telemetry::CsvWriter trace;
  trace.open((out / "trace.csv").string(), kTraceColumns);
  telemetry::QpDump dump;
  if (!opt.dump_qp.empty()) dump.open(opt.dump_qp);

  const int64_t ticks = std::llround(session.duration / params.control_dt);
  const int tps = params.ticksPerSample();
  std::vector<double> mpc_us, qp_us;
  mpc_us.reserve(ticks / tps + 1);
  qp_us.reserve(ticks / tps + 1);
  int failures = 0, iters_max = 0, solves = 0;
  double max_violation = 0.0;
  SessionPlayer player(session);
  std::vector<double> plot_t, plot_vx, plot_vy, plot_rvx, plot_rvy, plot_cx, plot_cy, plot_zx, plot_zy, plot_yaw,
      plot_lyaw, plot_ryaw;

  for (int64_t n = 0; n <= ticks; ++n) {
    const double t = n * params.control_dt;
    const walker::VelocityCommand& cmd = player.commandAt(t);
    pg.setCommand(cmd);
    const bool sample = n % tps == 0;
    const auto t0 = Clock::now();
    const walker::WalkingReference& r = pg.tick();
    const auto t1 = Clock::now();
    if (sample) {
      mpc_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      qp_us.push_back(pg.lastQpMicroseconds());
      ++solves;
      const auto& s = pg.lastSample();
      failures += s.status != walker::QpStatus::Optimal;
      iters_max = std::max(iters_max, s.iterations);
      if (!opt.dump_qp.empty()) dump.write(solves - 1, t, pg.translation().problem(), pg.translation().result());
    }
    max_violation = std::max(max_violation, copViolation(r, pg.copPolygons()));
    if (n % every != 0) continue;
    const auto& s = pg.lastSample();
    trace.num(t).text(r.phase).num(cmd.vx).num(cmd.vy).num(cmd.wz);
    trace.num(r.com[0]).num(r.com[1]).num(r.com[2]).num(r.com_vel[0]).num(r.com_vel[1]);
    trace.num(r.com_acc[0]).num(r.com_acc[1]).num(r.trunk_yaw).num(r.trunk_rate).num(r.cop[0]).num(r.cop[1]);
    for (int f = 0; f < 2; ++f) trace.num(r.foot[f].x).num(r.foot[f].y).num(r.foot[f].z).num(r.foot[f].yaw);
    trace.integer(s.iterations).integer(s.active).text(walker::toString(s.status));
    trace.integer(s.yaw_iterations).text(walker::toString(s.yaw_status));
    trace.integer(r.foot[0].contact).integer(r.foot[1].contact);
    trace.endRow();
    if (opt.plots) {
      plot_t.push_back(t);
      plot_vx.push_back(r.com_vel[0]);
      plot_vy.push_back(r.com_vel[1]);
      const Eigen::Vector2d v = walker::rot2(r.trunk_yaw) * Eigen::Vector2d(cmd.vx, cmd.vy);
      plot_rvx.push_back(v.x());
      plot_rvy.push_back(v.y());
      plot_cx.push_back(r.com[0]);
      plot_cy.push_back(r.com[1]);
      plot_zx.push_back(r.cop[0]);
      plot_zy.push_back(r.cop[1]);
      plot_yaw.push_back(r.trunk_yaw);
      plot_lyaw.push_back(r.foot[0].yaw);
      plot_ryaw.push_back(r.foot[1].yaw);
    }
  }
  trace.close();

  // footsteps.csv
  {
    telemetry::CsvWriter fs;
    fs.open((out / "footsteps.csv").string(), {"index", "foot", "t_liftoff", "t_touchdown", "x", "y", "yaw"});
    for (const auto& s : pg.footsteps()) {
      fs.integer(s.index).text(walker::name(s.foot).data());
      if (s.t_liftoff < 0) fs.empty();
      else fs.num(s.t_liftoff);
      fs.num(s.t_touchdown).num(s.x).num(s.y).num(s.yaw);
      fs.endRow();
    }
  }

  if (opt.plots) {
    std::vector<telemetry::FootRect> feet;
    for (const auto& s : pg.footsteps()) feet.push_back({s.x, s.y, s.yaw, s.foot == walker::Foot::Left});
    telemetry::plotTopView((out / "topview.png").string(), session.name + ": CoM (red), CoP (black), footsteps",
                           {{plot_zx, plot_zy, 0, 0, 0, "CoP", 1}, {plot_cx, plot_cy, 30, 30, 220, "CoM", 2}}, feet,
                           params.foot_length, params.foot_width);
    telemetry::plotLines((out / "velocity.png").string(), session.name + ": CoM velocity and reference (world frame)",
                         "t [s]", "m/s",
                         {{plot_t, plot_rvx, 220, 120, 30, "ref vx", 1},
                          {plot_t, plot_rvy, 140, 200, 90, "ref vy", 1},
                          {plot_t, plot_vx, 30, 30, 220, "com vx", 2},
                          {plot_t, plot_vy, 30, 140, 240, "com vy", 2}});
    telemetry::plotLines((out / "orientation.png").string(), session.name + ": yaw of trunk and feet", "t [s]",
                         "rad",
                         {{plot_t, plot_yaw, 30, 30, 220, "trunk", 2},
                          {plot_t, plot_lyaw, 200, 140, 60, "left foot", 2},
                          {plot_t, plot_ryaw, 60, 160, 60, "right foot", 2}});
  }

  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  nlohmann::json j;
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : session.events) {
    nlohmann::json x = {{"t", e.t}};
    if (e.kind == SessionEvent::Kind::Set) {
      nlohmann::json set;
      if (e.vx) set["vx"] = *e.vx;
      if (e.vy) set["vy"] = *e.vy;
      if (e.wz) set["wz"] = *e.wz;
      x["set"] = set;
    } else if (e.kind == SessionEvent::Kind::Stop) {
      x["stop"] = nlohmann::json::object();
    } else {
      x["push"] = {{"force", e.force}, {"duration", e.push_duration}, {"link", e.link}};
    }
    ev.push_back(x);
  }
  j["session"] = {{"name", session.name}, {"path", session.path}, {"duration", session.duration}, {"events", ev}};
  j["mode"] = "open_loop";
  j["params"] = toJson(params);
  j["cop_polygon"] = {{"left", vertices(pg.copPolygons().single)},
                      {"right", vertices(pg.copPolygons().single)},
                      {"double_left_stance", vertices(pg.copPolygons().double_left)},
                      {"double_right_stance", vertices(pg.copPolygons().double_right)}};
  j["placement_polygon"] = vertices(pg.placement().right_from_left);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : pg.events()) events.push_back({{"t", e.t}, {"what", e.what}});
  j["walker_events"] = events;
  j["summary"] = {{"sim_time_s", ticks * params.control_dt},
                  {"wall_time_s", wall},
                  {"steps", static_cast<int>(pg.footsteps().size()) - 2},
                  {"qp", {{"solves", solves}, {"failures", failures}, {"iters_max", iters_max},
                          {"solve_us", percentiles(qp_us)}}},
                  {"mpc_step_us", percentiles(mpc_us)},
                  {"max_cop_violation_m", std::max(0.0, max_violation)}};
  std::ofstream(out / "run.json") << j.dump(2) << "\n";
  std::printf("walksim: %s: %.1f s simulated in %.2f s wall, %d steps, %d QP failures; outputs in %s\n",
              session.name.c_str(), ticks * params.control_dt, wall, static_cast<int>(pg.footsteps().size()) - 2,
              failures, out.string().c_str());
  return 0;
}

}  // namespace walksim
