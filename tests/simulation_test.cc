// The simulation loop stepped from a test, as a front end steps it: open loop it is the walker
// itself; in physics the robot walks on the plan, pushes act, a fall is flagged once, and two
// runs are the same bit for bit.
#include <cmath>
#include <filesystem>
#include <functional>

#include <fstream>
#include <map>
#include <regex>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "walker/robot/description_reader.h"
#include "app/run.h"
#include "walker/robot/params_reader.h"
#include "app/session.h"
#include "app/visual_servo.h"
#include "tests/wild_sessions.h"
#include "tests/acceptance.h"
#include "tests/sim_helpers.h"
#include "sim/driver.h"
#include "sim/simulation.h"
#include "sim/tick_record.h"

namespace walksim {
namespace {

using walksim_test::humanoid;
using walksim_test::paramsFor;

// Forward from 0.3 s, then sideways from 1.2 s.
walker::VelocityCommand command(double t) {
  if (t < 0.3 - 1e-9) return {};
  if (t < 1.2 - 1e-9) return {0.2, 0.0, 0.0};
  return {0.0, -0.1, 0.0};
}

TEST(Simulation, OpenLoopItIsTheWalkerTickForTick) {
  const walker::WalkerParams p = paramsFor(nullptr);
  Simulation sim(nullptr, p);
  walker::PatternGenerator pg(p);
  EXPECT_FALSE(sim.physics());
  EXPECT_EQ(sim.robot(), nullptr);
  size_t landed = 2;  // the initial stances land on tick 0
  for (int64_t n = 0; n < 2000; ++n) {
    const double t = sim.nextTime();
    EXPECT_EQ(t, n * p.control_dt);
    sim.push(0, Eigen::Vector3d(100, 0, 0), 0.1);  // ignored open loop
    const Tick& tick = sim.step(command(t));
    pg.setCommand(command(t));
    const walker::WalkingReference& r = pg.tick();
    ASSERT_EQ(tick.n, n);
    EXPECT_EQ(tick.t, t);
    EXPECT_EQ(tick.sample, n % p.ticksPerSample() == 0);
    EXPECT_FALSE(tick.fell);
    EXPECT_EQ(sim.reference().com, r.com) << n;
    EXPECT_EQ(sim.reference().foot[1].x, r.foot[1].x) << n;
    EXPECT_EQ(sim.command().vy, command(t).vy);
    // the planned CoP in its sole up to the millimetre the walker gives way by on a sudden
    // change of command (walker_events; the property tests of the walker hold it tighter)
    EXPECT_LE(tick.cop_outside, 0.002);
    if (n > 0) landed += tick.landed;
    EXPECT_EQ(landed, sim.walker().footsteps().size());
  }
  // the command changed mid-run: the walker went forward, then to the right
  EXPECT_GT(sim.reference().com.x(), 0.1);
  EXPECT_LT(sim.reference().com.y(), -0.02);
}

TEST(Simulation, InPhysicsTheRobotWalksOnThePlanAndLandsWhereItIsMeasured) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  Simulation sim(&humanoid(), p);
  ASSERT_TRUE(sim.physics());
  ASSERT_TRUE(sim.drivesRobot());
  double worst = 0;
  int landings = 0;
  for (int64_t n = 0; n <= 3500; ++n) {  // the sideways command is reached at 1.65 s (ramp)
    const Tick& tick = sim.step(command(sim.nextTime()));
    ASSERT_FALSE(sim.fallen()) << "tick " << n;
    EXPECT_LE(tick.cop_outside, 0.002);
    worst = std::max(worst, (sim.measured().com - sim.reference().com).head<2>().norm());
    // the measurement is the robot's, this tick
    for (int f = 0; f < 2; ++f) EXPECT_EQ(sim.measured().sole[f], sim.robot()->sole(f));
    EXPECT_EQ(sim.measured().com, sim.robot()->humanoid().com());
    EXPECT_LT(sim.controller()->ikResult().residual, 1e-5);
    // each landing is measured on its tick, where the plan put it
    for (size_t k = sim.walker().footsteps().size() - tick.landed; k < sim.walker().footsteps().size(); ++k) {
      const walker::Footstep& planned = sim.walker().footsteps()[k];
      const Eigen::Vector3d& m = sim.landings()[k];
      EXPECT_LT(std::hypot(m.x() - planned.x, m.y() - planned.y), 0.02) << "step " << k;
      ++landings;
    }
  }
  EXPECT_EQ(sim.landings().size(), sim.walker().footsteps().size());
  EXPECT_GE(landings, 4);  // the two stances and at least two steps
  EXPECT_LT(worst, 0.03);  // the measured CoM follows the planned one
  EXPECT_GT(sim.measured().com.x(), 0.1);
  EXPECT_LT(sim.measured().com.y(), -0.02);
}

// A session's boxes are solid in physics (sim/world.h): walking forward at a wall, the robot gets
// no further than it (it may fall on it), where without the wall it walks on past; a box sliding
// into the standing robot pushes it back, where without it the robot stands still.
TEST(Simulation, TheWorldsBoxesAreSolidObstaclesInPhysics) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  World wall, slider;
  wall.boxes.push_back({{0.3, 2.0, 1.5}, {0.9, 0.0, 0.75}, 0.0, {0, 0}});  // its face at x = 0.75
  slider.boxes.push_back({{0.3, 1.0, 1.2}, {0.6, 0.0, 0.6}, 0.0, {-0.3, 0}});
  const auto run = [&](const World* world, double vx, double seconds) {
    SimulationOptions o;
    o.world = world;
    Simulation sim(&humanoid(), p, o);
    double most_x = -1e9;
    while (sim.nextTime() < seconds && !sim.fallen()) {
      sim.step({vx, 0.0, 0.0});
      EXPECT_FALSE(sim.diverged());
      most_x = std::max(most_x, sim.measured().com.x());
    }
    return std::make_pair(most_x, sim.measured().com.x());
  };
  const double start = run(nullptr, 0.0, 0.01).second;
  EXPECT_GT(run(nullptr, 0.25, 8.0).first, 1.2) << "walking on where no wall stands";
  const double at_wall = run(&wall, 0.25, 8.0).first;
  EXPECT_LT(at_wall, 0.75) << "the CoM through the wall";
  EXPECT_NEAR(run(nullptr, 0.0, 3.0).second, start, 0.01) << "standing, nothing pushing";
  const double pushed = run(&slider, 0.0, 3.0).second;
  EXPECT_LT(pushed, start - 0.05) << "the sliding box did not push the robot";
  std::printf("walking at a wall 0.75 m ahead: the CoM got to x = %.3f m; a box sliding at 0.3 m/s pushed it %.3f m back\n",
              at_wall, start - pushed);
}

