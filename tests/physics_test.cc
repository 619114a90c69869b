// The humanoid in Bullet against the model: the same kinematics and mass, and it stands.
#include "physics/humanoid.h"

#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "walker/robot/mesh.h"

namespace physics {
namespace {

using walker::CollisionShape;
using walker::loadMesh;
using walker::TriangleMesh;

const std::string kSrc = WALKSIM_SOURCE_DIR;

struct Robot {
  walksim::RobotDescription r;
  std::array<int, 2> links;
  const int* feet;
  PhysicsParams params;
  explicit Robot(const std::string& path)
      : r(walksim::loadRobot(path)), links(r.footLinks()), feet(links.data()), params(r.physics) {}
  Robot(const Robot&) = delete;  // `feet` points into `links`
};

TEST(Physics, LinkPosesMassAndComMatchTheModel) {
  for (const std::string& path : {walksim::defaultRobotPath(), kSrc + "/tests/assets/mini_biped.yaml"}) {
    Robot rb(path);
    const auto& m = rb.r.model;
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> U(0, 1);
    walker::RobotData d(m);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(m.nq());
      for (int k = 0; k < m.nq(); ++k) q[k] = m.qJoint(k).lower + (m.qJoint(k).upper - m.qJoint(k).lower) * U(rng);
      Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
      base.linear() = Eigen::Quaterniond(U(rng) - 0.5, U(rng) - 0.5, U(rng) - 0.5, 1).normalized().toRotationMatrix();
      base.translation() = Eigen::Vector3d(U(rng), U(rng), 2.0 + U(rng));
      Humanoid h(m, rb.feet, PhysicsParams{}, base, q);
      walker::forwardKinematics(m, base, q, d);
      for (size_t k = 0; k < m.links().size(); ++k) {
        const Eigen::Isometry3d b = h.linkPose(static_cast<int>(k));
        EXPECT_LT((b.translation() - d.pose[k].translation()).norm(), 1e-9) << m.links()[k].name;
        EXPECT_LT((b.linear() - d.pose[k].linear()).norm(), 1e-9) << m.links()[k].name;
      }
      EXPECT_LT((h.bulletCom() - walker::centerOfMass(m, d)).norm(), 1e-9);
      EXPECT_NEAR(h.bulletMass(), m.mass(), 1e-9);
      EXPECT_LT((h.q() - q).norm(), 1e-12);
    }
  }
}

struct StandResult {
  double com_drift = 0, cop_offset = 0, force_error = 0;
};

// settle: steps before the figures count; standing: Humanoid::setStanding
StandResult stand(const Robot& rb, double seconds, long settle = 3000, bool standing = false) {
  const auto& m = rb.r.model;
  Humanoid h(m, rb.feet, rb.params, rb.r.half_sitting_base, rb.r.half_sitting);
  h.setStanding(standing);
  walker::RobotData d(m);
  walker::forwardKinematics(m, h.basePose(), h.q(), d);
  const Eigen::Vector3d c0 = walker::centerOfMass(m, d);  // drift counts from the very start
  StandResult s;
  const long steps = std::lround(seconds / 0.001);
  for (long n = 1; n <= steps; ++n) {
    h.step();
    // the servo sags under the weight and the body sways on its ankles before it settles
    if (n < settle) continue;
    walker::forwardKinematics(m, h.basePose(), h.q(), d);
    const Eigen::Vector3d c = walker::centerOfMass(m, d);
    s.com_drift = std::max(s.com_drift, (c - c0).norm());
    Eigen::Vector2d cop;
    EXPECT_TRUE(h.cop(cop));
    s.cop_offset = std::max(s.cop_offset, (cop - c.head<2>()).norm());
    s.force_error = std::max(s.force_error, std::abs(h.normalForce() / (m.mass() * 9.81) - 1.0));
  }
  return s;
}

TEST(Physics, OurHumanoidStandsThirtySecondsOnItsTorqueServo) {
  Robot rb(walksim::defaultRobotPath());
  rb.params.motor_damping = 0;  // the explicit torque PD alone: static equilibrium, tightly
  const StandResult s = stand(rb, 30.0);
  EXPECT_LT(s.com_drift, 0.005);
  EXPECT_LT(s.cop_offset, 0.005);
  EXPECT_LT(s.force_error, 0.01);
}

TEST(Physics, OurHumanoidStandsThirtySecondsWithItsWalkingServo) {
  // The description's servo adds implicit damping on the legs, solved soft while standing
  // (Humanoid::setStanding): no ripple in the contact forces (solved hard, as while walking,
  // the two legs closed through the ground trade impulses: 2.8% of the weight, the CoP 7.6 mm
  // off the CoM at 30 solver iterations, the robot bouncing at 16). The CoP under the CoM
  // within 5 mm, with the walker's feed-forward: simulation_test.
  const StandResult s = stand(Robot(walksim::defaultRobotPath()), 30.0, 3000, true);
  EXPECT_LT(s.com_drift, 0.005);
  EXPECT_LT(s.cop_offset, 0.01);  // without the walker's feed-forward the body sways on its ankles
  EXPECT_LT(s.force_error, 0.002);
  RecordProperty("cop_offset_m", std::to_string(s.cop_offset));
  RecordProperty("force_error", std::to_string(s.force_error));
}

TEST(Physics, AnotherBipedWithOtherNamesStands) {
  const StandResult s = stand(Robot(kSrc + "/tests/assets/mini_biped.yaml"), 10.0);
  EXPECT_LT(s.com_drift, 0.005);
  EXPECT_LT(s.cop_offset, 0.005);
  EXPECT_LT(s.force_error, 0.01);
}

TEST(Physics, APushMovesTheRobotAndContactsReportIt) {
  Robot rb(walksim::defaultRobotPath());
  const auto& m = rb.r.model;
  Humanoid h(m, rb.feet, rb.params, rb.r.half_sitting_base, rb.r.half_sitting);
  for (int n = 0; n < 3000; ++n) h.step();
  Eigen::Vector2d before;
  ASSERT_TRUE(h.cop(before));
  h.push(rb.r.trunk_index, Eigen::Vector3d(40, 0, 0), 0.1);
  for (int n = 0; n < 50; ++n) h.step();
  Eigen::Vector2d during;
  ASSERT_TRUE(h.cop(during));
  EXPECT_GT(during.x() - before.x(), 0.01);  // the ankles resist: the CoP moves toward the toes
  EXPECT_GT(h.foot(0).force.x() + h.foot(1).force.x(), -1e9);
  EXPECT_LT(h.foot(0).force.x() + h.foot(1).force.x(), 0.0);  // friction pushes back
  // the points add up to the foot's force and lie under the sole
  for (int f = 0; f < 2; ++f) {
    const FootSensor& s = h.foot(f);
    ASSERT_GT(s.points, 0);
    ASSERT_LE(s.points, FootSensor::kMaxPoints);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < s.points; ++k) {
      sum += s.point[k].force;
      EXPECT_NEAR(s.point[k].position.z(), 0.0, 2e-3);
      const Eigen::Vector3d local = h.linkPose(rb.feet[f]).inverse() * s.point[k].position - rb.r.feet[f].center;
      EXPECT_LE(std::abs(local.x()), rb.r.feet[f].length / 2 + 1e-3);
      EXPECT_LE(std::abs(local.y()), rb.r.feet[f].width / 2 + 1e-3);
    }
    EXPECT_LT((sum - s.force).norm(), 1e-9);
  }
  // the model's CoM on the measured state
  walker::RobotData d(m);
  walker::forwardKinematics(m, h.basePose(), h.q(), d);
  EXPECT_LT((walker::centerOfMass(m, d) - h.com()).norm(), 1e-12);
}


