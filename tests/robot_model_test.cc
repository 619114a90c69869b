// The robot model: kinematic identities, Jacobians against finite differences, and every
// kind of bad input with an error that names the file and the element.
#include "walker/robot/robot_model.h"

#include <filesystem>
#include <fstream>
#include <random>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include "walker/robot/params_reader.h"
#include "walker/robot/description_reader.h"

namespace walker {
namespace {

const std::string kSrc = WALKSIM_SOURCE_DIR;

Eigen::Isometry3d randomBase(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(U(rng), U(rng), U(rng), U(rng)).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(U(rng), U(rng), 1 + U(rng));
  return T;
}

Eigen::VectorXd randomQ(const RobotModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  Eigen::VectorXd q(m.nq());
  for (int k = 0; k < m.nq(); ++k) {
    const auto& j = m.qJoint(k);
    q[k] = j.lower + (j.upper - j.lower) * U(rng);
  }
  return q;
}

// f(path, model, data, rng) on `trials` random states (base and joints) of each robot, the
// kinematics done (forwardKinematics), one random stream a robot
template <class F>
void onRandomStates(const std::vector<std::string>& paths, unsigned seed, int trials, F f) {
  for (const std::string& path : paths) {
    const walksim::RobotDescription r = walksim::loadRobot(path);
    const RobotModel& m = r.model;
    RobotData d(m);
    std::mt19937 rng(seed);
    for (int trial = 0; trial < trials; ++trial) {
      forwardKinematics(m, randomBase(rng), randomQ(m, rng), d);
      f(path, m, d, rng);
    }
  }
}

// exp map of a world-frame rotation vector, applied on the left
Eigen::Isometry3d perturbBase(const Eigen::Isometry3d& T, int k, double h) {
  Eigen::Isometry3d P = T;
  if (k < 3) P.translation()[k] += h;
  else P.linear() = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k - 3)).toRotationMatrix() * T.linear();
  return P;
}