TEST(Simulation, StandingTheMeasuredCopStaysUnderTheComAlsoAfterAStop) {
  // Standing from the start, and again once a walk has stopped, the measured CoP stays within
  // 5 mm of the measured CoM's ground projection on every tick (from the first second; after
  // a stop, from 1.5 s after the last landing): no contact chatter (physics::Humanoid::
  // setStanding). Measured: 0.2-0.3 mm, against 6 cm before the legs' damping was solved soft.
  // The small robot (0.6 m, assets/robots/walksim_small.*) too: before the servo's gains were
  // capped by the rates of the robot's inertia matrix, its arms and its feet rang on their
  // joints at 500 Hz, and it fell on its first step. And the CAD-exported 33 kg one.
  const std::string src = WALKSIM_SOURCE_DIR;
  for (const std::string& path : {defaultRobotPath(), src + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml",
                                  src + "/assets/robots/walksim_small.yaml",
                                  src + "/assets/robots/walksim_cadbot/urdf/walksim_cadbot.yaml"}) {
    const std::string robot = std::filesystem::path(path).stem().string();
    const RobotDescription r = loadRobot(path);
    const walker::WalkerParams p = paramsFor(&r);
    Simulation sim(&r, p);
    double worst_standing = 0, worst_stopped = 0;
    double last_landing = 0;
    for (int64_t n = 0; n <= 9000; ++n) {
      const double t = sim.nextTime();
      // stand 2 s, walk forward 2 s, stop
      const Tick& tick = sim.step(t >= 2.0 - 1e-9 && t < 4.0 - 1e-9 ? walker::VelocityCommand{0.2, 0.0, 0.0}
                                                                     : walker::VelocityCommand{});
      ASSERT_FALSE(sim.fallen()) << robot << " tick " << n;
      if (tick.landed > 0) last_landing = tick.t;
      const double off = (sim.measured().cop - sim.measured().com.head<2>()).norm();
      if (tick.t >= 1.0 && tick.t < 2.0) worst_standing = std::max(worst_standing, off);
      if (tick.t > 4.0 && tick.t >= last_landing + 1.5) worst_stopped = std::max(worst_stopped, off);
    }
    EXPECT_GT(last_landing, 4.0) << robot;
    EXPECT_LT(last_landing, 7.0) << robot;  // it stopped, with time left to stand
    EXPECT_LT(worst_standing, 0.005) << robot;
    EXPECT_LT(worst_stopped, 0.005) << robot;
    RecordProperty(std::string("worst_standing_m_") + robot, std::to_string(worst_standing));
    RecordProperty(std::string("worst_stopped_m_") + robot, std::to_string(worst_stopped));
  }
}

TEST(Simulation, ThePlanAndThePhysicsHaveOneGravityTheWalkersG) {
  // g: 8 m/s^2 (a config's walker.g): the ground carries the robot's weight under that gravity,
  // not 9.81's, standing and walking forward for 4 s without a fall
  walker::WalkerParams p = paramsFor(&humanoid());
  p.g = 8.0;
  Simulation sim(&humanoid(), p);
  const double weight = humanoid().model.mass() * p.g;
  double standing = 0;
  for (int64_t n = 0; n < 6000; ++n) {
    sim.step(n < 1000 ? walker::VelocityCommand{} : walker::VelocityCommand{0.2, 0.0, 0.0});
    if (n >= 500 && n < 1000) standing += sim.robot()->humanoid().normalForce() / 500;
    ASSERT_FALSE(sim.fallen()) << n;
  }
  EXPECT_NEAR(standing, weight, 0.01 * weight);
  EXPECT_GT(sim.measured().com.x(), 0.4);  // it walked
}

TEST(RunConfig, EachParameterSaysWhereItsValueCameFrom) {
  // the small robot's description (its walker: section sets none), a config setting alpha and
  // swing_height: those two from the config, the CoM height and sole adapted to the robot, the
  // rest the defaults
  const std::string src = WALKSIM_SOURCE_DIR;
  const std::string config = testing::TempDir() + "/sources.yaml";
  std::ofstream(config) << "alpha: 2\nswing_height: 0.03\n";
  RunOptions o;
  o.robot_path = src + "/assets/robots/walksim_small.yaml";
  o.config_path = config;
  const WalkerSetup w = readWalkerSetup(o);
  EXPECT_EQ(w.sources["alpha"], "config " + config);
  EXPECT_EQ(w.sources["swing_height"], "config " + config);
  EXPECT_EQ(w.sources["com_height"], "robot " + w.robot->path + " (adapted to it)");
  EXPECT_EQ(w.sources["foot_length"], "robot " + w.robot->path + " (adapted to it)");
  EXPECT_EQ(w.sources["beta"], "default");
  EXPECT_EQ(w.sources["N"], "default");
  // every parameter run.json has, and nothing else
  EXPECT_EQ(w.sources.size(), toJson(w.params).size());
  // open loop: no robot, so nothing is adapted
  o.physics = false;
  o.robot_path.clear();
  const WalkerSetup open = readWalkerSetup(o);
  EXPECT_EQ(open.sources["com_height"], "default");
  EXPECT_EQ(open.sources["alpha"], "config " + config);
  // open loop with a robot: the walker plans for it (nothing simulates it)
  o.robot_path = src + "/assets/robots/walksim_small.yaml";
  const WalkerSetup planned = readWalkerSetup(o);
  EXPECT_EQ(planned.sources["com_height"], "robot " + planned.robot->path + " (adapted to it)");
  EXPECT_EQ(planned.params.com_height, w.params.com_height);
  EXPECT_EQ(planned.params.foot_width, w.params.foot_width);
}

// What `walksim run SESSION --robot ROBOT` does, in-process through drive(), with the acceptance
// measured on every tick of it (walksim_test::AcceptanceMeter, as on a run's files).
class AcceptanceSink : public Sink {
 public:
  AcceptanceSink(const walker::WalkerParams& p) : meter_(p.foot_length, p.foot_width) {}
  void onTick(const Simulation& sim, const Tick&) override { meter_.tick(walksim_test::acceptanceTick(sim.record())); }
  void onEnd(const Simulation& sim) override {
    for (const walker::Footstep& s : sim.walker().footsteps()) {
      if (s.index < 2) continue;  // the initial stances
      const Eigen::Vector3d &m = sim.landings()[s.index], &e = sim.estimatedLandings()[s.index];
      meter_.landing(m.x() - s.x, m.y() - s.y, m.z() - s.yaw);
      meter_.estimatedLanding(e.x() - s.x, e.y() - s.y);
    }
  }
  walksim_test::Acceptance result() const { return meter_.result(); }

 private:
  walksim_test::AcceptanceMeter meter_;
};