TEST(Physics, ASolesSpinningFrictionHoldsItWithinItsBound) {
  // ours standing, twisted about the vertical by a couple on its forearms (150 N forward on the
  // left, backward on the right, 0.5 s): the ground's torque on each sole about z from its
  // spinning friction (one row per sole) stays within spinning_friction x the sole's normal force
  // on every step, and reaches it (the twist turns the soles)
  Robot rb(walksim::defaultRobotPath());
  const auto& m = rb.r.model;
  ASSERT_GT(rb.params.spinning_friction, 0);
  Humanoid h(m, rb.feet, rb.params, rb.r.half_sitting_base, rb.r.half_sitting);
  for (int n = 0; n < 2000; ++n) h.step();
  h.push(m.linkIndex("l_forearm"), Eigen::Vector3d(150, 0, 0), 0.5);
  h.push(m.linkIndex("r_forearm"), Eigen::Vector3d(-150, 0, 0), 0.5);
  double most = 0;  // the largest torque as a fraction of its bound
  for (int n = 0; n < 600; ++n) {
    h.step();
    for (int f = 0; f < 2; ++f) {
      const FootSensor& s = h.foot(f);
      const double bound = rb.params.spinning_friction * std::max(s.force.z(), 0.0);
      EXPECT_LE(std::abs(s.spin_torque), bound * (1 + 1e-9) + 1e-9) << "step " << n << ", foot " << f;
      if (bound > 1.0) most = std::max(most, std::abs(s.spin_torque) / bound);
    }
  }
  EXPECT_GT(most, 0.99);
}