TEST(RobotModel, LoadsOurHumanoid) {
  const walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  const RobotModel& m = r.model;
  EXPECT_EQ(m.nq(), 18);
  EXPECT_NEAR(m.mass(), 58.65, 1e-9);
  // legs: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll, from the pelvis
  const char* chain[] = {"l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"};
  int parent = m.linkIndex("pelvis");
  for (const char* name : chain) {
    const int j = m.jointIndex(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(m.joints()[j].parent, parent) << name;
    parent = m.joints()[j].child;
  }
  EXPECT_EQ(parent, m.linkIndex("l_foot"));
  for (const auto& l : m.links()) {
    ASSERT_GT(l.mass, 0) << l.name;
    const Eigen::Vector3d I = l.inertia.diagonal();
    EXPECT_GE(I[0] + I[1], I[2]);  // triangle inequality
    EXPECT_GE(I[1] + I[2], I[0]);
    EXPECT_GE(I[0] + I[2], I[1]);
  }
  // half-sitting: CoM near 0.81 m, feet 0.2 m apart and flat
  RobotData d(m);
  forwardKinematics(m, r.half_sitting_base, r.half_sitting, d);
  EXPECT_NEAR(centerOfMass(m, d).z(), 0.81, 0.01);
  const Eigen::Vector3d l = d.pose[r.feet[0].link_index] * r.feet[0].center;
  const Eigen::Vector3d rr = d.pose[r.feet[1].link_index] * r.feet[1].center;
  EXPECT_NEAR((l - rr).norm(), 0.2, 1e-12);
  EXPECT_NEAR(l.z(), 0.0, 1e-12);
  EXPECT_TRUE(d.pose[r.feet[0].link_index].linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(RobotModel, AMimicJointIsHeldAtItsOffsetAndNotActuated) {
  const RobotModel m = RobotModel::fromUrdfFile(std::string(WALKSIM_SOURCE_DIR) +
                                                "/assets/robots/walksim_meshbot/urdf/walksim_meshbot.urdf");
  EXPECT_EQ(m.nq(), 22);  // our humanoid's 16, two wrists and two first fingers
  const RobotJoint& f2 = m.joints()[m.jointIndex("l_finger2_joint")];
  EXPECT_EQ(f2.type, RobotJoint::Type::Fixed);
  EXPECT_EQ(f2.q, -1);
  EXPECT_EQ(f2.mimic_of, "l_finger1_joint");
  EXPECT_DOUBLE_EQ(f2.mimic_offset, 0.1);
  // its frame: turned by the offset about its axis (x) from the hand's, at every posture
  RobotData d(m);
  forwardKinematics(m, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(m.nq()), d);
  const Eigen::Matrix3d rel = d.pose[m.linkIndex("l_hand")].linear().transpose() * d.pose[m.linkIndex("l_finger2")].linear();
  EXPECT_TRUE(rel.isApprox(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-12));
  // a mimic of a joint that is not there is an error naming both
  const std::string bad = R"(<robot name="b"><link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="c"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <joint name="j" type="revolute"><parent link="a"/><child link="c"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
    <mimic joint="ghost"/></joint></robot>)";
  try {
    RobotModel::fromUrdfString(bad, "bad.urdf");
    FAIL() << "no error";
  } catch (const RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'j': mimics 'ghost', which is no joint"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, JacobiansMatchFiniteDifferences) {
  for (const std::string& path : {walksim::defaultRobotPath(), kSrc + "/tests/assets/mini_biped.yaml"}) {
    const walksim::RobotDescription r = walksim::loadRobot(path);
    const RobotModel& m = r.model;
    RobotData d(m), d2(m);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Isometry3d base = randomBase(rng);
      const Eigen::VectorXd q = randomQ(m, rng);
      forwardKinematics(m, base, q, d);
      centerOfMass(m, d);
      comJacobian(m, d);
      const int link = r.feet[trial % 2].link_index;
      const Eigen::Vector3d p_local(0.05, -0.02, -0.1);
      frameJacobian(m, d, link, p_local);
      const double h = 1e-6;
      for (int k = 0; k < m.nv(); ++k) {
        Eigen::Isometry3d bp = base, bm = base;
        Eigen::VectorXd qp = q, qm = q;
        if (k < 6) {
          bp = perturbBase(base, k, h);
          bm = perturbBase(base, k, -h);
        } else {
          qp[k - 6] += h;
          qm[k - 6] -= h;
        }
        forwardKinematics(m, bp, qp, d2);
        const Eigen::Vector3d pp = d2.pose[link] * p_local, cp = centerOfMass(m, d2);
        const Eigen::Matrix3d Rp = d2.pose[link].linear();
        forwardKinematics(m, bm, qm, d2);
        const Eigen::Vector3d pm = d2.pose[link] * p_local, cm = centerOfMass(m, d2);
        const Eigen::Matrix3d Rm = d2.pose[link].linear();
        EXPECT_LT(((pp - pm) / (2 * h) - d.J.block<3, 1>(0, k)).norm(), 1e-7) << path << " col " << k;
        EXPECT_LT(((cp - cm) / (2 * h) - d.Jcom.col(k)).norm(), 1e-7) << path << " col " << k;
        // angular: the rotation vector of Rp Rm' over 2h
        const Eigen::AngleAxisd aa(Rp * Rm.transpose());
        EXPECT_LT((aa.axis() * aa.angle() / (2 * h) - d.J.block<3, 1>(3, k)).norm(), 1e-6) << path << " col " << k;
      }
    }
  }
}

TEST(RobotModel, TheComJacobianOfOnePassIsTheMassWeightedMeanOfTheLinksJacobians) {
  // comJacobian (one pass up the tree) against its definition, sum over links of m_k/M times
  // the Jacobian of link k's CoM, on random states, the CAD robot (products of inertia, meshes)
  // and the 44-joint humanoid among them
  onRandomStates({walksim::defaultRobotPath(), kSrc + "/tests/assets/mini_biped.yaml", kSrc + "/tests/assets/humanoid44.yaml",
                  kSrc + "/assets/robots/walksim_cadbot/urdf/walksim_cadbot.yaml"},
                 7, 5, [](const std::string& path, const RobotModel& m, RobotData& d, std::mt19937&) {
                   comJacobian(m, d);
                   const Eigen::MatrixXd Jcom = d.Jcom;
                   Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(3, m.nv());
                   for (size_t k = 0; k < m.links().size(); ++k) {
                     frameJacobian(m, d, static_cast<int>(k), m.links()[k].com);
                     sum += m.links()[k].mass / m.mass() * d.J.topRows<3>();
                   }
                   EXPECT_LT((Jcom - sum).cwiseAbs().maxCoeff(), 1e-12) << path;
                 });
}

TEST(RobotModel, TheComVelocityOfOnePassIsTheComJacobianTimesTheVelocity) {
  // comVelocity (linear in the links) against Jcom (checked by finite differences above) times
  // (v, w, dq), on random states and twists, the 44-joint humanoid among them
  onRandomStates({walksim::defaultRobotPath(), kSrc + "/tests/assets/mini_biped.yaml", kSrc + "/tests/assets/humanoid44.yaml"},
                 5, 5, [](const std::string& path, const RobotModel& m, RobotData& d, std::mt19937& rng) {
                   std::normal_distribution<double> N(0, 1);
                   centerOfMass(m, d);
                   comJacobian(m, d);
                   Eigen::VectorXd nu(m.nv());
                   for (int k = 0; k < m.nv(); ++k) nu[k] = N(rng);
                   const Eigen::Vector3d v = comVelocity(m, d, nu.head<3>(), nu.segment<3>(3), nu.tail(m.nq()));
                   EXPECT_LT((v - d.Jcom * nu).norm(), 1e-12 * (1 + v.norm())) << path;
                 });
}

TEST(RobotModel, MassMatrixIdentities) {
  for (const std::string& path : {walksim::defaultRobotPath(), kSrc + "/assets/robots/walksim_small.yaml"}) {
    const walksim::RobotDescription r = walksim::loadRobot(path);
    const RobotModel& m = r.model;
    RobotData d(m);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 3; ++trial) {
      forwardKinematics(m, randomBase(rng), randomQ(m, rng), d);
      centerOfMass(m, d);
      comJacobian(m, d);
      const Eigen::MatrixXd J = d.Jcom;
      const Eigen::MatrixXd M = massMatrix(m, d);
      ASSERT_EQ(M.rows(), m.nv());
      EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm()) << path;
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << path;
      // the base's linear rows are the linear momentum: the mass times the CoM Jacobian
      EXPECT_LT((M.topRows(3) - m.mass() * J).norm(), 1e-10 * m.mass()) << path;
      // a joint's diagonal entry: everything beyond it, turned about its axis as one body
      for (int k = 0; k < m.nq(); ++k) {
        const RobotJoint& j = m.qJoint(k);
        const Eigen::Vector3d a = d.axis[m.links()[j.child].parent_joint], o = d.pose[j.child].translation();
        double I = 0.0;
        for (int l = 0; l < static_cast<int>(m.links().size()); ++l) {
          int u = l;
          while (u > j.child) u = m.parentLink(u);
          if (u != j.child) continue;
          const RobotLink& L = m.links()[l];
          const Eigen::Matrix3d& R = d.pose[l].linear();
          I += a.dot(R * L.inertia * R.transpose() * a) + L.mass * (d.pose[l] * L.com - o).cross(a).squaredNorm();
        }
        EXPECT_NEAR(M(6 + k, 6 + k), I, 1e-10 * (1 + I)) << path << " " << j.name;
      }
    }
  }
}