// Every shipped session in physics for a robot given by its description alone (neither servo:
// nor contact:): no fall, the whole session, landings within 2 cm of their plan, the measured CoP
// inside the stance sole on 98% of the single-support ticks and on 99% of those where that sole
// alone is loaded, and never more than 1 cm outside the soles that carry a load. Returns each
// session's run.json robot and params.
// described: the description may tune the servo and contacts (else it must not).
std::map<std::string, nlohmann::json> walkEveryShippedSession(const std::string& robot, bool described = false) {
  const std::string yaml = walksim_test::slurp(robot);
  if (!described) {
    EXPECT_EQ(yaml.find("servo:"), std::string::npos);
    EXPECT_EQ(yaml.find("contact:"), std::string::npos);
  }
  std::map<std::string, nlohmann::json> runs;
  for (const auto& e : std::filesystem::directory_iterator(std::string(WALKSIM_SOURCE_DIR) + "/assets/sessions")) {
    const std::string name = e.path().stem().string();
    RunOptions o;
    o.session_path = e.path().string();
    o.robot_path = robot;
    const WalkerSetup w = readWalkerSetup(o);
    const Session session = loadSession(o.session_path);
    if (session.servo && w.robot->camera.empty()) continue;  // no camera to servo with (the CAD robot's starter)
    Simulation sim(w.robot.get(), w.params, simulationOptions(o));
    SessionPlayer player(session, w.params.control_dt);
    std::unique_ptr<VisualServo> servo;  // a servo session: walked by the robot's own camera
    if (session.servo)
      servo = std::make_unique<VisualServo>(session, sim, *w.robot, testing::TempDir() + "walksim-" + name + "-servo.csv");
    AcceptanceSink sink(w.params);
    DriveOptions d;
    d.last_tick = std::llround(session.duration / w.params.control_dt);
    drive(sim, servo ? static_cast<CommandSource&>(*servo) : player, sink, d);
    sink.onEnd(sim);  // as the run's outputs are told, after drive()
    EXPECT_EQ(exitCode(sim, 0), kExitOk) << name;
    EXPECT_FALSE(sim.fallen()) << name;
    EXPECT_NEAR(sim.last().t, session.duration, 1e-9) << name;
    const walksim_test::Acceptance a = sink.result();
    if (name != "stand") {
      EXPECT_GT(a.landings, 2) << name;  // it walked: the landings are measured
    } else {
      // it stands the 30 s, its measured CoP within 5 mm of its CoM's projection on every tick
      // after the first second
      EXPECT_LT(a.worst_standing_cop, 0.005) << name;
      testing::Test::RecordProperty("standing_cop_m", std::to_string(a.worst_standing_cop));
    }
    EXPECT_LT(a.worst_landing, 0.02) << name;
    EXPECT_GE(a.cop_inside, 0.98) << name << " (" << a.single_ticks << " single-support ticks)";
    EXPECT_GE(a.cop_inside_alone, 0.99) << name << " (" << a.alone_ticks << " single-support ticks on one sole)";
    EXPECT_LT(a.cop_outside_support, 0.01) << name;
    // ticks of contact chatter at a landing, not a hop (tens of milliseconds in the air); the
    // most, measured: the small robot's Fig. 5, 33 ticks over 14 landings, 11 in a row once
    EXPECT_LE(a.airborne_ticks, std::max(3 * a.landings, 20)) << name;
    EXPECT_LE(a.longest_airborne, 15) << name;
    // the state estimator on the truth, for this robot too (its sole forces: a small robot's)
    EXPECT_LT(a.worst_estimate, 0.01) << name;
    EXPECT_LT(a.worst_estimate_vel, 0.05) << name;
    testing::Test::RecordProperty("worst_estimate_m_" + name, std::to_string(a.worst_estimate));
    testing::Test::RecordProperty("worst_cop_outside_m_" + name, std::to_string(a.cop_outside));
    runs[name] = {{"robot", describe(*w.robot, w.params.com_height)}, {"params", toJson(w.params)}};
  }
  return runs;
}

TEST(Robots, AMeshRobotWithOnlyItsDescriptionWalksEveryShippedSession) {
  // walksim_meshbot as such robots are published: package:// meshes found through its
  // package.xml (DAE visuals, STL collision, no primitive), mimic fingers on light hands, soles
  // 0.20 x 0.08 m, the hip yaw after the hip pitch, and a description with neither servo: nor
  // contact:. Its CoP leaves the stance sole only under the sideways push, when the swing foot
  // strikes the ground early (by 23 cm: the CoP between both soles, each carrying a load).
  const std::string robot = std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_meshbot/walksim_meshbot.yaml";
  for (const auto& [name, j] : walkEveryShippedSession(robot)) {
    if (name != "stand") continue;
    // what it collides as and which joints only follow, in run.json
    const auto& r = j["robot"];
    EXPECT_EQ(r["dof"], 22);
    EXPECT_EQ(r["collides_as"]["l_foot"], "sole box 0.2 x 0.08 from the robot description");
    EXPECT_EQ(r["collides_as"]["pelvis"].get<std::string>().rfind("convex hull of package://walksim_meshbot/meshes/", 0), 0u)
        << r["collides_as"];
    EXPECT_EQ(r["collides_as"]["l_finger2"].get<std::string>().find("(8 vertices)") != std::string::npos, true);
    EXPECT_EQ(r["mimic_joints"].size(), 2u);
    EXPECT_EQ(r["mimic_joints"][0]["mimics"], "l_finger1_joint");
    // the hip yaw comes after the hip pitch (joints in chain order), and it is the one that
    // bounds the feet's turn from the trunk, (31): its -0.52 rad less the margin
    EXPECT_EQ(r["joints"][0]["name"], "l_hip_pitch");
    EXPECT_EQ(r["joints"][2]["name"], "l_hip_yaw");
    EXPECT_NEAR(j["params"]["foot_trunk_angle_in"].get<double>(), 0.52 - 0.03, 1e-12);
  }
}

TEST(Robots, ARobotAsCadExportsItWithItsStarterDescriptionWalksEveryShippedSession) {
  // assets/robots/walksim_cadbot (scripts/make-cadbot.py): 1.3 m and 33 kg, the hip pitch, roll
  // and yaw in that order, every link's inertia with products (up to 28% of its largest moment:
  // physics refused such a robot before its bodies went along their principal axes), binary STL
  // meshes by paths relative to the URDF, no package.xml; its description the unedited starter
  // of `robot-info --describe` (which writes the servo and contact out)
  const std::string robot = std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_cadbot/urdf/walksim_cadbot.yaml";
  const RobotDescription r = loadRobot(robot);
  double worst = 0;
  for (const walker::RobotLink& l : r.model.links()) {
    const Eigen::Matrix3d off = l.inertia - Eigen::Matrix3d(l.inertia.diagonal().asDiagonal());
    ASSERT_GT(off.cwiseAbs().maxCoeff(), 0.01 * l.inertia.diagonal().maxCoeff()) << l.name;  // every link
    worst = std::max(worst, off.cwiseAbs().maxCoeff() / l.inertia.diagonal().maxCoeff());
  }
  EXPECT_GT(worst, 0.25);
  EXPECT_NEAR(r.model.mass(), 33.0, 0.5);
  EXPECT_EQ(r.model.qJoint(0).name, "l_hip_pitch");
  EXPECT_EQ(r.model.qJoint(2).name, "l_hip_yaw");
  for (const auto& [name, j] : walkEveryShippedSession(robot, true)) EXPECT_EQ(j["robot"]["dof"], 18) << name;
}

