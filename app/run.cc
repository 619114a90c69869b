#include "app/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "app/config.h"
#include "app/robot_description.h"
#include "physics/humanoid.h"
#include "walker/dcm_stabilizer.h"
#include "walker/ik.h"
#include "walker/static_torques.h"
#include "telemetry/csv_writer.h"
#include "telemetry/plots.h"
#include "telemetry/qp_dump.h"
#include "walker/pattern_generator.h"

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;

double us(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::micro>(b - a).count(); }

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

// Where each control tick's time goes: the walker (interpolation, and the MPC at its samples),
// the IK and servo targets, the physics step with its sensors, and the trace and plot rows.
struct TickTimes {
  std::vector<double> mpc, ik, physics, telemetry;
  void reserve(int64_t n, bool physics_on) {
    mpc.reserve(n);
    telemetry.reserve(n);
    if (physics_on) {
      ik.reserve(n);
      physics.reserve(n);
    }
  }
  // the walker's times at its MPC samples (every tps-th tick, from the first)
  std::vector<double> mpcSamples(int tps) const {
    std::vector<double> v;
    for (size_t n = 0; n < mpc.size(); n += tps) v.push_back(mpc[n]);
    return v;
  }
  static nlohmann::json part(const std::vector<double>& v) {
    nlohmann::json j = percentiles(v);
    double sum = 0;
    for (double x : v) sum += x;
    j["mean"] = v.empty() ? 0.0 : sum / v.size();
    return j;
  }
  nlohmann::json json(bool physics_on) const {
    nlohmann::json j = {{"mpc", part(mpc)}, {"telemetry", part(telemetry)}};
    if (physics_on) {
      j["ik"] = part(ik);
      j["physics"] = part(physics);
    }
    double total = j["mpc"]["mean"].get<double>() + j["telemetry"]["mean"].get<double>();
    if (physics_on) total += j["ik"]["mean"].get<double>() + j["physics"]["mean"].get<double>();
    j["total_mean"] = total;
    return j;
  }
};

const std::vector<std::string> kTraceColumns = {
    "t", "phase", "ref_vx", "ref_vy", "ref_wz", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_ax", "com_ay",
    "trunk_yaw", "trunk_wz", "cop_x", "cop_y", "lfoot_x", "lfoot_y", "lfoot_z", "lfoot_yaw", "rfoot_x", "rfoot_y",
    "rfoot_z", "rfoot_yaw", "qp_iters", "qp_active", "qp_status",
    // extra columns
    "yaw_qp_iters", "yaw_qp_status", "lcontact", "rcontact"};

// Yaw of a rotation (Z-Y-X convention).
double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// The simulated robot and what its sensors say, tick by tick.
struct Rig {
  RobotDescription robot;
  std::unique_ptr<physics::Humanoid> h;
  std::unique_ptr<walker::WholeBodyIk> ik;
  walker::RobotData data;
  double nominal_height = 0;  // trunk link height in half-sitting
  // the IK's solution (warm start of the next tick) and the last servo target
  Eigen::Isometry3d ik_base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd ik_q, q_prev, dq_ref;
  walker::IkTargets targets;
  walker::IkResult ik_result;
  std::unique_ptr<walker::DcmStabilizer> stabilizer;  // null: switched off
  walker::StaticTorques statics;
  bool feedforward = true;  // the static torques fed forward to the servo