TEST(RobotModel, ForwardKinematicsIdentities) {
  const walksim::RobotDescription r = walksim::loadRobot(walksim::defaultRobotPath());
  const RobotModel& m = r.model;
  RobotData d(m), d2(m);
  std::mt19937 rng(5);
  const Eigen::VectorXd q = randomQ(m, rng);
  const Eigen::Isometry3d base = randomBase(rng);
  // moving the base moves every link rigidly; the CoM too
  forwardKinematics(m, Eigen::Isometry3d::Identity(), q, d);
  const Eigen::Vector3d c0 = centerOfMass(m, d);
  forwardKinematics(m, base, q, d2);
  for (size_t k = 0; k < m.links().size(); ++k)
    EXPECT_TRUE((base * d.pose[k]).isApprox(d2.pose[k], 1e-12)) << m.links()[k].name;
  EXPECT_LT((base * c0 - centerOfMass(m, d2)).norm(), 1e-12);
  // a revolute joint keeps the distance between its axis and any child point
  const int knee = m.jointIndex("l_knee");
  const int foot = m.linkIndex("l_foot");
  Eigen::VectorXd q2 = q;
  q2[m.joints()[knee].q] += 0.3;
  forwardKinematics(m, base, q2, d);
  const Eigen::Vector3d a = d2.pose[m.joints()[knee].child].translation();
  EXPECT_NEAR((d.pose[foot].translation() - a).norm(), (d2.pose[foot].translation() - a).norm(), 1e-12);
}

