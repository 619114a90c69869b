#include "telemetry/trace_schema.h"

#include <stdexcept>
#include <type_traits>

namespace telemetry {
namespace {

using G = TraceColumn::Group;

// A number column (%.17g), an integer or flag column, a text column: FIELD is an lvalue
// expression of the FrameState `f`.
#define NUM(GROUP, NAME, UNIT, FIELD)                                                        \
  TraceColumn {                                                                              \
    GROUP, NAME, UNIT, [](const FrameState& f, CsvWriter& w) { w.num(f.FIELD); },            \
        [](FrameState& f, const CsvTable& c, size_t r, int k) { f.FIELD = c.number(r, k); }  \
  }
#define INT(GROUP, NAME, FIELD)                                                                  \
  TraceColumn {                                                                                  \
    GROUP, NAME, "", [](const FrameState& f, CsvWriter& w) { w.integer(f.FIELD); },              \
        [](FrameState& f, const CsvTable& c, size_t r, int k) {                                  \
          f.FIELD = static_cast<std::remove_reference_t<decltype(f.FIELD)>>(c.number(r, k));      \
        }                                                                                        \
  }
#define TEXT(GROUP, NAME, FIELD)                                                                   \
  TraceColumn {                                                                                    \
    GROUP, NAME, "", [](const FrameState& f, CsvWriter& w) { w.text(f.FIELD.c_str()); },           \
        [](FrameState& f, const CsvTable& c, size_t r, int k) { f.FIELD = c.text(r, k); }          \
  }
// A previewed footstep's column (empty when fewer are previewed).
#define NEXT(NAME, K, FIELD)                                                                          \
  TraceColumn {                                                                                       \
    G::Preview, NAME, "m", [](const FrameState& f, CsvWriter& w) { K < f.next_count ? (void)w.num(f.next[K].FIELD) : (void)w.empty(); }, \
        [](FrameState& f, const CsvTable& c, size_t r, int k) { f.next[K].FIELD = c.number(r, k); }   \
  }
#define NEXT_FOOT(NAME, K)                                                                            \
  TraceColumn {                                                                                       \
    G::Preview, NAME, "",                                                                             \
        [](const FrameState& f, CsvWriter& w) { K < f.next_count ? (void)w.text(f.next[K].left ? "left" : "right") : (void)w.empty(); }, \
        [](FrameState& f, const CsvTable& c, size_t r, int k) {                                       \
          const std::string& s = c.text(r, k);                                                        \
          if (!s.empty() && f.next_count == K) f.next_count = K + 1;                                  \
          f.next[K].left = s == "left";                                                               \
        }                                                                                             \
  }

const std::vector<TraceColumn> kSchema = {
    NUM(G::Walker, "t", "s", t),
    TraceColumn{G::Walker, "phase", "", [](const FrameState& f, CsvWriter& w) { w.text(walker::name(f.phase).data()); },
                [](FrameState& f, const CsvTable& c, size_t r, int k) {
                  const std::string& s = c.text(r, k);
                  if (s != "double" && s != "left" && s != "right")
                    throw std::invalid_argument(c.path() + ":" + std::to_string(r + 2) +
                                                ": column 'phase': expected double, left or right, got '" + s + "'");
                  f.phase = s == "left" ? walker::Phase::Left : s == "right" ? walker::Phase::Right : walker::Phase::Double;
                }},
    // the velocity command as given [m/s, m/s, rad/s], trunk frame
    NUM(G::Walker, "ref_vx", "m/s", ref.x()), NUM(G::Walker, "ref_vy", "m/s", ref.y()),
    NUM(G::Walker, "ref_wz", "rad/s", ref.z()),
    // the walker's plan, world frame
    NUM(G::Walker, "com_x", "m", com.x()), NUM(G::Walker, "com_y", "m", com.y()), NUM(G::Walker, "com_z", "m", com.z()),
    NUM(G::Walker, "com_vx", "m/s", com_vel.x()), NUM(G::Walker, "com_vy", "m/s", com_vel.y()),
    NUM(G::Walker, "com_ax", "m/s^2", com_acc.x()), NUM(G::Walker, "com_ay", "m/s^2", com_acc.y()),
    NUM(G::Walker, "trunk_yaw", "rad", trunk_yaw), NUM(G::Walker, "trunk_wz", "rad/s", trunk_rate),
    NUM(G::Walker, "cop_x", "m", cop.x()), NUM(G::Walker, "cop_y", "m", cop.y()),
    NUM(G::Walker, "lfoot_x", "m", foot[0].x), NUM(G::Walker, "lfoot_y", "m", foot[0].y),
    NUM(G::Walker, "lfoot_z", "m", foot[0].z), NUM(G::Walker, "lfoot_yaw", "rad", foot[0].yaw),
    NUM(G::Walker, "rfoot_x", "m", foot[1].x), NUM(G::Walker, "rfoot_y", "m", foot[1].y),
    NUM(G::Walker, "rfoot_z", "m", foot[1].z), NUM(G::Walker, "rfoot_yaw", "rad", foot[1].yaw),
    INT(G::Walker, "qp_iters", qp_iters), INT(G::Walker, "qp_active", qp_active), TEXT(G::Walker, "qp_status", qp_status),
    INT(G::Walker, "yaw_qp_iters", yaw_qp_iters), TEXT(G::Walker, "yaw_qp_status", yaw_qp_status),
    INT(G::Walker, "lcontact", foot[0].contact), INT(G::Walker, "rcontact", foot[1].contact),
    // the measured robot (physics)
    NUM(G::Measured, "meas_com_x", "m", meas_com.x()), NUM(G::Measured, "meas_com_y", "m", meas_com.y()),
    NUM(G::Measured, "meas_com_z", "m", meas_com.z()), NUM(G::Measured, "meas_cop_x", "m", meas_cop.x()),
    NUM(G::Measured, "meas_cop_y", "m", meas_cop.y()), NUM(G::Measured, "lcontact_fz", "N", contact_fz[0]),
    NUM(G::Measured, "rcontact_fz", "N", contact_fz[1]), INT(G::Measured, "fallen", fallen),
    NUM(G::Measured, "base_x", "m", base_pos.x()), NUM(G::Measured, "base_y", "m", base_pos.y()),
    NUM(G::Measured, "base_z", "m", base_pos.z()), NUM(G::Measured, "base_qw", "", base_q.w()),
    NUM(G::Measured, "base_qx", "", base_q.x()), NUM(G::Measured, "base_qy", "", base_q.y()),
    NUM(G::Measured, "base_qz", "", base_q.z()), NUM(G::Measured, "meas_com_vx", "m/s", meas_com_vel.x()),
    NUM(G::Measured, "meas_com_vy", "m/s", meas_com_vel.y()), NUM(G::Measured, "meas_trunk_roll", "rad", meas_trunk_roll),
    NUM(G::Measured, "meas_trunk_pitch", "rad", meas_trunk_pitch), NUM(G::Measured, "meas_trunk_yaw", "rad", meas_trunk_yaw),
    NUM(G::Measured, "meas_lfoot_x", "m", meas_sole[0][0]), NUM(G::Measured, "meas_lfoot_y", "m", meas_sole[0][1]),
    NUM(G::Measured, "meas_lfoot_z", "m", meas_sole[0][2]), NUM(G::Measured, "meas_lfoot_yaw", "rad", meas_sole[0][3]),
    NUM(G::Measured, "meas_rfoot_x", "m", meas_sole[1][0]), NUM(G::Measured, "meas_rfoot_y", "m", meas_sole[1][1]),
    NUM(G::Measured, "meas_rfoot_z", "m", meas_sole[1][2]), NUM(G::Measured, "meas_rfoot_yaw", "rad", meas_sole[1][3]),
    NUM(G::Measured, "ik_residual", "m", ik_residual),
    // (the q_ columns here, physics)
    NEXT_FOOT("next1_foot", 0), NEXT("next1_x", 0, x), NEXT("next1_y", 0, y), NEXT("next1_yaw", 0, yaw),
    NEXT_FOOT("next2_foot", 1), NEXT("next2_x", 1, x), NEXT("next2_y", 1, y), NEXT("next2_yaw", 1, yaw),
    // the reference the MPC planned for (the command saturated and ramped, plus the
    // mean-velocity loop's correction), and whether the command is short of it on average
    NUM(G::Walking, "walk_vx", "m/s", walk.x()), NUM(G::Walking, "walk_vy", "m/s", walk.y()),
    NUM(G::Walking, "walk_wz", "rad/s", walk.z()), INT(G::Walking, "short_vx", short_x),
    INT(G::Walking, "short_vy", short_y),
    // the state estimator's (physics; walker/control/state_estimator.h), its error against the
    // truth (meas_*), and how far the MPC moved its CoM to the robot's at the last sample
    NUM(G::Estimated, "est_com_x", "m", est_com.x()), NUM(G::Estimated, "est_com_y", "m", est_com.y()),
    NUM(G::Estimated, "est_com_z", "m", est_com.z()), NUM(G::Estimated, "est_com_vx", "m/s", est_com_vel.x()),
    NUM(G::Estimated, "est_com_vy", "m/s", est_com_vel.y()), NUM(G::Estimated, "est_base_roll", "rad", est_base_rpy.x()),
    NUM(G::Estimated, "est_base_pitch", "rad", est_base_rpy.y()), NUM(G::Estimated, "est_base_yaw", "rad", est_base_rpy.z()),
    NUM(G::Estimated, "est_com_error", "m", est_com_error), NUM(G::Estimated, "est_com_vel_error", "m/s", est_com_vel_error),
    NUM(G::Estimated, "est_base_tilt_error", "rad", est_tilt_error), INT(G::Estimated, "state_truth", state_truth),
    NUM(G::Estimated, "mpc_com_correction", "m", com_correction),
    // the IK's CoM target less the plan's: what the DCM stabiliser (and a re-plan's glide) did
    NUM(G::Estimated, "ik_com_dx", "m", ik_com_offset.x()), NUM(G::Estimated, "ik_com_dy", "m", ik_com_offset.y()),
    NUM(G::Estimated, "ik_com_dz", "m", ik_com_offset.z()),
    // the push the estimator measured: the force beyond the soles' and gravity
    NUM(G::Estimated, "est_push_x", "N", est_push.x()), NUM(G::Estimated, "est_push_y", "N", est_push.y()),
    NUM(G::Estimated, "est_push_z", "N", est_push.z()),
    // a visual servo's (app/visual_servo.h): the marker in its last frame, the goal reached, the goal's error it
    // estimated in the feet's frame, and its command before the ramp (ref_* is after)
    INT(G::Servo, "servo_visible", servo.visible), INT(G::Servo, "servo_reached", servo.reached), NUM(G::Servo, "servo_err_x", "m", servo.error.x()),
    NUM(G::Servo, "servo_err_y", "m", servo.error.y()), NUM(G::Servo, "servo_err_yaw", "rad", servo.error.z()),
    NUM(G::Servo, "servo_vx", "m/s", servo.command.x()), NUM(G::Servo, "servo_vy", "m/s", servo.command.y()),
    NUM(G::Servo, "servo_wz", "rad/s", servo.command.z())};

#undef NUM
#undef INT
#undef TEXT
#undef NEXT
#undef NEXT_FOOT

// Whether the q_ columns follow column i (the last of the Measured group).
bool jointsAfter(size_t i) {
  return kSchema[i].group == G::Measured && (i + 1 == kSchema.size() || kSchema[i + 1].group != G::Measured);
}

}  // namespace

const std::vector<TraceColumn>& traceSchema() { return kSchema; }

std::vector<std::string> traceHeader(const walker::RobotModel* model, bool servo) {
  std::vector<std::string> h;
  for (size_t i = 0; i < kSchema.size(); ++i) {
    const TraceColumn& c = kSchema[i];
    if ((c.group == G::Measured || c.group == G::Estimated) && !model) continue;
    if (c.group == G::Servo && !servo) continue;
    h.push_back(c.name);
    if (jointsAfter(i))
      for (int k = 0; k < model->nq(); ++k) h.push_back("q_" + model->qJoint(k).name);
  }
  return h;
}

void writeTraceRow(const FrameState& f, CsvWriter& w) {
  for (size_t i = 0; i < kSchema.size(); ++i) {
    const TraceColumn& c = kSchema[i];
    if ((c.group == G::Measured || c.group == G::Estimated) && !f.measured) continue;
    if (c.group == G::Servo && !f.servo.active) continue;
    c.write(f, w);
    if (jointsAfter(i))
      for (int k = 0; k < f.q.size(); ++k) w.num(f.q[k]);
  }
  w.endRow();
}

TraceRows::TraceRows(const CsvTable& c, const walker::RobotModel* model) : c_(c) {
  measured_ = c.has("meas_com_x");
  walk_ = c.has("walk_vx");
  servo_ = c.has("servo_visible");
  for (const TraceColumn& col : kSchema) {
    if ((col.group == G::Measured || col.group == G::Estimated) && !measured_) continue;
    if (col.group == G::Servo && !servo_) continue;
    const bool optional = col.group == G::Preview || col.group == G::Walking || col.group == G::Estimated;
    if (optional && !c.has(col.name)) continue;
    cols_.emplace_back(&col, c.column(col.name));  // throws naming a missing one
  }
  if (measured_ && model)
    for (int k = 0; k < model->nq(); ++k) q_.push_back(c.column("q_" + model->qJoint(k).name));
}

void TraceRows::read(size_t row, FrameState& f) const {
  f.next_count = 0;
  for (const auto& [col, k] : cols_) col->read(f, c_, row, k);
  if (!walk_) f.walk = f.ref;  // older traces: their walk is their ref
  f.servo.active = servo_;
  f.measured = measured_;
  if (!measured_) return;
  f.q.resize(static_cast<int>(q_.size()));
  for (size_t j = 0; j < q_.size(); ++j) f.q[static_cast<int>(j)] = c_.number(row, q_[j]);
}

}  // namespace telemetry
