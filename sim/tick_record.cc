#include "sim/tick_record.h"

#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

namespace walksim {

void fillRecord(const Simulation& sim, FrameState& f) {
  const walker::WalkingReference& r = sim.reference();
  const walker::VelocityCommand& cmd = sim.command();
  const walker::MpcSample& s = sim.walker().lastSample();
  f.t = sim.last().t;
  f.phase = r.phase;
  f.ref = {cmd.vx, cmd.vy, cmd.wz};
  const walker::VelocityCommand w = sim.walker().plannedCommand();
  f.walk = {w.vx, w.vy, w.wz};
  f.short_x = s.short_x;
  f.short_y = s.short_y;
  f.com = r.com;
  f.com_vel = r.com_vel.head<2>();
  f.com_acc = r.com_acc.head<2>();
  f.cop = r.cop;
  f.trunk_yaw = r.trunk_yaw;
  f.trunk_rate = r.trunk_rate;
  for (int k = 0; k < 2; ++k) f.foot[k] = {r.foot[k].x, r.foot[k].y, r.foot[k].z, r.foot[k].yaw, r.foot[k].contact};
  f.servo = sim.servo();
  f.qp_iters = s.iterations;
  f.qp_active = s.active;
  f.qp_status = walker::toString(s.status);
  f.yaw_qp_iters = s.yaw_iterations;
  f.yaw_qp_status = walker::toString(s.yaw_status);
  const auto& steps = sim.walker().previewedSteps();
  const auto& feet = sim.walker().previewedFeet();
  f.next_count = static_cast<int>(std::min<size_t>({2, steps.size(), feet.size()}));
  for (int k = 0; k < f.next_count; ++k) {
    f.next[k].left = feet[k] == walker::Foot::Left;
    f.next[k].x = steps[k].x;
    f.next[k].y = steps[k].y;
    f.next[k].yaw = steps[k].yaw;
  }
  f.measured = sim.physics();
  if (!f.measured) return;
  const Measurement& m = sim.measured();
  const physics::Humanoid& h = sim.robot()->humanoid();
  f.meas_com = m.com;
  f.meas_cop = m.cop;
  f.meas_com_vel = m.com_vel.head<2>();
  for (int k = 0; k < 2; ++k) {
    f.contact_fz[k] = h.foot(k).force.z();
    f.meas_sole[k] = m.sole[k];
  }
  const Eigen::Vector3d trunk = rollPitchYaw(m.trunk.linear());
  f.meas_trunk_roll = trunk.x();
  f.meas_trunk_pitch = trunk.y();
  f.meas_trunk_yaw = trunk.z();
  f.ik_residual = sim.controller()->ikResult().residual;
  f.fallen = sim.fallen();
  // the base as the trace has it: position and unit quaternion
  f.base_q = Eigen::Quaterniond(h.basePose().linear());
  f.base_pos = h.basePose().translation();
  f.q = h.q();
  const StateEstimate& e = sim.estimate();
  f.est_com = e.com;
  f.est_com_vel = e.com_vel.head<2>();
  f.est_base_rpy = rollPitchYaw(e.base.linear());
  f.est_push = e.push;
  const Simulation::EstimateError err = sim.estimateError();
  f.est_com_error = err.com;
  f.est_com_vel_error = err.com_vel;
  f.est_tilt_error = err.tilt;
  f.state_truth = sim.stateSource() == StateSource::Truth;
  f.com_correction = s.com_correction;
  const WholeBodyController& c = *sim.controller();
  f.ik_com_offset = c.tracking() ? Eigen::Vector3d(c.comTarget() - f.com) : Eigen::Vector3d::Zero();
}

void stepsOf(const Simulation& sim, std::vector<FrameStep>& steps) {
  const auto& fs = sim.walker().footsteps();
  for (size_t k = steps.size(); k < fs.size(); ++k) {
    FrameStep s;
    s.left = fs[k].foot == walker::Foot::Left;
    s.t_touchdown = fs[k].t_touchdown;
    s.x = fs[k].x;
    s.y = fs[k].y;
    s.yaw = fs[k].yaw;
    if (sim.physics()) {
      s.measured = true;
      const Eigen::Vector3d& m = sim.landings()[k];
      s.meas_x = m.x();
      s.meas_y = m.y();
      s.meas_yaw = m.z();
    }
    steps.push_back(s);
  }
}

}  // namespace walksim