std::string modelError(const std::string& xml) {
  try {
    RobotModel::fromUrdfString(xml, "bad.urdf");
  } catch (const RobotModelError& e) {
    return e.what();
  }
  return "";
}

const char* kLink = R"(<link name="%s"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)";

std::string link(const std::string& name) {
  std::string s = kLink;
  return s.replace(s.find("%s"), 2, name);
}

TEST(RobotModel, BadInputNamesTheFileAndTheElement) {
  EXPECT_NE(modelError("<robot name='x'><link name='a'>").find("bad.urdf: not a valid URDF"), std::string::npos);
  EXPECT_NE(modelError("<robot name='x'>" + link("a") + link("b") +
                       "<joint name='j' type='fixed'><parent link='nope'/><child link='b'/></joint></robot>")
                .find("bad.urdf: not a valid URDF"),
            std::string::npos);
  // two roots
  EXPECT_NE(modelError("<robot name='x'>" + link("a") + link("b") + "</robot>").find("bad.urdf"), std::string::npos);
  EXPECT_EQ(modelError("<robot name='x'><link name='a'><inertial><mass value='0'/><inertia ixx='1' ixy='0' ixz='0' "
                       "iyy='1' iyz='0' izz='1'/></inertial></link></robot>"),
            "bad.urdf: link 'a': mass must be positive, got 0.000000");
  EXPECT_NE(modelError("<robot name='x'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' "
                       "iyy='-1' iyz='0' izz='1'/></inertial></link></robot>")
                .find("bad.urdf: link 'a': inertia is not positive definite"),
            std::string::npos);
  EXPECT_NE(modelError("<robot name='x'><link name='a'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' "
                       "iyy='1' iyz='0' izz='3'/></inertial></link></robot>")
                .find("bad.urdf: link 'a': inertia violates the triangle inequality"),
            std::string::npos);
  // not a tree: a diamond (d hangs from b and from c) and an inner cycle (b -> c -> b)
  const auto fixed = [](const char* name, const char* parent, const char* child) {
    return std::string("<joint name='") + name + "' type='fixed'><parent link='" + parent + "'/><child link='" + child +
           "'/></joint>";
  };
  EXPECT_EQ(modelError("<robot name='x'>" + link("a") + link("b") + link("c") + link("d") + fixed("ab", "a", "b") +
                       fixed("ac", "a", "c") + fixed("bd", "b", "d") + fixed("cd", "c", "d") + "</robot>"),
            "bad.urdf: link 'd' is the child of two joints ('bd' and 'cd'): a URDF must be a tree, every link hanging "
            "from one joint");
  EXPECT_EQ(modelError("<robot name='x'>" + link("a") + link("b") + link("c") + fixed("ab", "a", "b") +
                       fixed("bc", "b", "c") + fixed("cb", "c", "b") + "</robot>"),
            "bad.urdf: link 'b' is the child of two joints ('ab' and 'cb'): a URDF must be a tree, every link hanging "
            "from one joint");
  EXPECT_EQ(modelError("<robot name='x'>" + link("a") + link("b") +
                       "<joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>"),
            "bad.urdf: joint 'j': unsupported joint type (expected revolute, continuous, prismatic or fixed)");
  try {
    RobotModel::fromUrdfFile("/nonexistent.urdf");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent.urdf: cannot open the URDF file");
  }
}