// A limit holds also where neither the joint's link nor its parent link has a collider (Bullet
// gave such a joint's limit no island, and solved it never): ours standing, its hip roll (between
// the hip yaw and hip pitch links, neither colliding) and its shoulder pitch (the shoulder link
// has none, the trunk has) servoed 0.3 rad past their upper limits stay at them (the hip roll
// went to 1.29 rad of its 0.6).
TEST(Physics, AJointsLimitHoldsWhereItsLinkHasNoCollider) {
  Robot rb(walksim::defaultRobotPath());
  const auto& m = rb.r.model;
  Humanoid h(m, rb.feet, rb.params, rb.r.half_sitting_base, rb.r.half_sitting);
  for (int n = 0; n < 500; ++n) h.step();
  Eigen::VectorXd q = rb.r.half_sitting;
  std::vector<int> pushed;
  for (int k = 0; k < m.nq(); ++k) {
    const walker::RobotJoint& j = m.qJoint(k);
    if (j.name != "l_hip_roll" && j.name != "l_shoulder_pitch") continue;
    ASSERT_TRUE(h.collisionShapes()[j.child].empty()) << j.name;
    if (j.name == "l_hip_roll") {
      ASSERT_TRUE(h.collisionShapes()[m.parentLink(j.child)].empty());
    }
    pushed.push_back(k);
    q[k] = j.upper + 0.3;
  }
  ASSERT_EQ(pushed.size(), 2u);
  h.setTargets(q, Eigen::VectorXd::Zero(m.nq()));
  std::vector<double> most(m.nq(), -1e9);
  for (int n = 0; n < 300; ++n) {
    h.step();
    for (int k : pushed) most[k] = std::max(most[k], h.q()[k]);
  }
  for (int k : pushed) {
    // within the overshoot of Bullet's limit row (it closes 0.2 of the error a step)
    EXPECT_LT(most[k], m.qJoint(k).upper + 0.02) << m.qJoint(k).name;
    EXPECT_GT(most[k], m.qJoint(k).upper - 0.05) << m.qJoint(k).name;  // pressed against it
  }
}