TEST(Robots, ASmallRobotOfOtherProportionsWithOnlyItsDescriptionWalksEveryShippedSession) {
  // walksim_small: 0.6 m and 5.3 kg (NAO-sized), legs shorter for its size than ours, longer
  // and wider feet, wider hips, a bigger head; its description the unedited starter's feet,
  // soles and half-sitting. The pushes are per kilogram (4.5 N on it). Measured at 1 kHz, its
  // CoP leaves the stance sole on single ticks where the swing foot grazes the ground (up to
  // 9 cm on Fig. 3, between the soles), recorded, not asserted.
  const std::string robot = std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_small.yaml";
  for (const auto& [name, j] : walkEveryShippedSession(robot)) {
    EXPECT_LT(j["robot"]["com_height"].get<double>(), 0.35) << name;  // ours: 0.81 m
    EXPECT_NEAR(j["robot"]["mass"].get<double>(), 5.3, 0.1) << name;
  }
}

// Walks forward at 0.2 m/s until `sideways` s, sideways at vy until `turning` s, then turns at
// 0.3 rad/s until `end` s: no fall (a fatal failure ends it), every landing within 2 cm of its
// plan; `landings` counts them.
// sideways_by: how far the robot's CoM went to the left while it was told to walk sideways.
void walkForwardSidewaysTurning(Simulation& sim, double sideways, double vy, double turning, double end, int& landings,
                                double* sideways_by = nullptr) {
  landings = 0;
  double y0 = 0;
  for (int64_t n = 0; n <= std::llround(end / sim.params().control_dt); ++n) {
    const double t = sim.nextTime();
    if (n == std::llround(sideways / sim.params().control_dt)) y0 = sim.measured().com.y();
    if (sideways_by && n == std::llround(turning / sim.params().control_dt)) *sideways_by = sim.measured().com.y() - y0;
    const walker::VelocityCommand c = t < sideways  ? walker::VelocityCommand{0.2, 0.0, 0.0}
                                      : t < turning ? walker::VelocityCommand{0.0, vy, 0.0}
                                                    : walker::VelocityCommand{0.0, 0.0, 0.3};
    const Tick& tick = sim.step(c);
    ASSERT_FALSE(sim.fallen()) << "tick " << n;
    for (size_t k = sim.walker().footsteps().size() - tick.landed; k < sim.walker().footsteps().size(); ++k) {
      const walker::Footstep& planned = sim.walker().footsteps()[k];
      const Eigen::Vector3d& m = sim.landings()[k];
      EXPECT_LT(std::hypot(m.x() - planned.x, m.y() - planned.y), 0.02) << "step " << k;
      ++landings;
    }
  }
}

// Our humanoid's URDF with every link's inertia turned (each by its own rotation R, the same
// body otherwise), written two ways: as CAD exports it, the tensor R D R' with its products in
// the link frame (products = true), or diagonalised, its principal moments D in an inertial
// frame turned by R (rpy).
std::string turnedInertias(const std::string& urdf, bool products) {
  const std::regex inertial(R"re(<inertial><origin xyz="([^"]*)" rpy="0 0 0"/><mass value="([^"]*)"/><inertia ixx="([^"]*)" ixy="0" ixz="0" iyy="([^"]*)" iyz="0" izz="([^"]*)"/></inertial>)re");
  std::string out;
  size_t last = 0;
  int k = 0;
  for (auto it = std::sregex_iterator(urdf.begin(), urdf.end(), inertial); it != std::sregex_iterator(); ++it, ++k) {
    const std::smatch& mt = *it;
    const Eigen::Vector3d rpy(0.3 + 0.11 * k, -0.4 + 0.07 * k, 0.9 - 0.13 * k);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
    const Eigen::Vector3d D(std::stod(mt[3]), std::stod(mt[4]), std::stod(mt[5]));
    const Eigen::Matrix3d I = products ? Eigen::Matrix3d(R * D.asDiagonal() * R.transpose()) : Eigen::Matrix3d(D.asDiagonal());
    const Eigen::Vector3d frame = products ? Eigen::Vector3d::Zero() : rpy;
    char b[512];
    std::snprintf(b, sizeof b,
                  "<inertial><origin xyz=\"%s\" rpy=\"%.17g %.17g %.17g\"/><mass value=\"%s\"/><inertia ixx=\"%.17g\" "
                  "ixy=\"%.17g\" ixz=\"%.17g\" iyy=\"%.17g\" iyz=\"%.17g\" izz=\"%.17g\"/></inertial>",
                  mt[1].str().c_str(), frame.x(), frame.y(), frame.z(), mt[2].str().c_str(), I(0, 0), I(0, 1), I(0, 2),
                  I(1, 1), I(1, 2), I(2, 2));
    out += urdf.substr(last, static_cast<size_t>(mt.position(0)) - last) + b;
    last = static_cast<size_t>(mt.position(0) + mt.length(0));
  }
  EXPECT_GT(k, 10);  // every link of ours
  return out + urdf.substr(last);
}

TEST(Robots, ProductsOfInertiaWalkTheSameAsTheDiagonalisedUrdf) {
  // ours with its links' inertias turned (turnedInertias), once with products of inertia and
  // once diagonalised: the model reads the same tensors from both (with products, in the link
  // frame), and in physics (each body along its principal axes) the walk forward, sideways and
  // turning is the same: every landing and the CoM at the end within 2 mm (measured: 0.95 and
  // 0.55 mm, the two tensors' 1e-16 differences grown by the contacts over 8 s; the walking
  // acceptance allows 2 cm)
  const std::string src = std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/";
  std::vector<Eigen::Vector3d> landings[2];
  Eigen::Vector3d com[2];
  std::vector<Eigen::Matrix3d> inertia[2];
  for (int w = 0; w < 2; ++w) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("walksim_turned_inertias_" + std::to_string(w));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "walksim_humanoid.urdf") << turnedInertias(walksim_test::slurp(src + "walksim_humanoid.urdf"), w == 0);
    std::filesystem::copy_file(src + "walksim_humanoid.yaml", dir / "walksim_humanoid.yaml",
                               std::filesystem::copy_options::overwrite_existing);
    const RobotDescription r = loadRobot((dir / "walksim_humanoid.yaml").string());
    std::filesystem::remove_all(dir);
    for (const walker::RobotLink& l : r.model.links()) inertia[w].push_back(l.inertia);
    const walker::WalkerParams p = paramsFor(&r);
    Simulation sim(&r, p);
    int n = 0;
    walkForwardSidewaysTurning(sim, 4.0, 0.1, 6.0, 8.0, n);
    if (HasFatalFailure()) return;
    landings[w] = sim.landings();
    com[w] = sim.measured().com;
  }
  for (size_t k = 0; k < inertia[0].size(); ++k) {
    const Eigen::Matrix3d& I = inertia[0][k];
    const Eigen::Matrix3d off = I - Eigen::Matrix3d(I.diagonal().asDiagonal());
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (moments.maxCoeff() - moments.minCoeff() > 0.01 * moments.maxCoeff()) {  // (a cube turned is a cube)
      EXPECT_GT(off.cwiseAbs().maxCoeff(), 0.001 * I.diagonal().maxCoeff()) << k;  // products
    }
    EXPECT_LT((I - inertia[1][k]).norm(), 1e-12 * I.norm()) << k;
  }
  ASSERT_EQ(landings[0].size(), landings[1].size());
  ASSERT_GE(landings[0].size(), 8u);
  double worst = 0;
  for (size_t k = 0; k < landings[0].size(); ++k) worst = std::max(worst, (landings[0][k] - landings[1][k]).head<2>().norm());
  EXPECT_LT(worst, 2e-3);
  EXPECT_LT((com[0] - com[1]).norm(), 2e-3);
  testing::Test::RecordProperty("worst_landing_difference_m", std::to_string(worst));
}

