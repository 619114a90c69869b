// The trace's one column table (telemetry/trace_schema.h): its header has each name once, in
// its groups' order, and a row written from a tick's FrameState reads back into the very same
// values, every field, open loop and in physics, with the next steps previewed or not, with a
// servo's columns or without.
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "telemetry/trace_schema.h"
#include "tests/sim_helpers.h"

namespace telemetry {
namespace {

namespace fs = std::filesystem;

TEST(TraceSchema, EachColumnOnceInItsGroupsOrderWithTheJointsAfterTheMeasuredOnes) {
  const walker::RobotModel& model = walksim_test::humanoid().model;
  const auto open = traceHeader(nullptr), physics = traceHeader(&model);
  EXPECT_EQ(std::set<std::string>(physics.begin(), physics.end()).size(), physics.size());
  EXPECT_EQ(physics.size(), open.size() + 29 + model.nq() + 19);  // measured, joints, estimated
  EXPECT_EQ(physics.back(), "est_push_z");
  EXPECT_EQ(open.front(), "t");
  EXPECT_EQ(open.back(), "short_vy");
  const auto servo = traceHeader(&model, true), open_servo = traceHeader(nullptr, true);
  EXPECT_EQ(servo.size(), physics.size() + 8);
  EXPECT_EQ(open_servo.size(), open.size() + 8);
  EXPECT_TRUE(std::equal(physics.begin(), physics.end(), servo.begin()));  // the servo's last
  EXPECT_EQ(servo[physics.size()], "servo_visible");
  EXPECT_EQ(servo.back(), "servo_wz");
  EXPECT_EQ(open_servo[open.size()], "servo_visible");
  const size_t q0 = std::find(physics.begin(), physics.end(), "q_" + model.qJoint(0).name) - physics.begin();
  EXPECT_EQ(physics[q0 - 1], "ik_residual");
  EXPECT_EQ(physics[q0 + model.nq()], "next1_foot");
  for (const TraceColumn& c : traceSchema()) {
    EXPECT_NE(c.unit, nullptr) << c.name;
    EXPECT_TRUE(c.write && c.read) << c.name;
  }
}

// A FrameState of random values (flags 0/1, the phase and statuses among theirs).
FrameState randomFrame(std::mt19937_64& rng, bool measured, bool servo, int next, int nq) {
  std::uniform_real_distribution<double> u(-3, 3);
  auto r = [&] { return u(rng) * std::pow(10.0, std::floor(u(rng))); };
  FrameState f;
  f.t = r();
  f.phase = static_cast<walker::Phase>(rng() % 3);
  f.ref = {r(), r(), r()};
  f.walk = {r(), r(), r()};
  f.short_x = rng() % 2;
  f.short_y = rng() % 2;
  f.com = {r(), r(), r()};
  f.com_vel = {r(), r()};
  f.com_acc = {r(), r()};
  f.cop = {r(), r()};
  f.trunk_yaw = r();
  f.trunk_rate = r();
  for (auto& ft : f.foot) ft = {r(), r(), r(), r(), rng() % 2 == 0};
  f.qp_iters = static_cast<int>(rng() % 50);
  f.qp_active = static_cast<int>(rng() % 50);
  f.yaw_qp_iters = static_cast<int>(rng() % 50);
  f.qp_status = "relaxed";
  f.yaw_qp_status = "infeasible";
  f.next_count = next;
  for (int k = 0; k < next; ++k) f.next[k] = {rng() % 2 == 0, 0, r(), r(), r()};
  f.servo.active = servo;
  if (servo) f.servo = {true, rng() % 2 == 0, rng() % 2 == 0, {r(), r(), r()}, {r(), r(), r()}};
  f.measured = measured;
  if (!measured) return f;
  f.meas_com = {r(), r(), r()};
  f.meas_cop = {r(), r()};
  f.meas_com_vel = {r(), r()};
  f.contact_fz[0] = r();
  f.contact_fz[1] = r();
  f.meas_trunk_roll = r();
  f.meas_trunk_pitch = r();
  f.meas_trunk_yaw = r();
  for (auto& s : f.meas_sole) s = {r(), r(), r(), r()};
  f.ik_residual = r();
  f.fallen = rng() % 2;
  f.base_pos = {r(), r(), r()};
  f.base_q = Eigen::Quaterniond(r(), r(), r(), r()).normalized();
  f.q = Eigen::VectorXd::NullaryExpr(nq, [&] { return r(); });
  f.est_com = {r(), r(), r()};
  f.est_com_vel = {r(), r()};
  f.est_base_rpy = {r(), r(), r()};
  f.est_com_error = r();
  f.est_com_vel_error = r();
  f.est_tilt_error = r();
  f.state_truth = rng() % 2;
  f.com_correction = r();
  f.ik_com_offset = {r(), r(), r()};
  f.est_push = {r(), r(), r()};
  return f;
}

void expectSame(const FrameState& a, const FrameState& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.ref, b.ref);
  EXPECT_EQ(a.walk, b.walk);
  EXPECT_EQ(a.short_x, b.short_x);
  EXPECT_EQ(a.short_y, b.short_y);
  EXPECT_EQ(a.com, b.com);
  EXPECT_EQ(a.com_vel, b.com_vel);
  EXPECT_EQ(a.com_acc, b.com_acc);
  EXPECT_EQ(a.cop, b.cop);
  EXPECT_EQ(a.trunk_yaw, b.trunk_yaw);
  EXPECT_EQ(a.trunk_rate, b.trunk_rate);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(a.foot[k].x, b.foot[k].x);
    EXPECT_EQ(a.foot[k].y, b.foot[k].y);
    EXPECT_EQ(a.foot[k].z, b.foot[k].z);
    EXPECT_EQ(a.foot[k].yaw, b.foot[k].yaw);
    EXPECT_EQ(a.foot[k].contact, b.foot[k].contact);
  }
  EXPECT_EQ(a.qp_iters, b.qp_iters);
  EXPECT_EQ(a.qp_active, b.qp_active);
  EXPECT_EQ(a.yaw_qp_iters, b.yaw_qp_iters);
  EXPECT_EQ(a.qp_status, b.qp_status);
  EXPECT_EQ(a.yaw_qp_status, b.yaw_qp_status);
  ASSERT_EQ(a.next_count, b.next_count);
  for (int k = 0; k < a.next_count; ++k) {
    EXPECT_EQ(a.next[k].left, b.next[k].left);
    EXPECT_EQ(a.next[k].x, b.next[k].x);
    EXPECT_EQ(a.next[k].y, b.next[k].y);
    EXPECT_EQ(a.next[k].yaw, b.next[k].yaw);
  }
  ASSERT_EQ(a.servo.active, b.servo.active);
  if (a.servo.active) {
    EXPECT_EQ(a.servo.visible, b.servo.visible);
    EXPECT_EQ(a.servo.reached, b.servo.reached);
    EXPECT_EQ(a.servo.error, b.servo.error);
    EXPECT_EQ(a.servo.command, b.servo.command);
  }
  ASSERT_EQ(a.measured, b.measured);
  if (!a.measured) return;
  EXPECT_EQ(a.meas_com, b.meas_com);
  EXPECT_EQ(a.meas_cop, b.meas_cop);
  EXPECT_EQ(a.meas_com_vel, b.meas_com_vel);
  EXPECT_EQ(a.contact_fz[0], b.contact_fz[0]);
  EXPECT_EQ(a.contact_fz[1], b.contact_fz[1]);
  EXPECT_EQ(a.meas_trunk_roll, b.meas_trunk_roll);
  EXPECT_EQ(a.meas_trunk_pitch, b.meas_trunk_pitch);
  EXPECT_EQ(a.meas_trunk_yaw, b.meas_trunk_yaw);
  EXPECT_EQ(a.meas_sole[0], b.meas_sole[0]);
  EXPECT_EQ(a.meas_sole[1], b.meas_sole[1]);
  EXPECT_EQ(a.ik_residual, b.ik_residual);
  EXPECT_EQ(a.fallen, b.fallen);
  EXPECT_EQ(a.base_pos, b.base_pos);
  EXPECT_EQ(a.base_q.coeffs(), b.base_q.coeffs());
  EXPECT_EQ(a.base().matrix(), b.base().matrix());
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.est_com, b.est_com);
  EXPECT_EQ(a.est_com_vel, b.est_com_vel);
  EXPECT_EQ(a.est_base_rpy, b.est_base_rpy);
  EXPECT_EQ(a.est_com_error, b.est_com_error);
  EXPECT_EQ(a.est_com_vel_error, b.est_com_vel_error);
  EXPECT_EQ(a.est_tilt_error, b.est_tilt_error);
  EXPECT_EQ(a.state_truth, b.state_truth);
  EXPECT_EQ(a.com_correction, b.com_correction);
  EXPECT_EQ(a.ik_com_offset, b.ik_com_offset);
  EXPECT_EQ(a.est_push, b.est_push);
}