  explicit Rig(const std::string& path) : robot(loadRobot(path)), data(robot.model), statics(robot.model, physics::kGravity) {
    const auto feet = robot.footLinks();
    const auto soles = robot.soleCenters();
    h = std::make_unique<physics::Humanoid>(robot.model, feet.data(), robot.physics, robot.half_sitting_base,
                                            robot.half_sitting);
    ik = std::make_unique<walker::WholeBodyIk>(robot.model, robot.trunk_index, feet.data(), soles.data());
    walker::forwardKinematics(robot.model, robot.half_sitting_base, robot.half_sitting, data);
    nominal_height = data.pose[robot.trunk_index].translation().z();
    ik_base = robot.half_sitting_base;
    ik_q = q_prev = robot.half_sitting;
    dq_ref = Eigen::VectorXd::Zero(robot.model.nq());
  }
  // The walker starts from the robot as it stands: its CoM and its soles.
  walker::StartPose startPose() {
    walker::forwardKinematics(robot.model, robot.half_sitting_base, robot.half_sitting, data);
    walker::StartPose s;
    s.com = walker::centerOfMass(robot.model, data).head<2>();
    for (int f = 0; f < 2; ++f) {
      const Eigen::Isometry3d T = robot.sole(f, data).pose;
      s.feet[f] = {T.translation().x(), T.translation().y(), yawOf(T.linear())};
    }
    return s;
  }
  // The walker's parameters that describe the robot: taken from it unless the config set them.
  void adapt(walker::WalkerParams& p, const std::set<std::string>& set_by_config) {
    const walker::StartPose s = startPose();  // also leaves the half-sitting kinematics in `data`
    if (!set_by_config.count("com_height")) p.com_height = walker::centerOfMass(robot.model, data).z();
    if (!set_by_config.count("feet_distance"))
      p.feet_distance = std::hypot(s.feet[0].x - s.feet[1].x, s.feet[0].y - s.feet[1].y);
    if (!set_by_config.count("foot_length")) p.foot_length = std::min(robot.feet[0].length, robot.feet[1].length);
    if (!set_by_config.count("foot_width")) p.foot_width = std::min(robot.feet[0].width, robot.feet[1].width);
    // (31): a foot turns from the trunk no further than its hip's yaw joint allows, less a margin
    // for the IK (beyond it the sole's yaw target is out of reach and the swing leg jerks)
    double in = p.foot_trunk_angle_in, out = p.foot_trunk_angle_out;
    for (int f = 0; f < 2; ++f) {
      double lo, hi;  // the yaw the hip allows the foot, about the world's z
      if (!hipYawRange(f, lo, hi)) continue;
      const double inward = f == 0 ? -lo : hi, outward = f == 0 ? hi : -lo;  // left turns in to -yaw
      in = std::min(in, inward - kHipYawMargin);
      out = std::min(out, outward - kHipYawMargin);
    }
    if (!set_by_config.count("foot_trunk_angle_in")) p.foot_trunk_angle_in = in;
    if (!set_by_config.count("foot_trunk_angle_out")) p.foot_trunk_angle_out = out;
  }
  static constexpr double kHipYawMargin = 0.03;  // [rad]
  // The limits of the vertical-axis joint nearest the trunk on foot f's chain (the hip yaw), as a
  // yaw of the foot about the world's z, from the kinematics in `data`; false if there is none.
  bool hipYawRange(int f, double& lo, double& hi) const {
    bool found = false;
    for (int l = robot.feet[f].link_index; robot.model.links()[l].parent_joint >= 0;) {
      const int ji = robot.model.links()[l].parent_joint;
      const walker::RobotJoint& j = robot.model.joints()[ji];
      const double az = data.axis[ji].z();
      if (j.q >= 0 && j.type == walker::RobotJoint::Type::Revolute && std::abs(az) > 0.9) {
        lo = az > 0 ? j.lower : -j.upper;
        hi = az > 0 ? j.upper : -j.lower;
        found = true;
      }
      l = j.parent;
    }
    return found;
  }
  // The walker's reference becomes joint targets (IK), with feed-forward velocities; the
  // stabiliser moves the CoM target against the measured DCM error.
  void track(const walker::WalkingReference& r, double dt) {
    targets.com = r.com;
    if (stabilizer)
      targets.com.head<2>() += stabilizer->offset(h->com().head<2>(), h->comVelocity().head<2>(), r.com.head<2>(),
                                                  r.com_vel.head<2>(), dt);
    targets.trunk = Eigen::AngleAxisd(r.trunk_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int f = 0; f < 2; ++f) {
      targets.sole[f].linear() = Eigen::AngleAxisd(r.foot[f].yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      targets.sole[f].translation() = Eigen::Vector3d(r.foot[f].x, r.foot[f].y, r.foot[f].z);
    }
    ik_result = ik->solve(targets, ik_base, ik_q);
    dq_ref = (ik_q - q_prev) / dt;
    q_prev = ik_q;
    if (!feedforward) {
      h->setTargets(ik_q, dq_ref);
      return;
    }
    // the planned ground reaction (the LIPM's, (7)-(8)) on the planned soles, held by the
    // static torques of the target configuration (whose kinematics the IK has computed)
    const walker::RobotData& target = ik->data();
    walker::SoleOnGround soles[2];
    bool contact[2];
    for (int f = 0; f < 2; ++f) {
      soles[f] = robot.sole(f, target);
      contact[f] = r.foot[f].contact;
    }
    walker::ContactForce cf[2];
    const int nc = walker::groundReaction(robot.model.mass(), physics::kGravity, r.com_acc, r.cop, soles, contact, cf);
    h->setTargets(ik_q, dq_ref, statics.compute(target, cf, nc));
  }
  // Until the walker drives the robot, the servo holds the half-sitting posture.
  void hold() {
    dq_ref.setZero();
    h->setTargets(robot.half_sitting, dq_ref);
    ik_result = {};
  }
  // Measured sole pose: position of the sole centre and yaw.
  Eigen::Vector4d sole(int f) const {
    const Eigen::Isometry3d T = h->linkPose(robot.feet[f].link_index);
    const Eigen::Vector3d c = T * robot.feet[f].center;
    return {c.x(), c.y(), c.z(), yawOf(T.linear())};
  }
  // A fall: the trunk below 80% of its nominal height or tilted more than 30 degrees.
  bool fallen() const {
    const Eigen::Isometry3d T = h->linkPose(robot.trunk_index);
    const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
    return T.translation().z() < 0.8 * nominal_height || tilt > 30.0 * M_PI / 180.0;
  }
};

}  // namespace