TEST(Simulation, ASmallRobotWalksForwardSidewaysAndTurningWithEitherWalkingDamping) {
  // The 0.6 m robot (assets/robots/walksim_small.*), its legs' damping hard while walking (the
  // default) and soft (`servo: {walking_damping: soft}`). Forward at 0.2 m/s for 8 s,
  // sideways, turning, 4 s each: no fall, every landing within 2 cm of its plan.
  for (const bool soft : {false, true}) {
    SCOPED_TRACE(testing::Message() << "soft " << soft);
    RobotDescription r = loadRobot(std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_small.yaml");
    r.physics.soft_walking_damping = soft;
    const walker::WalkerParams p = paramsFor(&r);
    Simulation sim(&r, p);
    int landings = 0;
    double sideways_by = 0;
    walkForwardSidewaysTurning(sim, 8.0, 0.08, 12.0, 16.0, landings, &sideways_by);
    if (HasFatalFailure()) return;
    EXPECT_GE(landings, 18);
    EXPECT_GT(sideways_by, 0.08);  // it went sideways in its 4 s of it (measured 12.0 cm hard, 14.4 soft)
  }
}

TEST(Simulation, OurHumanoidWithFortyFourJointsWalksForwardSidewaysAndTurning) {
  // tests/assets/humanoid44 (scripts/make_robot.py --many-joints): ours with a two-joint waist
  // and neck, two-joint wrists and three three-joint fingers a hand, the fingers open, 0.3 rad
  // from their limits. Forward 6 s, sideways 3 s, turning 3 s: no
  // fall, every landing within 2 cm of its plan, no QP failure
  const RobotDescription r = loadRobot(std::string(WALKSIM_SOURCE_DIR) + "/tests/assets/humanoid44.yaml");
  ASSERT_EQ(r.model.nq(), 44);
  const walker::WalkerParams p = paramsFor(&r);
  Simulation sim(&r, p);
  int landings = 0;
  walkForwardSidewaysTurning(sim, 6.0, 0.1, 9.0, 12.0, landings);
  if (HasFatalFailure()) return;
  EXPECT_GE(landings, 12);
  EXPECT_EQ(sim.walker().qpFailures(), 0);
}

// The wild sessions of the open-loop property test (tests/wild_sessions.h), the first 40, with
// our humanoid in physics: no fall, no QP failure, the IK on its targets within 1 mm.
void wildInPhysics(const SimulationOptions& o, double duration, double com_feedback_band = -1.0) {
  walker::WalkerParams p = paramsFor(&humanoid());
  if (com_feedback_band >= 0) p.com_feedback_band = com_feedback_band;
  double worst_ik = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const Session s = parseSession(walksim_test::wildSession(seed, duration), "wild.yaml");
    Simulation sim(&humanoid(), p, o);
    SessionPlayer player(s, p.control_dt);
    const int64_t ticks = std::llround(s.duration / p.control_dt);
    for (int64_t n = 0; n <= ticks && !sim.fallen(); ++n) {
      sim.step(player.commandAt(sim.nextTime()));
      worst_ik = std::max(worst_ik, sim.controller()->ikResult().residual);
    }
    EXPECT_FALSE(sim.fallen()) << "fell at " << sim.fallTime() << " s";
    EXPECT_EQ(sim.walker().qpFailures(), 0);
  }
  EXPECT_LT(worst_ik, 0.001);  // measured: 1 um, the IK's tolerance
}

TEST(Simulation, FortyWildSessionsWalkInPhysicsWithoutAFallAndOnTheirIkTargets) { wildInPhysics({}, 12.0); }

// The same, 20 s each, with the loop closed: the controller on the robot's own state estimate
// and the MPC starting each sample from the estimated CoM (--state estimated --com-feedback),
// beyond a 1 cm band (at the default 10 cm no unpushed session ever moves the plan).
TEST(Simulation, FortyWildSessionsOfTwentySecondsWalkWithTheLoopClosedOnTheEstimate) {
  SimulationOptions o;
  o.state = StateSource::Estimated;
  o.control.com_feedback = true;
  wildInPhysics(o, 20.0, 0.01);
}

// Two pushes on the trunk 0.3 s apart while walking 0.2 m/s forward, each way, from three moments
// of the gait, and one forward while walking sideways to the right: no fall, and no translation
// QP relaxed or infeasible after them. Each mode at the largest whole newton-second it takes in
// every case: the truth 15 N s each, its own estimate 14 (a push reaches the estimate late,
// measured through a 20 ms low-pass). At 16 on the truth and 15 on the estimate none of the 13
// falls, but the push to the left from 3.5 s has its translation QP relaxed (by 8 and 4 mm);
// without the CoM feedback 3 and 2 of them fell there.
void twoPushes(StateSource state, double force) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  SimulationOptions o;
  o.state = state;
  int cases = 0;
  const auto pushed = [&](const walker::VelocityCommand& walk, const Eigen::Vector3d& f, double t0, int times) {
    SCOPED_TRACE(testing::Message() << "force " << f.transpose() << " from " << t0 << " s, " << times << " times");
    Simulation sim(&humanoid(), p, o);
    for (int64_t n = 0; n <= 8000 && !sim.fallen(); ++n) {
      for (int k = 0; k < times; ++k)
        if (n == std::llround((t0 + 0.3 * k) / p.control_dt)) sim.push(humanoid().trunk_index, f, 0.1);
      sim.step(n < 6000 ? walk : walker::VelocityCommand{});
    }
    EXPECT_FALSE(sim.fallen()) << "fell at " << sim.fallTime() << " s";
    EXPECT_EQ(sim.walker().qpFailures(), 0);
    for (const auto& e : sim.walker().events())  // the reactions to a push (a later lift-off, an earlier touch-down) may come
      if (e.what.find("QP") != std::string::npos) ADD_FAILURE() << e.t << ": " << e.what;
    ++cases;
  };
  for (const Eigen::Vector3d& f : {Eigen::Vector3d(force, 0, 0), Eigen::Vector3d(-force, 0, 0), Eigen::Vector3d(0, force, 0),
                                  Eigen::Vector3d(0, -force, 0)})
    for (double t0 : {3.1, 3.5, 3.9}) pushed({0.2, 0.0, 0.0}, f, t0, 2);
  pushed({0.0, -0.1, 0.0}, Eigen::Vector3d(force, 0, 0), 3.1, 1);
  EXPECT_EQ(cases, 13);
}