TEST(RobotDescription, MissingFootLinkIsAnError) {
  const std::string dir = testing::TempDir() + "walksim_robot_desc";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/r.urdf") << "<robot name='x'>" << link("a") << link("b")
                                 << "<joint name='j' type='fixed'><parent link='a'/><child link='b'/></joint></robot>";
  std::ofstream(dir + "/r.yaml") << "urdf: r.urdf\ntrunk: a\nfeet:\n  left: {link: b, sole_length: 0.2, sole_width: 0.1}\n"
                                    "  right: {link: toe, sole_length: 0.2, sole_width: 0.1}\n";
  try {
    walksim::loadRobot(dir + "/r.yaml");
    FAIL();
  } catch (const RobotModelError& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/r.yaml:5: feet.right.link: no link 'toe' in " + dir + "/r.urdf");
  }
}

// A folder holding the mini biped's URDF as m.urdf, and a description of it (its feet, then
// the section a test is about) written beside it as m.yaml.
struct MiniBiped {
  std::string dir;
  explicit MiniBiped(const std::string& name) : dir(testing::TempDir() + name) {
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(kSrc + "/tests/assets/mini_biped.urdf", dir + "/m.urdf",
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::string yaml() const { return dir + "/m.yaml"; }
  walksim::RobotDescription load(const std::string& section) const {
    std::ofstream(yaml()) << "urdf: m.urdf\ntrunk: hips\nfeet:\n"
                          << "  left: {link: left_sole_link, sole_length: 0.16, sole_width: 0.09}\n"
                          << "  right: {link: right_sole_link, sole_length: 0.16, sole_width: 0.09}\n"
                          << section;
    return walksim::loadRobot(yaml());
  }
  // The error loading that section gives ("no error" if none).
  std::string error(const std::string& section) const {
    try {
      load(section);
    } catch (const RobotModelError& e) {
      return e.what();
    } catch (const walksim::ConfigError& e) {  // its walker: section's
      return e.what();
    }
    return "no error";
  }
  // Each section's error says its message and names the file at `where` ("m.yaml:" or a line).
  template <size_t N>
  void expectErrors(const std::pair<std::string, std::string> (&bad)[N], const std::string& where) const {
    for (const auto& [section, message] : bad) {
      const std::string e = error(section);
      EXPECT_NE(e.find(message), std::string::npos) << section << " gave: " << e;
      EXPECT_NE(e.find(where), std::string::npos) << e;
    }
  }
};

TEST(RobotDescription, ItsWalkerSectionIsReadWithItOnTheDefaultsAndItsErrorsNameTheFile) {
  // read once, with the rest of the description (robot-info refuses what run would)
  const MiniBiped mb("walksim_robot_walker_section");
  const walksim::RobotDescription r = mb.load("walker: {N: 20, alpha: 2}\n");
  EXPECT_EQ(r.walker.N, 20);
  EXPECT_EQ(r.walker.alpha, 2.0);
  EXPECT_EQ(r.walker.beta, walker::WalkerParams{}.beta);
  EXPECT_EQ(r.walker_keys, (std::set<std::string>{"N", "alpha"}));
  EXPECT_EQ(mb.error("walker: {speed: 3}\n"), mb.yaml() + ":6: unknown parameter 'speed'");
  EXPECT_NE(mb.error("walker: {alpha: -1}\n").find(mb.yaml() + ": parameter 'alpha'"), std::string::npos) << mb.error("walker: {alpha: -1}\n");
}

TEST(RobotDescription, PerJointServoGains) {
  const MiniBiped mb("walksim_robot_gains");
  const walksim::RobotDescription r = mb.load("servo: {kp_leg: 500, joints: {left_knee_joint: [900, 7]}}\n");
  EXPECT_EQ(r.physics.kp_leg, 500);
  ASSERT_EQ(r.physics.joint_gains.size(), 1u);
  EXPECT_EQ(r.physics.joint_gains[0].q, r.model.joints()[r.model.jointIndex("left_knee_joint")].q);
  EXPECT_EQ(r.physics.joint_gains[0].kp, 900);
  EXPECT_EQ(r.physics.joint_gains[0].kd, 7);
  EXPECT_EQ(mb.error("servo: {joints: {elbow: [1, 1]}}\n"), mb.yaml() + ":6: servo.joints: no actuated joint 'elbow'");
  // the legs' damping while walking: hard unless the description says soft
  EXPECT_FALSE(r.physics.soft_walking_damping);
  EXPECT_TRUE(mb.load("servo: {walking_damping: soft}\n").physics.soft_walking_damping);
  EXPECT_FALSE(mb.load("servo: {walking_damping: hard}\n").physics.soft_walking_damping);
  EXPECT_EQ(mb.error("servo: {walking_damping: mushy}\n"), mb.yaml() + ":6: servo.walking_damping: expected hard or soft");
}

TEST(RobotDescription, ContactParametersAndTheirErrors) {
  const MiniBiped mb("walksim_robot_contact");
  const walksim::RobotDescription r =
      mb.load("contact: {friction: 0.8, stiffness: 1.0e6, damping: 1.0e4, spinning_friction: 0.02}\n");
  EXPECT_EQ(r.physics.friction, 0.8);
  EXPECT_EQ(r.physics.contact_stiffness, 1.0e6);
  EXPECT_EQ(r.physics.contact_damping, 1.0e4);
  EXPECT_EQ(r.physics.spinning_friction, 0.02);
  EXPECT_EQ(mb.error("contact: {stiffnes: 1}\n"),
            mb.yaml() + ":6: contact: unknown key 'stiffnes' (expected friction, stiffness, damping, spinning_friction)");
  EXPECT_EQ(mb.error("contact: {damping: -1}\n"), mb.yaml() + ":6: contact.damping: expected a finite number >= 0");
  EXPECT_EQ(mb.error("contact: [1, 2]\n"), mb.yaml() + ":6: contact: expected a map of numbers");
}

TEST(RobotDescription, AnImpossibleRobotIsRefusedNamingTheField) {
  // each was run and reported as a fall (exit 3), or as a CoM "nan m above the soles"
  const MiniBiped mb("walksim_robot_impossible");
  const auto feetError = [&](const std::string& left) {
    std::ofstream(mb.yaml()) << "urdf: m.urdf\ntrunk: hips\nfeet:\n  left: " << left
                             << "\n  right: {link: right_sole_link, sole_length: 0.16, sole_width: 0.09}\n";
    try {
      walksim::loadRobot(mb.yaml());
    } catch (const RobotModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(feetError("{link: left_sole_link, sole_length: .inf, sole_width: 0.09}"),
            mb.yaml() + ":4: sole_length: expected a finite number, got .inf");
  EXPECT_EQ(feetError("{link: left_sole_link, sole_length: 1e6, sole_width: 0.09}"),
            mb.yaml() + ":4: feet.left: a sole of at most 1 m expected, got 1e6 x 0.09 m");
  EXPECT_EQ(feetError("{link: hips, sole_length: 0.16, sole_width: 0.09}"),
            mb.yaml() + ":4: feet.left.link: 'hips' is the trunk: a foot is a link of its own below it");
  EXPECT_EQ(feetError("{link: left_sole_link, sole_length: 0.16, sole_width: 0.09, sole_center: [0, .nan, 0]}"),
            mb.yaml() + ":4: sole_center: expected a finite number, got .nan");
  EXPECT_EQ(mb.error("postures:\n  half_sitting: {left_knee_joint: .nan}\n"),
            mb.yaml() + ":7: left_knee_joint: expected a finite number, got .nan");
  EXPECT_EQ(modelError("<robot name='x'><link name='a'><inertial><mass value='nan'/><inertia ixx='1' ixy='0' ixz='0' "
                       "iyy='1' iyz='0' izz='1'/></inertial></link></robot>"),
            "bad.urdf: link 'a': mass must be positive, got 'nan'");
}

TEST(RobotDescription, PosturesAndTheirErrors) {
  const MiniBiped mb("walksim_robot_postures");
  const walksim::RobotDescription r = mb.load("postures:\n  half_sitting: {left_knee_joint: 0.3}\n");
  EXPECT_EQ(r.half_sitting[r.model.joints()[r.model.jointIndex("left_knee_joint")].q], 0.3);
  EXPECT_EQ(mb.load("").half_sitting.norm(), 0.0);  // no postures: every joint at zero
  EXPECT_EQ(mb.error("postures: 5\n"), mb.yaml() + ":6: postures: expected a map of named postures (half_sitting)");
  EXPECT_EQ(mb.error("postures:\n  half_sitting: [1, 2]\n"), mb.yaml() + ":7: half_sitting: expected a map of joint: angle");
  EXPECT_EQ(mb.error("postures:\n  half_sitting: {elbow: 0.1}\n"),
            mb.yaml() + ":7: half_sitting: no actuated joint 'elbow' in " + mb.dir + "/m.urdf");
}

TEST(RobotDescription, ItsSensorsSectionIsReadAndItsErrorsNameTheFileLineAndKey) {
  const MiniBiped mb("walksim_robot_sensors_section");
  // unsaid: the IMU on the trunk, at the control rate, without noise or bias
  const walksim::RobotDescription plain = mb.load("");
  EXPECT_EQ(plain.sensors.imu.link, "hips");
  EXPECT_EQ(plain.sensors.imu.link_index, plain.trunk_index);
  EXPECT_EQ(plain.sensors.imu.rate, 1000.0);
  EXPECT_EQ(plain.sensors.imu.gyro_noise, 0.0);
  EXPECT_EQ(plain.sensors.encoder_noise, 0.0);
  EXPECT_EQ(plain.sensors.force_noise, 0.0);
  EXPECT_EQ(plain.sensors.push_time, 0.02);  // the push measured
  const walksim::RobotDescription r = mb.load(
      "sensors:\n  imu: {link: left_sole_link, rate: 500, gyro_noise: 0.001, gyro_bias: [0.01, 0, -0.02],\n"
      "        accel_noise: 0.05, accel_bias: [0, 0.1, 0]}\n  encoder_noise: 0.0001\n  force_noise: 2.5\n  seed: 7\n"
      "  push_time: 0\n");
  EXPECT_EQ(r.sensors.imu.link, "left_sole_link");
  EXPECT_EQ(r.sensors.imu.link_index, r.feet[0].link_index);
  EXPECT_EQ(r.sensors.imu.rate, 500.0);
  EXPECT_EQ(r.sensors.imu.gyro_noise, 0.001);
  EXPECT_EQ(r.sensors.imu.gyro_bias, Eigen::Vector3d(0.01, 0, -0.02));
  EXPECT_EQ(r.sensors.imu.accel_bias, Eigen::Vector3d(0, 0.1, 0));
  EXPECT_EQ(r.sensors.encoder_noise, 0.0001);
  EXPECT_EQ(r.sensors.force_noise, 2.5);
  EXPECT_EQ(r.sensors.seed, 7u);
  EXPECT_EQ(r.sensors.push_time, 0.0);  // no push measured
  const std::pair<std::string, std::string> bad[] = {
      {"sensors: 3\n", "m.yaml:6: sensors: expected a map"},
      {"sensors: {imu: {link: nowhere}}\n", "sensors.imu.link: no link 'nowhere'"},
      {"sensors: {imu: {rate: 300}}\n", "sensors.imu.rate: expected a divisor of the control rate (1000 Hz)"},
      {"sensors: {imu: {rate: 2000}}\n", "sensors.imu.rate: expected a divisor"},
      {"sensors: {imu: {gyro_noise: -1}}\n", "sensors.imu.gyro_noise: expected a finite number >= 0"},
      {"sensors: {imu: {gyro_bias: [1, 2]}}\n", "sensors.imu.gyro_bias: expected [x, y, z]"},
      {"sensors: {imu: {magnetometer: 1}}\n", "sensors.imu: unknown key 'magnetometer'"},
      {"sensors: {encoder_noise: x}\n", "encoder_noise: expected a number"},
      {"sensors: {seed: 1.5}\n", "sensors.seed: expected a whole number >= 0"},
      {"sensors: {force_noise: -2}\n", "sensors.force_noise: expected a finite number >= 0"},
      {"sensors: {push_time: -0.01}\n", "sensors.push_time: expected a finite number >= 0"},
      {"sensors: {push_time: 2}\n", "sensors.push_time: expected 0 (no push measured) or a time constant under 1 s"},
      {"sensors: {lidar: 1}\n", "sensors: unknown key 'lidar' (expected encoder_noise, force_noise, push_time, imu, seed)"},
  };
  mb.expectErrors(bad, "m.yaml:");
}

TEST(RobotDescription, ItsCameraIsReadAndItsErrorsNameTheFileLineAndKey) {
  const MiniBiped mb("walksim_robot_camera_section");
  // a link alone: the defaults (640x480, 60 degrees across, 30 Hz, clean, on time, sharp)
  const walksim::RobotDescription plain = mb.load("camera: hips\n");
  EXPECT_EQ(plain.camera, "hips");
  EXPECT_EQ(plain.camera_params.width, 640);
  EXPECT_EQ(plain.camera_params.height, 480);
  EXPECT_EQ(plain.camera_params.hfov_deg, 60.0);
  EXPECT_EQ(plain.camera_params.rate, 30.0);
  EXPECT_EQ(plain.camera_params.exposure, 0.0);
  const walksim::RobotDescription r = mb.load(
      "camera: {link: hips, width: 320, height: 240, hfov_deg: 90, rate: 20, noise: 2, latency_frames: 3,\n"
      "         exposure: 0.02, exposure_samples: 6}\n");
  EXPECT_EQ(r.camera_params.width, 320);
  EXPECT_EQ(r.camera_params.height, 240);
  EXPECT_EQ(r.camera_params.hfov_deg, 90.0);
  EXPECT_EQ(r.camera_params.rate, 20.0);
  EXPECT_EQ(r.camera_params.noise, 2.0);
  EXPECT_EQ(r.camera_params.latency_frames, 3);
  EXPECT_EQ(r.camera_params.exposure, 0.02);
  EXPECT_EQ(r.camera_params.exposure_samples, 6);
  const std::pair<std::string, std::string> bad[] = {
      {"camera: nowhere\n", "camera: no link 'nowhere'"},
      {"camera: {width: 320}\n", "camera: expected a link name, or {link: LINK"},
      {"camera: {link: hips, width: 10}\n", "camera.width: expected a whole number from 16 to 4096"},
      {"camera: {link: hips, latency_frames: 1.5}\n", "camera.latency_frames: expected a whole number from 0 to 30"},
      {"camera: {link: hips, hfov_deg: 180}\n", "camera.hfov_deg: expected 1 to 170 degrees"},
      {"camera: {link: hips, rate: 0}\n", "camera.rate: expected a positive number of frames a second"},
      {"camera: {link: hips, noise: -1}\n", "camera.noise: expected a finite number >= 0"},
      {"camera: {link: hips, noise: 300}\n", "camera.noise: expected 0 to 100 grey levels"},
      {"camera: {link: hips, exposure: 0.05}\n", "camera.exposure: expected 0 (no motion blur) or seconds shorter than a frame"},
      {"camera: {link: hips, exposure: -0.01}\n", "camera.exposure: expected a finite number >= 0"},
      {"camera: {link: hips, exposure: 0.01, exposure_samples: 1}\n", "camera.exposure_samples: expected a whole number from 2 to 16"},
      {"camera: {link: hips, shutter: 1}\n", "unknown key 'shutter'"},
  };
  mb.expectErrors(bad, "m.yaml:6");
}

}  // namespace
}  // namespace walker