int runSession(const RunOptions& opt) {
  const auto wall0 = Clock::now();
  const Session session = loadSession(opt.session_path);
  walker::WalkerParams params;
  std::set<std::string> keys;
  if (!opt.config_path.empty()) loadConfig(opt.config_path, params, &keys);
  std::unique_ptr<Rig> rig;
  if (opt.physics) {
    rig = std::make_unique<Rig>(opt.robot_path.empty() ? defaultRobotPath() : opt.robot_path);
    // the walker plans for the robot's CoM height, stance and soles unless the config says otherwise
    rig->adapt(params, keys);
    if (opt.stabilizer && rig->robot.stabilizer.enabled)
      rig->stabilizer = std::make_unique<walker::DcmStabilizer>(rig->robot.stabilizer, params.com_height, params.g);
    rig->feedforward = opt.feedforward;
  }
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

  // the walker starts from the simulated robot's stance, or from the nominal one
  const auto pgp = rig ? std::make_unique<walker::PatternGenerator>(params, rig->startPose())
                       : std::make_unique<walker::PatternGenerator>(params);
  walker::PatternGenerator& pg = *pgp;
  telemetry::CsvWriter trace;
  std::vector<std::string> columns = kTraceColumns;
  if (rig) {
    for (const char* c : {"meas_com_x", "meas_com_y", "meas_com_z", "meas_cop_x", "meas_cop_y", "lcontact_fz",
                          "rcontact_fz", "fallen", "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy",
                          "base_qz", "meas_com_vx", "meas_com_vy", "meas_trunk_roll", "meas_trunk_pitch",
                          "meas_trunk_yaw", "meas_lfoot_x", "meas_lfoot_y", "meas_lfoot_z", "meas_lfoot_yaw",
                          "meas_rfoot_x", "meas_rfoot_y", "meas_rfoot_z", "meas_rfoot_yaw", "ik_residual"})
      columns.push_back(c);
    for (int k = 0; k < rig->robot.model.nq(); ++k) columns.push_back("q_" + rig->robot.model.qJoint(k).name);
  }
  trace.open((out / "trace.csv").string(), columns);
  telemetry::QpDump dump;
  if (!opt.dump_qp.empty()) dump.open(opt.dump_qp);

  const int64_t ticks = std::llround(session.duration / params.control_dt);
  const int tps = params.ticksPerSample();
  std::vector<double> qp_us;
  TickTimes tick_us;
  tick_us.reserve(ticks + 1, rig != nullptr);
  bool fallen = false;
  double fall_time = -1.0;
  int64_t last_tick = ticks;  // a fall ends the run early
  // measured pose of each footstep's sole when it touched down (physics): x, y, yaw
  std::vector<Eigen::Vector3d> landed;
  landed.reserve(1024);
  // pushes, in time order, become forces on the simulated robot
  size_t next_push = 0;
  std::vector<const SessionEvent*> pushes;
  for (const auto& e : session.events)
    if (e.kind == SessionEvent::Kind::Push) {
      if (rig && !e.link.empty() && rig->robot.model.linkIndex(e.link) < 0)
        throw SessionError(session.path + ":" + std::to_string(e.line) + ": push: no link '" + e.link +
                           "' in the robot " + rig->robot.model.name());
      pushes.push_back(&e);
    }
  qp_us.reserve(ticks / tps + 1);
  int failures = 0, iters_max = 0, solves = 0;
  double max_violation = 0.0;
  SessionPlayer player(session);
  std::vector<double> plot_t, plot_vx, plot_vy, plot_rvx, plot_rvy, plot_cx, plot_cy, plot_zx, plot_zy, plot_yaw,
      plot_lyaw, plot_ryaw, plot_mx, plot_my, plot_mvx, plot_mvy, plot_myaw;  // plot_m*: measured
  if (opt.plots)
    for (auto* v : {&plot_t, &plot_vx, &plot_vy, &plot_rvx, &plot_rvy, &plot_cx, &plot_cy, &plot_zx, &plot_zy,
                    &plot_yaw, &plot_lyaw, &plot_ryaw, &plot_mx, &plot_my, &plot_mvx, &plot_mvy, &plot_myaw})
      v->reserve(ticks / every + 2);

  // One trace row (and the plots' samples) of this tick.
  auto writeRow = [&](double t, const walker::VelocityCommand& cmd, const walker::WalkingReference& r,
                      const Eigen::Vector3d& meas_com, const Eigen::Vector2d& meas_cop) {
    const auto& s = pg.lastSample();
    // the measured trunk orientation, for the trace and the plots
    const Eigen::Matrix3d Rt = rig ? Eigen::Matrix3d(rig->h->linkPose(rig->robot.trunk_index).linear()) : Eigen::Matrix3d::Identity();
    trace.num(t).text(r.phase).num(cmd.vx).num(cmd.vy).num(cmd.wz);
    trace.num(r.com[0]).num(r.com[1]).num(r.com[2]).num(r.com_vel[0]).num(r.com_vel[1]);
    trace.num(r.com_acc[0]).num(r.com_acc[1]).num(r.trunk_yaw).num(r.trunk_rate).num(r.cop[0]).num(r.cop[1]);
    for (int f = 0; f < 2; ++f) trace.num(r.foot[f].x).num(r.foot[f].y).num(r.foot[f].z).num(r.foot[f].yaw);
    trace.integer(s.iterations).integer(s.active).text(walker::toString(s.status));
    trace.integer(s.yaw_iterations).text(walker::toString(s.yaw_status));
    trace.integer(r.foot[0].contact).integer(r.foot[1].contact);
    if (rig) {
      const auto& h = *rig->h;
      trace.num(meas_com.x()).num(meas_com.y()).num(meas_com.z()).num(meas_cop.x()).num(meas_cop.y());
      trace.num(h.foot(0).force.z()).num(h.foot(1).force.z()).integer(fallen ? 1 : 0);
      const Eigen::Quaterniond bq(h.basePose().linear());
      const Eigen::Vector3d bp = h.basePose().translation();
      trace.num(bp.x()).num(bp.y()).num(bp.z()).num(bq.w()).num(bq.x()).num(bq.y()).num(bq.z());
      const Eigen::Vector3d& cv = rig->h->comVelocity();
      trace.num(cv.x()).num(cv.y());
      // roll-pitch-yaw (Z-Y-X): yaw first, then pitch, then roll
      trace.num(std::atan2(Rt(2, 1), Rt(2, 2))).num(std::asin(std::clamp(-Rt(2, 0), -1.0, 1.0)));
      trace.num(yawOf(Rt));
      for (int f = 0; f < 2; ++f) {
        const Eigen::Vector4d so = rig->sole(f);
        trace.num(so[0]).num(so[1]).num(so[2]).num(so[3]);
      }
      trace.num(rig->ik_result.residual);
      for (int k = 0; k < rig->robot.model.nq(); ++k) trace.num(h.q()[k]);
    }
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
      if (rig) {
        plot_mx.push_back(meas_com.x());
        plot_my.push_back(meas_com.y());
        plot_mvx.push_back(rig->h->comVelocity().x());
        plot_mvy.push_back(rig->h->comVelocity().y());
        plot_myaw.push_back(yawOf(Rt));
      }
      plot_zx.push_back(r.cop[0]);
      plot_zy.push_back(r.cop[1]);
      plot_yaw.push_back(r.trunk_yaw);
      plot_lyaw.push_back(r.foot[0].yaw);
      plot_ryaw.push_back(r.foot[1].yaw);
    }
  };

  for (int64_t n = 0; n <= last_tick; ++n) {
    const double t = n * params.control_dt;
    const walker::VelocityCommand& cmd = player.commandAt(t);
    pg.setCommand(cmd);
    // foot feedback: one sample into each single support, the stance sole (landed a step
    // ago, now carrying the robot) is re-anchored where it is
    const walker::SupportState& sup = pg.support();
    if (rig && opt.drive_robot && opt.foot_feedback && n % tps == 0 && sup.phase == walker::SupportPhase::Single &&
        sup.start == n / tps - 1) {
      const Eigen::Vector4d so = rig->sole(static_cast<int>(sup.foot));
      pg.setMeasuredFoot(sup.foot, {so[0], so[1], so[3]});
    }
    const bool sample = n % tps == 0;
    const auto t0 = Clock::now();
    const walker::WalkingReference& r = pg.tick();
    const auto t1 = Clock::now();
    tick_us.mpc.push_back(us(t0, t1));
    if (sample) {
      qp_us.push_back(pg.lastQpMicroseconds());
      ++solves;
      const auto& s = pg.lastSample();
      failures += s.status != walker::QpStatus::Optimal;
      iters_max = std::max(iters_max, s.iterations);
      if (!opt.dump_qp.empty()) dump.write(solves - 1, t, pg.translation().problem(), pg.translation().result());
    }
    max_violation = std::max(max_violation, r.copOutside(pg.copPolygons()));
    Eigen::Vector3d meas_com(0, 0, 0);
    Eigen::Vector2d meas_cop(0, 0);
    if (rig) {
      while (next_push < pushes.size() && pushes[next_push]->t <= t + 1e-9) {
        const SessionEvent& e = *pushes[next_push++];
        const int link = e.link.empty() ? rig->robot.trunk_index : rig->robot.model.linkIndex(e.link);
        rig->h->push(link, Eigen::Vector3d(e.force[0], e.force[1], e.force[2]), e.push_duration);
      }
      const auto k0 = Clock::now();
      if (opt.drive_robot) rig->track(r, params.control_dt);
      else rig->hold();
      const auto p0 = Clock::now();
      tick_us.ik.push_back(us(k0, p0));
      if (n > 0) rig->h->step();
      tick_us.physics.push_back(us(p0, Clock::now()));
      meas_com = rig->h->com();
      if (!rig->h->cop(meas_cop)) meas_cop = meas_com.head<2>();
      while (landed.size() < pg.footsteps().size()) {
        const Eigen::Vector4d so = rig->sole(static_cast<int>(pg.footsteps()[landed.size()].foot));
        landed.emplace_back(so[0], so[1], so[3]);
      }
      if (!fallen && rig->fallen()) {
        fallen = true;
        fall_time = t;
        last_tick = n;
      }
    }
    const auto w0 = Clock::now();
    if (n % every == 0 || n == last_tick) writeRow(t, cmd, r, meas_com, meas_cop);
    tick_us.telemetry.push_back(us(w0, Clock::now()));
  }
  trace.close();

  // footsteps.csv
  {
    telemetry::CsvWriter fs;
    std::vector<std::string> cols = {"index", "foot", "t_liftoff", "t_touchdown", "x", "y", "yaw"};
    if (rig) cols.insert(cols.end(), {"meas_x", "meas_y", "meas_yaw"});
    fs.open((out / "footsteps.csv").string(), cols);
    for (const auto& s : pg.footsteps()) {
      fs.integer(s.index).text(walker::name(s.foot).data());
      if (s.t_liftoff < 0) fs.empty();
      else fs.num(s.t_liftoff);
      fs.num(s.t_touchdown).num(s.x).num(s.y).num(s.yaw);
      if (rig) {
        const Eigen::Vector3d m = landed[s.index];
        fs.num(m.x()).num(m.y()).num(m.z());
      }
      fs.endRow();
    }
  }

  if (opt.plots) {
    std::vector<telemetry::FootRect> feet;
    for (const auto& s : pg.footsteps()) feet.push_back({s.x, s.y, s.yaw, s.foot == walker::Foot::Left});
    std::vector<telemetry::Series> top = {{plot_zx, plot_zy, 0, 0, 0, "CoP", 1}, {plot_cx, plot_cy, 30, 30, 220, "CoM", 2}};
    if (rig) top.push_back({plot_mx, plot_my, 0, 150, 255, "measured CoM", 1});
    telemetry::plotTopView((out / "topview.png").string(),
                           session.name + ": CoM (red" + (rig ? ", measured orange" : "") + "), CoP (black), footsteps",
                           top, feet, params.foot_length, params.foot_width);
    std::vector<telemetry::Series> vel = {{plot_t, plot_rvx, 220, 120, 30, "ref vx", 1},
                                          {plot_t, plot_rvy, 140, 200, 90, "ref vy", 1},
                                          {plot_t, plot_vx, 30, 30, 220, "com vx", 2},
                                          {plot_t, plot_vy, 30, 140, 240, "com vy", 2}};
    std::vector<telemetry::Series> yaw = {{plot_t, plot_yaw, 30, 30, 220, "trunk", 2},
                                          {plot_t, plot_lyaw, 200, 140, 60, "left foot", 2},
                                          {plot_t, plot_ryaw, 60, 160, 60, "right foot", 2}};
    if (rig) {
      vel.push_back({plot_t, plot_mvx, 140, 140, 255, "measured vx", 1});
      vel.push_back({plot_t, plot_mvy, 140, 210, 255, "measured vy", 1});
      yaw.push_back({plot_t, plot_myaw, 0, 0, 0, "measured trunk", 1});
    }
    telemetry::plotLines((out / "velocity.png").string(), session.name + ": CoM velocity and reference (world frame)",
                         "t [s]", "m/s", vel);
    telemetry::plotLines((out / "orientation.png").string(), session.name + ": yaw of trunk and feet", "t [s]",
                         "rad", yaw);
  }

  const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
  const double sim_time = last_tick * params.control_dt;  // less than the session after a fall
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
  j["mode"] = rig ? (opt.drive_robot ? "physics_ik" : "physics") : "open_loop";
  if (rig && opt.drive_robot)  // which of the switchable loops ran
    j["control"] = {{"stabilizer", rig->stabilizer != nullptr},
                    {"foot_feedback", opt.foot_feedback},
                    {"feedforward", rig->feedforward}};
  if (rig) {
    nlohmann::json joints = nlohmann::json::array();
    for (int k = 0; k < rig->robot.model.nq(); ++k) {
      const auto& jt = rig->robot.model.qJoint(k);
      joints.push_back({{"name", jt.name}, {"lower", jt.lower}, {"upper", jt.upper}, {"effort", jt.effort},
                        {"velocity", jt.velocity}, {"half_sitting", rig->robot.half_sitting[k]}});
    }
    j["robot"] = {{"name", rig->robot.model.name()}, {"description", rig->robot.path},
                  {"urdf", rig->robot.urdf_path}, {"mass", rig->robot.model.mass()},
                  {"dof", rig->robot.model.nq()}, {"com_height", params.com_height},
                  {"trunk", rig->robot.trunk}, {"feet", {rig->robot.feet[0].link, rig->robot.feet[1].link}},
                  {"joints", joints}};
  }
  j["params"] = toJson(params);
  j["cop_polygon"] = {{"left", vertices(pg.copPolygons().single)},
                      {"right", vertices(pg.copPolygons().single)},
                      {"double_left_stance", vertices(pg.copPolygons().double_left)},
                      {"double_right_stance", vertices(pg.copPolygons().double_right)}};
  j["placement_polygon"] = vertices(pg.placement().right_from_left);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : pg.events()) events.push_back({{"t", e.t}, {"what", e.what}});
  j["walker_events"] = events;
  j["summary"] = {{"sim_time_s", sim_time},
                  {"wall_time_s", wall},
                  {"steps", static_cast<int>(pg.footsteps().size()) - 2},
                  {"qp", {{"solves", solves}, {"failures", failures}, {"iters_max", iters_max},
                          {"solve_us", percentiles(qp_us)}}},
                  {"mpc_step_us", percentiles(tick_us.mpcSamples(tps))},
                  {"tick_us", tick_us.json(rig != nullptr)},
                  {"max_cop_violation_m", std::max(0.0, max_violation)}};
  if (rig) {
    j["summary"]["fallen"] = fallen;
    j["summary"]["fall_time_s"] = fallen ? nlohmann::json(fall_time) : nlohmann::json(nullptr);
    j["summary"]["realtime_factor"] = sim_time / wall;
    j["summary"]["physics_tick_us"] = percentiles(tick_us.physics);
  }
  std::ofstream(out / "run.json") << j.dump(2) << "\n";
  std::printf("walksim: %s: %.1f s simulated in %.2f s wall (%s), %d steps, %d QP failures%s; outputs in %s\n",
              session.name.c_str(), sim_time, wall, rig ? "physics" : "open loop",
              static_cast<int>(pg.footsteps().size()) - 2, failures, fallen ? ", FELL" : "", out.string().c_str());
  const auto& tu = j["summary"]["tick_us"];
  std::printf("walksim: mean per tick: walker %.1f us", tu["mpc"]["mean"].get<double>());
  if (rig) std::printf(", IK %.1f us, physics %.1f us", tu["ik"]["mean"].get<double>(), tu["physics"]["mean"].get<double>());
  std::printf(", telemetry %.1f us\n", tu["telemetry"]["mean"].get<double>());
  return fallen ? kExitFell : kExitOk;
}

}  // namespace walksim