TEST(Simulation, TwoPushesOfFifteenNewtonSecondsApartAreTakenWithoutAFallOrAnInfeasiblePlan) {
  twoPushes(StateSource::Truth, 150);
}

TEST(Simulation, OnItsOwnEstimateTwoPushesOfFourteenNewtonSecondsApartAreTakenWithoutAFall) {
  twoPushes(StateSource::Estimated, 140);
}

// The push map's grid at 18.75 N s (assets/sweeps/push-map.yaml: walking 0.2 m/s forward, a
// 0.1 s push on the trunk at the start, middle or end of footstep 7's single support, 4.4-5.1 s),
// every direction: survived, walking on to 10 s, and no translation QP fails (where no plan can
// catch the push the capturability rows give way first, recorded). One direction a test. At
// 20 N s the push to the right at the start of single support falls 2.7 s later, so the test can
// fail (it survived 20 while Bullet's torsional rows held the soles against any spin).
class PushGrid : public ::testing::TestWithParam<int> {
 protected:
  void survives(StateSource state, double impulse, bool com_feedback) {
    const walker::WalkerParams p = paramsFor(&humanoid());
    const double a = GetParam() * M_PI / 180.0;
    const Eigen::Vector3d f = impulse / 0.1 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    SimulationOptions o;
    o.state = state;
    o.control.com_feedback = com_feedback;
    for (const double t0 : {4.4, 4.7, 5.0}) {
      SCOPED_TRACE(testing::Message() << GetParam() << " deg at " << t0 << " s");
      Simulation sim(&humanoid(), p, o);
      for (int64_t n = 0; n <= 10000 && !sim.fallen(); ++n) {
        if (n == std::llround(t0 / p.control_dt)) sim.push(humanoid().trunk_index, f, 0.1);
        sim.step({0.2, 0.0, 0.0});
      }
      EXPECT_FALSE(sim.fallen()) << "fell at " << sim.fallTime() << " s";
      EXPECT_EQ(sim.walker().qpFailures(), 0);
      for (const auto& e : sim.walker().events())
        EXPECT_EQ(e.what.find("following the previous plan"), std::string::npos) << e.t << ": " << e.what;
    }
  }
};

// The walker planning from its own CoM state (--no-com-feedback): the stabiliser alone catches it.
TEST_P(PushGrid, APushOf18p75NewtonSecondsIsSurvivedAtEveryPhaseWithoutAQpFailure) {
  survives(StateSource::Truth, 18.75, false);
}

// The same on the robot's own state estimate (--state estimated), which has a push late. Before
// its CoM filter on the soles' force sensors it survived 22.5 N s in 3 of the 24 cells of the
// push map (now 21, the truth 21).
TEST_P(PushGrid, OnItsOwnEstimateTooAPushOf18p75NewtonSecondsIsSurvived) { survives(StateSource::Estimated, 18.75, false); }

// The default walker, the measured CoM in its plan (--com-feedback: the earlier touch-down, the
// later lift-off): the push map's weakest cells, 20 N s on either state (270 deg at the start of
// single support, and on the estimate 90 deg in mid-step; at 22.5 they fall).
TEST_P(PushGrid, WithTheMeasuredCoMAPushOf20NewtonSecondsIsSurvivedAtEveryPhase) {
  survives(StateSource::Truth, 20.0, true);
}
TEST_P(PushGrid, WithTheMeasuredCoMOnItsOwnEstimateAPushOf20NewtonSecondsIsSurvived) {
  survives(StateSource::Estimated, 20.0, true);
}

INSTANTIATE_TEST_SUITE_P(EveryDirection, PushGrid, ::testing::Values(0, 45, 90, 135, 180, 225, 270, 315));

// On the truth with --com-feedback.
SimulationOptions truthWithComFeedback() {
  SimulationOptions o;
  o.state = StateSource::Truth;
  o.control.com_feedback = true;
  return o;
}
// Walks 0.2 m/s forward until 10 s or a fall, pushed on the trunk by force for 0.1 s at 4.4 s (the
// start of footstep 7's single support); each_tick(n) after every tick n.
void walkPushedAtFootstep7(Simulation& sim, const RobotDescription& r, const Eigen::Vector3d& force,
                           const std::function<void(int64_t)>& each_tick = {}) {
  for (int64_t n = 0; n <= 10000 && !sim.fallen(); ++n) {
    if (n == 4400) sim.push(r.trunk_index, force, 0.1);
    sim.step({0.2, 0.0, 0.0});
    if (each_tick) each_tick(n);
  }
}

// The push map's weakest cell with --com-feedback before the later lift-off: 20 N s to the right
// at the start of footstep 7's single support, the robot on its right foot, on the truth. The push
// tips it over its right sole's outer edge; with late_liftoff the right foot stays down at the
// step's end, the double support held, and it walks on to 10 s with no QP failure; without it
// the plan lifts the foot under the CoM and the robot falls.
TEST(Simulation, WithTheMeasuredCoMAPushTowardTheStanceSideIsCaughtByALaterLiftOff) {
  for (const bool late : {true, false}) {
    SCOPED_TRACE(late ? "late_liftoff" : "late_liftoff: false");
    walker::WalkerParams p = paramsFor(&humanoid());
    p.late_liftoff = late;
    Simulation sim(&humanoid(), p, truthWithComFeedback());
    walkPushedAtFootstep7(sim, humanoid(), Eigen::Vector3d(0.0, -200.0, 0.0));
    bool said = false;
    for (const auto& e : sim.walker().events()) said = said || e.what.find("late lift-off") != std::string::npos;
    EXPECT_EQ(said, late);
    EXPECT_EQ(sim.fallen(), !late) << "fell at " << sim.fallTime() << " s";
    if (late) {
      EXPECT_EQ(sim.walker().qpFailures(), 0);
    }
  }
}

