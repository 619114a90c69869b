#include "telemetry/frame_reader.h"

namespace telemetry {

std::vector<FrameStep> readSteps(const CsvTable& t) {
  std::vector<FrameStep> steps;
  const bool measured = t.has("meas_x");
  for (size_t r = 0; r < t.rows(); ++r) {
    FrameStep s;
    s.left = t.text(r, t.column("foot")) == "left";
    s.t_touchdown = t.number(r, t.column("t_touchdown"));
    s.x = t.number(r, t.column("x"));
    s.y = t.number(r, t.column("y"));
    s.yaw = t.number(r, t.column("yaw"));
    if (measured) {
      s.measured = true;
      s.meas_x = t.number(r, t.column("meas_x"));
      s.meas_y = t.number(r, t.column("meas_y"));
      s.meas_yaw = t.number(r, t.column("meas_yaw"));
    }
    steps.push_back(s);
  }
  return steps;
}

TraceFrames::TraceFrames(const CsvTable& c, const walker::RobotModel* model) : c_(c) {
  auto col = [&](const std::string& n) { return c.column(n); };
  t = col("t"), phase = col("phase"), yaw = col("trunk_yaw"), iters = col("qp_iters"), status = col("qp_status");
  const char* xyz[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) ref[k] = col(std::string("ref_") + (k < 2 ? std::string("v") + xyz[k] : "wz"));
  if (c.has("walk_vx"))  // older traces have none: their walk is their ref
    for (int k = 0; k < 3; ++k) walk[k] = col(std::string("walk_") + (k < 2 ? std::string("v") + xyz[k] : "wz"));
  if (c.has("short_vx")) short_v[0] = col("short_vx"), short_v[1] = col("short_vy");  // older traces: none
  for (int k = 0; k < 3; ++k) com[k] = col(std::string("com_") + xyz[k]);
  for (int k = 0; k < 2; ++k) {
    com_v[k] = col(std::string("com_v") + xyz[k]);
    cop[k] = col(std::string("cop_") + xyz[k]);
    const std::string f = k == 0 ? "lfoot_" : "rfoot_";
    for (int j = 0; j < 4; ++j) foot[k][j] = col(f + (j < 3 ? std::string(xyz[j]) : "yaw"));
    contact[k] = col(k == 0 ? "lcontact" : "rcontact");
    const std::string n = "next" + std::to_string(k + 1) + "_";
    if (c.has(n + "foot")) next[k][0] = col(n + "foot"), next[k][1] = col(n + "x"), next[k][2] = col(n + "y"), next[k][3] = col(n + "yaw");
  }
  measured = c.has("meas_com_x");
  if (!measured) return;
  for (int k = 0; k < 3; ++k) meas_com[k] = col(std::string("meas_com_") + xyz[k]);
  for (int k = 0; k < 2; ++k) meas_cop[k] = col(std::string("meas_cop_") + xyz[k]), meas_v[k] = col(std::string("meas_com_v") + xyz[k]);
  meas_yaw = col("meas_trunk_yaw"), fallen = col("fallen");
  const char* b[] = {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
  for (int k = 0; k < 7; ++k) base[k] = col(b[k]);
  if (model)
    for (int k = 0; k < model->nq(); ++k) q.push_back(col("q_" + model->qJoint(k).name));
}

void TraceFrames::read(size_t r, FrameState& f) const {
  const CsvTable& c = c_;
  const TraceFrames& k = *this;
  auto n = [&](int col) { return c.number(r, col); };
  f.t = n(k.t);
  f.phase = c.text(r, k.phase);
  f.ref = {n(k.ref[0]), n(k.ref[1]), n(k.ref[2])};
  f.walk = k.walk[0] >= 0 ? Eigen::Vector3d(n(k.walk[0]), n(k.walk[1]), n(k.walk[2])) : f.ref;
  f.short_x = k.short_v[0] >= 0 && n(k.short_v[0]) != 0;
  f.short_y = k.short_v[1] >= 0 && n(k.short_v[1]) != 0;
  f.com = {n(k.com[0]), n(k.com[1]), n(k.com[2])};
  f.com_vel = {n(k.com_v[0]), n(k.com_v[1])};
  f.cop = {n(k.cop[0]), n(k.cop[1])};
  f.trunk_yaw = n(k.yaw);
  for (int j = 0; j < 2; ++j)
    f.foot[j] = {n(k.foot[j][0]), n(k.foot[j][1]), n(k.foot[j][2]), n(k.foot[j][3]), n(k.contact[j]) != 0};
  f.qp_iters = static_cast<int>(n(k.iters));
  f.qp_status = c.text(r, k.status);
  f.next_count = 0;
  for (int j = 0; j < 2 && k.next[j][0] >= 0 && !c.text(r, k.next[j][0]).empty(); ++j, ++f.next_count)
    f.next[j] = {c.text(r, k.next[j][0]) == "left", 0, n(k.next[j][1]), n(k.next[j][2]), n(k.next[j][3])};
  f.measured = k.measured;
  if (!k.measured) return;
  f.meas_com = {n(k.meas_com[0]), n(k.meas_com[1]), n(k.meas_com[2])};
  f.meas_cop = {n(k.meas_cop[0]), n(k.meas_cop[1])};
  f.meas_com_vel = {n(k.meas_v[0]), n(k.meas_v[1])};
  f.meas_trunk_yaw = n(k.meas_yaw);
  f.fallen = n(k.fallen) != 0;
  f.base = Eigen::Isometry3d::Identity();
  f.base.linear() = Eigen::Quaterniond(n(k.base[3]), n(k.base[4]), n(k.base[5]), n(k.base[6])).toRotationMatrix();
  f.base.translation() = Eigen::Vector3d(n(k.base[0]), n(k.base[1]), n(k.base[2]));
  f.q.resize(static_cast<int>(k.q.size()));
  for (size_t j = 0; j < k.q.size(); ++j) f.q[static_cast<int>(j)] = n(k.q[j]);
}

}  // namespace telemetry
