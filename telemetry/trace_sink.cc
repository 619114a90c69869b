#include "telemetry/trace_sink.h"

#include <algorithm>
#include <cmath>

namespace telemetry {
namespace {

const std::vector<std::string> kWalkerColumns = {
    "t", "phase", "ref_vx", "ref_vy", "ref_wz", "com_x", "com_y", "com_z", "com_vx", "com_vy", "com_ax", "com_ay",
    "trunk_yaw", "trunk_wz", "cop_x", "cop_y", "lfoot_x", "lfoot_y", "lfoot_z", "lfoot_yaw", "rfoot_x", "rfoot_y",
    "rfoot_z", "rfoot_yaw", "qp_iters", "qp_active", "qp_status",
    // extra columns
    "yaw_qp_iters", "yaw_qp_status", "lcontact", "rcontact"};

const std::vector<std::string> kMeasuredColumns = {
    "meas_com_x", "meas_com_y", "meas_com_z", "meas_cop_x", "meas_cop_y", "lcontact_fz", "rcontact_fz", "fallen",
    "base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz", "meas_com_vx", "meas_com_vy",
    "meas_trunk_roll", "meas_trunk_pitch", "meas_trunk_yaw", "meas_lfoot_x", "meas_lfoot_y", "meas_lfoot_z",
    "meas_lfoot_yaw", "meas_rfoot_x", "meas_rfoot_y", "meas_rfoot_z", "meas_rfoot_yaw", "ik_residual"};

// the next two footsteps the MPC previews (empty when it previews fewer)
const std::vector<std::string> kPreviewColumns = {"next1_foot", "next1_x", "next1_y", "next1_yaw",
                                                  "next2_foot", "next2_x", "next2_y", "next2_yaw"};
// the reference the MPC planned for: ref_* saturated to what the walker can do
const std::vector<std::string> kWalkingColumns = {"walk_vx", "walk_vy", "walk_wz"};
// 1: the mean velocity over whole gait periods falls short of the saturated command on that axis
const std::vector<std::string> kShortColumns = {"short_vx", "short_vy"};

}  // namespace

std::vector<std::string> TraceSink::columns(const walksim::Simulation& sim) {
  std::vector<std::string> c = kWalkerColumns;
  if (const auto* robot = sim.robot()) {
    c.insert(c.end(), kMeasuredColumns.begin(), kMeasuredColumns.end());
    const auto& model = robot->description().model;
    for (int k = 0; k < model.nq(); ++k) c.push_back("q_" + model.qJoint(k).name);
  }
  c.insert(c.end(), kPreviewColumns.begin(), kPreviewColumns.end());
  c.insert(c.end(), kWalkingColumns.begin(), kWalkingColumns.end());
  c.insert(c.end(), kShortColumns.begin(), kShortColumns.end());
  return c;
}

TraceSink::TraceSink(const std::string& path, const walksim::Simulation& sim, int64_t every) : RowSink(every) {
  csv_.open(path, columns(sim));
}

void TraceSink::onRow(const walksim::Simulation& sim) {
  const double t = sim.last().t;
  const walker::WalkingReference& r = sim.reference();
  const walker::VelocityCommand& cmd = sim.command();
  const walker::MpcSample& s = sim.walker().lastSample();
  CsvWriter& w = csv_;
  w.num(t).text(r.phase).num(cmd.vx).num(cmd.vy).num(cmd.wz);
  w.num(r.com[0]).num(r.com[1]).num(r.com[2]).num(r.com_vel[0]).num(r.com_vel[1]);
  w.num(r.com_acc[0]).num(r.com_acc[1]).num(r.trunk_yaw).num(r.trunk_rate).num(r.cop[0]).num(r.cop[1]);
  for (int f = 0; f < 2; ++f) w.num(r.foot[f].x).num(r.foot[f].y).num(r.foot[f].z).num(r.foot[f].yaw);
  w.integer(s.iterations).integer(s.active).text(walker::toString(s.status));
  w.integer(s.yaw_iterations).text(walker::toString(s.yaw_status));
  w.integer(r.foot[0].contact).integer(r.foot[1].contact);
  if (const auto* robot = sim.robot()) {
    const physics::Humanoid& h = robot->humanoid();
    const walksim::Measurement& m = robot->measured();
    w.num(m.com.x()).num(m.com.y()).num(m.com.z()).num(m.cop.x()).num(m.cop.y());
    w.num(h.foot(0).force.z()).num(h.foot(1).force.z()).integer(sim.fallen() ? 1 : 0);
    const Eigen::Quaterniond bq(h.basePose().linear());
    const Eigen::Vector3d bp = h.basePose().translation();
    w.num(bp.x()).num(bp.y()).num(bp.z()).num(bq.w()).num(bq.x()).num(bq.y()).num(bq.z());
    w.num(m.com_vel.x()).num(m.com_vel.y());
    // roll-pitch-yaw (Z-Y-X): yaw first, then pitch, then roll
    const Eigen::Matrix3d Rt = m.trunk.linear();
    w.num(std::atan2(Rt(2, 1), Rt(2, 2))).num(std::asin(std::clamp(-Rt(2, 0), -1.0, 1.0)));
    w.num(walksim::yawOf(Rt));
    for (int f = 0; f < 2; ++f) w.num(m.sole[f][0]).num(m.sole[f][1]).num(m.sole[f][2]).num(m.sole[f][3]);
    w.num(sim.controller()->ikResult().residual);
    for (int k = 0; k < h.q().size(); ++k) w.num(h.q()[k]);
  }
  const auto& steps = sim.walker().previewedSteps();
  const auto& feet = sim.walker().previewedFeet();
  for (size_t k = 0; k < 2; ++k) {
    if (k < steps.size() && k < feet.size()) w.text(walker::name(feet[k]).data()).num(steps[k].x).num(steps[k].y).num(steps[k].yaw);
    else w.empty().empty().empty().empty();
  }
  const walker::VelocityCommand walk = sim.walker().plannedCommand();
  w.num(walk.vx).num(walk.vy).num(walk.wz);
  w.integer(s.short_x).integer(s.short_y);
  w.endRow();
}

}  // namespace telemetry