// The vertical strategy (walker/control/dcm_stabilizer.h, stabilizer: {max_lift: 0.04}, off by
// default): 25 N s forward at the start of footstep 7's single support, on the truth with
// --com-feedback. The stabiliser raises the CoM target against the DCM error, by up to 4 cm, and
// the robot walks on to 10 s with no QP failure; without the rise it falls. Before the push the
// target keeps the plan's height. The trace's ik_com_dz (the tick record's ik_com_offset) is that
// rise.
TEST(Simulation, WithTheMeasuredCoMAForwardPushIsCaughtByRaisingTheCoM) {
  for (const bool lift : {true, false}) {
    SCOPED_TRACE(lift ? "max_lift 0.04" : "max_lift 0");
    RobotDescription r = humanoid();
    ASSERT_EQ(r.stabilizer.max_lift, 0.0);
    if (lift) r.stabilizer.max_lift = 0.04;
    const walker::WalkerParams p = paramsFor(&r);
    Simulation sim(&r, p, truthWithComFeedback());
    double before = 0, most = 0, traced = 0;
    FrameState f;
    walkPushedAtFootstep7(sim, r, Eigen::Vector3d(250.0, 0.0, 0.0), [&](int64_t n) {
      const double rise = sim.controller()->comLift();
      fillRecord(sim, f);
      traced = std::max(traced, std::abs(f.ik_com_offset.z() - rise));
      if (n < 4400) before = std::max(before, std::abs(rise));
      else most = std::max(most, rise);
    });
    EXPECT_EQ(sim.fallen(), !lift) << "fell at " << sim.fallTime() << " s";
    EXPECT_EQ(before, 0.0);
    EXPECT_LT(traced, 1e-12);
    if (lift) {
      EXPECT_EQ(sim.walker().qpFailures(), 0);
      EXPECT_GT(most, 0.01);
      EXPECT_LE(most, 0.04);
    } else {
      EXPECT_EQ(most, 0.0);
    }
  }
}

// Every combination of saturated commands -- vx, vy and wz each at -max, 0 or +max, far beyond
// the walker's limits (ReferenceLimits::saturate) -- held for 8 s, for every shipped robot in
// physics: no fall, and the IK reaching its targets (full backward turning at full rate once
// stretched the trailing knee to its limit at lift-off: the IK missed by 68 mm and it fell).
class EverySaturatedCommand : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySaturatedCommand, WalksWithoutAFall) {
  RunOptions o;  // the robot and the walker's parameters as `walksim run --robot` reads them
  o.robot_path = std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/" + GetParam();
  const WalkerSetup setup = readWalkerSetup(o);
  const RobotDescription& r = *setup.robot;
  const walker::WalkerParams& p = setup.params;
  int combos = 0;
  for (int vx = -1; vx <= 1; ++vx)
    for (int vy = -1; vy <= 1; ++vy)
      for (int wz = -1; wz <= 1; ++wz) {
        if (vx == 0 && vy == 0 && wz == 0) continue;
        SCOPED_TRACE(testing::Message() << "vx " << vx << " vy " << vy << " wz " << wz << " times its limit, or more");
        Simulation sim(&r, p);
        double worst_ik = 0;
        for (int64_t n = 0; n <= 8000 && !sim.fallen(); ++n) {
          sim.step({2.0 * vx, 2.0 * vy, 3.0 * wz});
          if (sim.controller()) worst_ik = std::max(worst_ik, sim.controller()->ikResult().residual);
        }
        EXPECT_FALSE(sim.fallen()) << "fell at " << sim.fallTime() << " s";
        EXPECT_EQ(sim.walker().qpFailures(), 0);
        EXPECT_LT(worst_ik, 0.005) << "IK residual";
        EXPECT_GT(sim.walker().footsteps().size(), 10u) << "it walked";
        ++combos;
      }
  EXPECT_EQ(combos, 26);
}

INSTANTIATE_TEST_SUITE_P(ShippedRobots, EverySaturatedCommand,
                         ::testing::Values("walksim_humanoid.yaml", "walksim_meshbot/walksim_meshbot.yaml",
                                           "walksim_small.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string n = i.param.substr(i.param.rfind('/') + 1);
                           n = n.substr(0, n.find('.'));
                           return n;
                         });

// The height of leg f's hip above its sole in half-sitting, and how far it reaches from there.
walker::RobotData halfSitting(const RobotDescription& r) {
  walker::RobotData d(r.model);
  walker::forwardKinematics(r.model, r.half_sitting_base, r.half_sitting, d);
  return d;
}
double hipHeight(const RobotDescription& r, int f) { return walksim::hipHeight(r, halfSitting(r), f); }
double legReach(const RobotDescription& r, int f) { return walksim::legReach(r, halfSitting(r), f); }

TEST(RobotDescription, TheFootPlacementPolygonFollowsTheLegsAndTheHips) {
  const walker::WalkerParams defaults;
  // ours: the polygon drawn for its legs, kOurHipHeight above its soles, reaching kOurLegReach
  for (int f = 0; f < 2; ++f) {
    EXPECT_DOUBLE_EQ(hipHeight(humanoid(), f), kOurHipHeight);
    EXPECT_DOUBLE_EQ(legReach(humanoid(), f), kOurLegReach);
    // the identity: the leg's length (from the hip yaw joint to the sole with every joint at
    // zero: 0.06 to the hip roll, thigh and shank 0.34 each, 0.105 from the ankle down) is the
    // hypotenuse of the hip's height and the reach
    EXPECT_NEAR(std::hypot(kOurHipHeight, kOurLegReach), 0.06 + 0.34 + 0.34 + 0.105, 1e-12);
  }
  const walker::WalkerParams ours = paramsFor(&humanoid());
  EXPECT_EQ(ours.placement_x, defaults.placement_x);
  EXPECT_EQ(ours.placement_y, defaults.placement_y);
  // a smaller biped (hips 0.52 m up, feet 0.14 m apart): the polygon scaled by its legs'
  // reach, then moved out to its hips' width, so that no step lands nearer than it stands
  const RobotDescription mini = loadRobot(std::string(WALKSIM_SOURCE_DIR) + "/tests/assets/mini_biped.yaml");
  const walker::WalkerParams p = paramsFor(&mini);
  const double k = legReach(mini, 0) / kOurLegReach;
  EXPECT_LT(k, 0.9);
  EXPECT_LT((p.placement_x - k * defaults.placement_x).norm(), 1e-12);
  const double shift = p.feet_distance - k * -defaults.placement_y.maxCoeff();
  EXPECT_GT(shift, 0.0);
  EXPECT_LT((p.placement_y.array() - (k * defaults.placement_y.array() - shift)).matrix().norm(), 1e-12);
  EXPECT_NEAR(-p.placement_y.maxCoeff(), p.feet_distance, 1e-12);
  // the same legs straighter in half-sitting reach less, and get a smaller polygon: our
  // humanoid with its knees bent 0.6 rad instead of 0.9 (its hips 3.9 cm higher: 0.67 of the reach)
  const auto q = [](const RobotDescription& r, const char* joint) { return r.model.joints()[r.model.jointIndex(joint)].q; };
  RobotDescription straighter = humanoid();
  for (const char* j : {"l_knee", "r_knee"}) straighter.half_sitting[q(straighter, j)] = 0.6;
  for (const char* j : {"l_hip_pitch", "r_hip_pitch", "l_ankle_pitch", "r_ankle_pitch"})
    straighter.half_sitting[q(straighter, j)] = -0.3;
  EXPECT_GT(hipHeight(straighter, 0), kOurHipHeight + 0.03);
  const walker::WalkerParams ps = paramsFor(&straighter);
  EXPECT_LT(ps.placement_x.maxCoeff(), 0.75 * defaults.placement_x.maxCoeff());
  EXPECT_NEAR(ps.placement_x.maxCoeff(), legReach(straighter, 0) / kOurLegReach * defaults.placement_x.maxCoeff(), 1e-12);
  // legs straight in half-sitting reach nowhere: the robot description's fault, named
  RobotDescription straight = humanoid();
  for (const char* j : {"l_knee", "r_knee", "l_hip_pitch", "r_hip_pitch", "l_ankle_pitch", "r_ankle_pitch"})
    straight.half_sitting[q(straight, j)] = 0.0;
  walker::WalkerParams any;
  try {
    adaptToRobot(straight, any, {});
    ADD_FAILURE() << "straight legs accepted";
  } catch (const walker::RobotModelError& e) {
    EXPECT_NE(std::string(e.what()).find("half_sitting leaves the legs no reach"), std::string::npos) << e.what();
  }
  // set by a config or the robot description's walker: section, it is taken as given
  walker::WalkerParams given;
  given.placement_x *= 0.5;
  adaptToRobot(mini, given, {"placement_x", "placement_y"});
  EXPECT_EQ(given.placement_x, 0.5 * defaults.placement_x);
  EXPECT_EQ(given.placement_y, defaults.placement_y);
}