TEST(Physics, ServoGainsOffTheLegsAreCappedToWhatALightLoadTakes) {
  // our humanoid: every gain as its description says (the caps change nothing there)
  const Robot ours(kSrc + "/assets/robots/walksim_humanoid.yaml");
  const Humanoid h(ours.r.model, ours.feet, ours.params, ours.r.half_sitting_base, ours.r.half_sitting);
  for (int k = 0; k < ours.r.model.nq(); ++k) {
    const bool leg = h.kp()[k] == ours.params.kp_leg;
    EXPECT_EQ(h.kp()[k], leg ? ours.params.kp_leg : ours.params.kp_other) << ours.r.model.qJoint(k).name;
    EXPECT_EQ(h.kd()[k], leg ? ours.params.kd_leg : ours.params.kd_other) << ours.r.model.qJoint(k).name;
  }
  // the mesh robot's 50 g finger (1.4e-5 + 0.05 * 0.025^2 kg m^2 about its axis): kd and kp
  // at half of I / dt and I / dt^2
  const Robot mb(kSrc + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml");
  const Humanoid m(mb.r.model, mb.feet, mb.params, mb.r.half_sitting_base, mb.r.half_sitting);
  const int q = mb.r.model.joints()[mb.r.model.jointIndex("l_finger1_joint")].q;
  ASSERT_GE(q, 0);
  const double I = 1.1e-5 + 0.05 * 0.025 * 0.025;
  EXPECT_NEAR(m.kd()[q], 0.5 * I / mb.params.dt, 1e-9);
  EXPECT_NEAR(m.kp()[q], 0.5 * I / (mb.params.dt * mb.params.dt), 1e-6);
  EXPECT_LT(m.kd()[q], mb.params.kd_other / 100);
  // the collision shapes as built: hulls of the STL boxes, the soles from the description
  const auto& shapes = m.collisionShapes();
  const int pelvis = mb.r.model.linkIndex("pelvis");
  ASSERT_EQ(shapes[pelvis].size(), 1u);
  EXPECT_EQ(shapes[pelvis][0].kind, CollisionShape::Kind::ConvexHull);
  ASSERT_EQ(shapes[pelvis][0].points.size(), 8u);
  for (const Eigen::Vector3d& v : shapes[pelvis][0].points)
    EXPECT_TRUE(v.cwiseAbs().isApprox(Eigen::Vector3d(0.07, 0.13, 0.06), 1e-6)) << v.transpose();  // its corners
  const auto& sole = shapes[mb.feet[0]];
  ASSERT_EQ(sole.size(), 1u);
  EXPECT_EQ(sole[0].kind, CollisionShape::Kind::Box);
  EXPECT_TRUE(sole[0].size.isApprox(Eigen::Vector3d(0.20, 0.08, walker::kSoleThickness)));
  EXPECT_NEAR(sole[0].origin.translation().z() - sole[0].size.z() / 2, -0.105, 1e-12);  // its bottom on the sole
}

TEST(Physics, ASmallRobotsArmsDoNotRingAndItsFeetStayQuiet) {
  // a 0.6 m robot (assets/robots/walksim_small.*): before each arm joint's gains were capped
  // within what its own load takes, the shoulder and the elbow rang together at 500 Hz -- the
  // light upper arm turns with the elbow -- and the feet's loads swapped by 20 N every step
  // (the CoP 1.5 cm off a still CoM). The servo holds half-sitting, with no static torques.
  const Robot sb(kSrc + "/assets/robots/walksim_small.yaml");
  Humanoid h(sb.r.model, sb.feet, sb.params, sb.r.half_sitting_base, sb.r.half_sitting);
  const int elbow = sb.r.model.joints()[sb.r.model.jointIndex("l_elbow")].q;
  ASSERT_GE(elbow, 0);
  EXPECT_LT(h.kd()[elbow], 0.25 * sb.params.kd_other);  // the arms' damping scaled down together
  // and each leg's stiffness (its ankle's light foot, in the air, rang at 12 times the rate ours has)
  const int ankle = sb.r.model.joints()[sb.r.model.jointIndex("l_ankle_pitch")].q;
  EXPECT_LT(h.kp()[ankle], 0.25 * sb.params.kp_leg);
  h.setStanding(true);
  h.setTargets(sb.r.half_sitting, Eigen::VectorXd::Zero(sb.r.model.nq()));
  double worst = 0.0, swap = 0.0, last = 0.0;
  for (int n = 0; n < 4000; ++n) {
    h.step();
    Eigen::Vector2d c;
    if (n >= 2000 && h.cop(c)) {  // after two seconds: with no static torques it sinks into the servo's sag first
      worst = std::max(worst, (c - h.com().head<2>()).norm());
      swap = std::max(swap, std::abs(h.foot(0).force.z() - last));
    }
    last = h.foot(0).force.z();
  }
  const double weight = sb.r.model.mass() * 9.81;
  EXPECT_NEAR(h.normalForce(), weight, 0.02 * weight);
  EXPECT_LT(worst, 0.005);         // the standing CoP under the CoM
  EXPECT_LT(swap, 0.02 * weight);  // no load traded between the feet from one step to the next
}

TEST(Physics, TheMeshRobotStandsThirtySecondsOnItsHullsAndSoles) {
  const Robot mb(kSrc + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml");
  Humanoid h(mb.r.model, mb.feet, mb.params, mb.r.half_sitting_base, mb.r.half_sitting);
  h.setTargets(mb.r.half_sitting, Eigen::VectorXd::Zero(mb.r.model.nq()));
  const Eigen::Vector3d c0 = h.com();
  for (int n = 0; n < 30000; ++n) h.step();
  EXPECT_LT((h.com() - c0).norm(), 0.01);
  EXPECT_NEAR(h.normalForce(), mb.r.model.mass() * 9.81, 0.02 * mb.r.model.mass() * 9.81);
  EXPECT_GT(h.foot(0).force.z(), 0.3 * mb.r.model.mass() * 9.81);
  EXPECT_GT(h.foot(1).force.z(), 0.3 * mb.r.model.mass() * 9.81);
}

TEST(Physics, ColladaMeshesKeepTheirZUpAndAYUpOneIsTurnedUpright) {
  // the mesh robot's thigh, 0.11 x 0.10 x 0.34 m: as authored (Z_UP), and the same file saying
  // Y_UP, whose y then points up the link's z
  const std::string dae = kSrc + "/assets/robots/walksim_meshbot/meshes/box_0p11x0p1x0p34.dae";
  const auto extent = [](const TriangleMesh& m) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (size_t v = 0; v < m.vertices.size(); v += 6)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], static_cast<double>(m.vertices[v + k]));
        hi[k] = std::max(hi[k], static_cast<double>(m.vertices[v + k]));
      }
    return Eigen::Vector3d(hi - lo);
  };
  const TriangleMesh z = loadMesh(dae);
  EXPECT_EQ(z.vertices.size(), 12u * 3 * 6);
  EXPECT_TRUE(extent(z).isApprox(Eigen::Vector3d(0.11, 0.10, 0.34), 1e-6)) << extent(z).transpose();
  std::ifstream in(dae);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("Z_UP"), 4, "Y_UP");
  const std::string y = ::testing::TempDir() + "/yup.dae";
  std::ofstream(y) << text;
  EXPECT_TRUE(extent(loadMesh(y)).isApprox(Eigen::Vector3d(0.11, 0.34, 0.10), 1e-6)) << extent(loadMesh(y)).transpose();
  // its STL twin: every face's normal points out of the box
  const TriangleMesh stl = loadMesh(kSrc + "/assets/robots/walksim_meshbot/meshes/box_0p11x0p1x0p34.stl");
  ASSERT_EQ(stl.vertices.size(), 12u * 3 * 6);
  for (size_t t = 0; t < stl.vertices.size(); t += 18) {
    const Eigen::Vector3d a(stl.vertices[t], stl.vertices[t + 1], stl.vertices[t + 2]);
    const Eigen::Vector3d b(stl.vertices[t + 6], stl.vertices[t + 7], stl.vertices[t + 8]);
    const Eigen::Vector3d c(stl.vertices[t + 12], stl.vertices[t + 13], stl.vertices[t + 14]);
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3), 0.0) << "triangle " << t / 18;
  }
}