TEST(TraceSchema, ARowWrittenReadsBackIntoTheSameFrameEveryField) {
  const walker::RobotModel& model = walksim_test::humanoid().model;
  const fs::path dir = fs::temp_directory_path() / "walksim-test-trace-schema";
  fs::create_directories(dir);
  std::mt19937_64 rng(7);
  for (const bool measured : {false, true})
  for (const bool servo : {false, true}) {
    const std::string path = (dir / ((measured ? "physics" : "open") + std::string(servo ? "-servo" : "") + ".csv")).string();
    std::vector<FrameState> written;
    {
      CsvWriter w;
      w.open(path, traceHeader(measured ? &model : nullptr, servo));
      for (int k = 0; k < 30; ++k) {
        written.push_back(randomFrame(rng, measured, servo, k % 3, model.nq()));
        writeTraceRow(written.back(), w);
      }
      w.close();
    }
    const CsvTable t = CsvTable::load(path);
    const TraceRows rows(t, measured ? &model : nullptr);
    ASSERT_EQ(t.rows(), written.size());
    for (size_t r = 0; r < t.rows(); ++r) {
      SCOPED_TRACE(testing::Message() << (measured ? "physics" : "open loop") << (servo ? " servo" : "") << " row " << r);
      FrameState back;
      rows.read(r, back);
      expectSame(written[r], back);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace telemetry