TEST(Simulation, APushActsFromItsTickAndAFallIsFlaggedOnce) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  SimulationOptions hold;
  hold.drive_robot = false;
  Simulation pushed(&humanoid(), p, hold), still(&humanoid(), p, hold);
  EXPECT_FALSE(pushed.drivesRobot());
  int fell = 0;
  int64_t fall_tick = -1;
  for (int64_t n = 0; n <= 3000; ++n) {
    if (n == 200) pushed.push(humanoid().trunk_index, Eigen::Vector3d(600, 0, 0), 0.3);
    const Tick& a = pushed.step({});
    still.step({});
    if (n < 200) {  // a push given before tick n acts from that tick's step on
      EXPECT_EQ(pushed.measured().com, still.measured().com) << n;
    } else if (n == 200) {
      EXPECT_GT(pushed.measured().com.x(), still.measured().com.x());
    }
    if (a.fell) {
      ++fell;
      fall_tick = n;
    }
  }
  EXPECT_FALSE(still.fallen());
  ASSERT_EQ(fell, 1);  // flagged on one tick, and fallen() from then on
  EXPECT_TRUE(pushed.fallen());
  EXPECT_DOUBLE_EQ(pushed.fallTime(), fall_tick * p.control_dt);
  EXPECT_GT(fall_tick, 200);
}

TEST(Simulation, APushGivesTheImpulseAskedForEvenWhenItIsNotAWholeNumberOfTicks) {
  // force x duration, as asked: a push shorter than a tick acts on one tick scaled (it was
  // dropped), and one of 1.5 ticks is the force for a tick and half of it for the next (it was
  // two whole ticks). Each is the same, to rounding, as the same impulse given in whole ticks.
  const walker::WalkerParams p = paramsFor(&humanoid());
  const int trunk = humanoid().trunk_index;
  const Eigen::Vector3d f(300, 0, 0);
  const auto trunkAfter = [&](const std::function<void(Simulation&, int64_t)>& pushes) {
    Simulation sim(&humanoid(), p);
    for (int64_t n = 0; n <= 400; ++n) {
      pushes(sim, n);
      sim.step({});
    }
    return sim.measured().com;
  };
  const Eigen::Vector3d none = trunkAfter([](Simulation&, int64_t) {});
  const Eigen::Vector3d short_push = trunkAfter([&](Simulation& s, int64_t n) { if (n == 100) s.push(trunk, f, 0.0004); });
  const Eigen::Vector3d scaled = trunkAfter([&](Simulation& s, int64_t n) { if (n == 100) s.push(trunk, 0.4 * f, 0.001); });
  EXPECT_GT((short_push - none).norm(), 1e-6);
  EXPECT_LT((short_push - scaled).norm(), 1e-9);
  const Eigen::Vector3d tick_and_half = trunkAfter([&](Simulation& s, int64_t n) { if (n == 100) s.push(trunk, f, 0.0015); });
  const Eigen::Vector3d split = trunkAfter([&](Simulation& s, int64_t n) {
    if (n == 100) s.push(trunk, f, 0.001);
    if (n == 101) s.push(trunk, 0.5 * f, 0.001);
  });
  const Eigen::Vector3d two = trunkAfter([&](Simulation& s, int64_t n) { if (n == 100) s.push(trunk, f, 0.002); });
  EXPECT_LT((tick_and_half - split).norm(), 1e-9);
  EXPECT_GT((tick_and_half - two).norm(), 1e-6);
}

TEST(Simulation, TwoRunsAreTheSameBitForBit) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  Simulation a(&humanoid(), p), b(&humanoid(), p);
  for (int64_t n = 0; n <= 1500; ++n) {
    a.step(command(a.nextTime()));
    b.step(command(b.nextTime()));
  }
  EXPECT_EQ(a.robot()->humanoid().q(), b.robot()->humanoid().q());
  EXPECT_EQ(a.measured().com, b.measured().com);
  EXPECT_EQ(a.reference().com, b.reference().com);
}

}  // namespace
}  // namespace walksim

namespace walksim {
namespace {

TEST(Simulation, ANonFiniteStateIsFlaggedOnceAndTheFallTestTakesNaNForAFall) {
  const walker::WalkerParams p = paramsFor(&humanoid());
  SimulationOptions hold;
  hold.drive_robot = false;
  Simulation sim(&humanoid(), p, hold);
  int flagged = 0;
  for (int n = 0; n < 50; ++n) {
    if (n == 10) sim.push(humanoid().trunk_index, Eigen::Vector3d(std::nan(""), 0, 0), 0.1);
    const Tick& t = sim.step({});
    flagged += t.diverged;
    if (n < 10) {
      EXPECT_FALSE(sim.diverged()) << n;
    }
  }
  EXPECT_EQ(flagged, 1);
  EXPECT_TRUE(sim.diverged());
  EXPECT_NEAR(sim.divergeTime(), 0.010, 1e-12);
  EXPECT_TRUE(sim.robot()->fallen());  // a NaN pose is no standing robot
}

}  // namespace
}  // namespace walksim