// A body as CAD exports it: every link's inertia with products, its inertial frame turned and
// off the joint, joint axes along none of them. Bullet takes a diagonal inertia in each link's
// body frame (the principal axes); the robot must still move as its URDF says. In zero
// gravity, from rest, one step of joint torques changes the generalised velocity by
// dt M^-1 tau, M the model's mass matrix from the full tensors (walker::massMatrix, which
// Bullet never sees). With the products dropped the same step misses by far more.
// (boxes' inertias turned by some rpy: products up to 29% of the largest moment)
std::string cadLinkUrdf(bool products) {
  const auto inertial = [&](const char* xyz, const char* rpy, double mass, double ixx, double iyy, double izz,
                            double ixy, double ixz, double iyz) {
    char b[512];
    if (!products) ixy = ixz = iyz = 0;
    std::snprintf(b, sizeof b,
                  "<inertial><origin xyz='%s' rpy='%s'/><mass value='%g'/><inertia ixx='%g' iyy='%g' izz='%g' "
                  "ixy='%g' ixz='%g' iyz='%g'/></inertial>",
                  xyz, rpy, mass, ixx, iyy, izz, ixy, ixz, iyz);
    return std::string(b);
  };
  std::string u = "<robot name='cad'>";
  u += "<link name='base'>" + inertial("0.02 -0.01 0.03", "0.3 -0.2 0.5", 4.0, 0.0445284, 0.0410853, 0.0427196, 0.00710945, 0.00384504, -0.00117523) + "</link>";
  u += "<link name='thigh'>" + inertial("0.01 0.02 -0.15", "0 0 0", 2.0, 0.0219054, 0.0193247, 0.00506992, 0.000180918, -0.00115624, 0.00612149) + "</link>";
  u += "<link name='shin'>" + inertial("-0.01 0.0 -0.12", "0.1 0.4 -0.3", 1.0, 0.00759088, 0.0070239, 0.0018019, -0.00043481, -0.00133429, -0.00220696) + "</link>";
  u += "<link name='foot'>" + inertial("0.03 0 -0.02", "0 0 0.2", 0.5, 0.000892087, 0.00198226, 0.00249232, -0.000357033, -0.000430176, -0.0001868) + "</link>";
  u += "<joint name='hip' type='revolute'><parent link='base'/><child link='thigh'/><origin xyz='0 0.1 -0.05' rpy='0.1 0 0.2'/>"
       "<axis xyz='0.2 1 0.1'/><limit lower='-3' upper='3' effort='100' velocity='10'/></joint>";
  u += "<joint name='knee' type='revolute'><parent link='thigh'/><child link='shin'/><origin xyz='0 0 -0.3'/>"
       "<axis xyz='0 1 0'/><limit lower='-3' upper='3' effort='100' velocity='10'/></joint>";
  u += "<joint name='ankle' type='revolute'><parent link='shin'/><child link='foot'/><origin xyz='0 0 -0.3' rpy='0 0.2 0'/>"
       "<axis xyz='1 0 0.3'/><limit lower='-3' upper='3' effort='100' velocity='10'/></joint>";
  return u + "</robot>";
}

TEST(Physics, ARotatedBoxsInertiaIsRecoveredAlongItsPrincipalAxes) {
  // a box's diagonal inertia turned by random rotations (products of inertia, as CAD writes it):
  // the body frame is a right-handed rotation, the moments are the box's, and the body frame and
  // moments give back the tensor; two equal moments (a square box) and two within 1e-9 of each
  // other too, and a diagonal tensor keeps the link's axes
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0, 1);
  for (const Eigen::Vector3d& D : {Eigen::Vector3d(0.02, 0.05, 0.06), Eigen::Vector3d(0.03, 0.03, 0.05),
                                  Eigen::Vector3d(0.04, 0.04 * (1 + 1e-9), 0.07)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Matrix3d R = Eigen::Quaterniond(N(rng), N(rng), N(rng), N(rng)).normalized().toRotationMatrix();
      walker::RobotLink l;
      l.mass = 1.0;
      l.com = Eigen::Vector3d(0.01, -0.02, 0.03);
      l.inertia = R * D.asDiagonal() * R.transpose();
      Eigen::Isometry3d body;
      Eigen::Vector3d moments;
      principalAxes(l, body, moments);
      const Eigen::Matrix3d B = body.linear();
      EXPECT_LT((B.transpose() * B - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_NEAR(B.determinant(), 1.0, 1e-12);
      EXPECT_LT((body.translation() - l.com).norm(), 1e-15);
      Eigen::Vector3d sorted = moments;
      std::sort(sorted.data(), sorted.data() + 3);
      EXPECT_LT((sorted - D).norm(), 1e-12 * D.norm()) << moments.transpose();
      EXPECT_LT((B * moments.asDiagonal() * B.transpose() - l.inertia).norm(), 1e-12 * D.norm());
    }
  }
  walker::RobotLink l;
  l.inertia = Eigen::Vector3d(0.02, 0.05, 0.06).asDiagonal();
  Eigen::Isometry3d body;
  Eigen::Vector3d moments;
  principalAxes(l, body, moments);
  EXPECT_TRUE(body.linear().isIdentity(0.0));
  EXPECT_EQ(moments, l.inertia.diagonal());
}

TEST(Physics, ProductsOfInertiaMoveTheLinksAsTheModelsMassMatrixSays) {
  const walker::RobotModel m = walker::RobotModel::fromUrdfString(cadLinkUrdf(true), "cad.urdf");
  const walker::RobotModel diag = walker::RobotModel::fromUrdfString(cadLinkUrdf(false), "cad.urdf");
  PhysicsParams p;
  p.gravity = 0;
  p.kp_leg = p.kd_leg = p.kp_other = p.kd_other = 0;
  const int feet[2] = {3, 3};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::Quaterniond(0.9, 0.2, -0.3, 0.1).normalized().toRotationMatrix();
  base.translation() = Eigen::Vector3d(0, 0, 3);
  Eigen::VectorXd q0(3), tau(3);
  q0 << 0.4, -0.7, 0.3;
  tau << 2.0, -1.5, 0.5;
  walker::RobotData d(m);
  walker::forwardKinematics(m, base, q0, d);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.nv());
  f.tail(3) = tau;
  const Eigen::VectorXd expect = p.dt * walker::massMatrix(m, d).ldlt().solve(f);
  const auto stepOnce = [&](const walker::RobotModel& model) {
    Humanoid h(model, feet, p, base, q0);
    h.setTargets(q0, Eigen::VectorXd::Zero(3), tau);
    h.step();
    Eigen::VectorXd nu(model.nv());
    nu << h.baseLinearVelocity(), h.baseAngularVelocity(), h.dq();
    return nu;
  };
  const Eigen::VectorXd got = stepOnce(m);
  EXPECT_LT((got - expect).norm(), 1e-6 * expect.norm()) << "bullet " << got.transpose() << "\nmodel  " << expect.transpose();
  // the check can fail: Bullet given the diagonals alone misses by percents
  const Eigen::VectorXd wrong = stepOnce(diag);
  EXPECT_GT((wrong - expect).norm(), 0.01 * expect.norm());
  // and Bullet's link poses are the model's, the principal frames notwithstanding
  Humanoid h(m, feet, p, base, q0);
  for (size_t k = 0; k < m.links().size(); ++k) {
    EXPECT_LT((h.linkPose(static_cast<int>(k)).matrix() - d.pose[k].matrix()).norm(), 1e-9) << m.links()[k].name;
  }
  EXPECT_LT((h.bulletCom() - walker::centerOfMass(m, d)).norm(), 1e-9);
}

}  // namespace
}  // namespace physics
