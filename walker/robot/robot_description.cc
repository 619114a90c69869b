#include "walker/robot/robot_description.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace walksim {
namespace {

constexpr double kHipYawMargin = 0.03;  // [rad] kept from the hip yaw limits, for the IK

// The limits of the vertical-axis joint nearest the trunk on foot f's chain (the hip yaw), as a
// yaw of the foot about the world's z; false if there is none. Its axis is judged with every
// joint at zero (standing straight), where a hip yaw placed after the hip pitch is vertical too
// -- in half-sitting that one tilts with the pitch.
bool hipYawRange(const RobotDescription& robot, int f, double& lo, double& hi) {
  walker::RobotData d(robot.model);
  walker::forwardKinematics(robot.model, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(robot.model.nq()), d);
  bool found = false;
  for (int l = robot.feet[f].link_index; robot.model.parentLink(l) >= 0; l = robot.model.parentLink(l)) {
    const int ji = robot.model.links()[l].parent_joint;
    const walker::RobotJoint& j = robot.model.joints()[ji];
    const double az = d.axis[ji].z();
    if (j.q >= 0 && j.type == walker::RobotJoint::Type::Revolute && std::abs(az) > 0.9) {
      lo = az > 0 ? j.lower : -j.upper;
      hi = az > 0 ? j.upper : -j.lower;
      found = true;
    }
  }
  return found;
}

// The link below leg f's first joint from the base (the hip), -1 when the leg has no joint.
int hipLink(const RobotDescription& robot, int f) {
  int hip = -1;
  for (int l = robot.feet[f].link_index; robot.model.parentLink(l) >= 0; l = robot.model.parentLink(l))
    if (robot.model.joints()[robot.model.links()[l].parent_joint].q >= 0) hip = l;
  return hip;
}
// The sole's centre in the world, in the kinematics d.
Eigen::Vector3d soleIn(const RobotDescription& robot, const walker::RobotData& d, int f) {
  return d.pose[robot.feet[f].link_index] * robot.feet[f].center;
}
}  // namespace

double hipHeight(const RobotDescription& robot, const walker::RobotData& d, int f) {
  const int hip = hipLink(robot, f);
  return hip < 0 ? 0.0 : d.pose[hip].translation().z() - soleIn(robot, d, f).z();
}

double legReach(const RobotDescription& robot, const walker::RobotData& d, int f) {
  const double h = hipHeight(robot, d, f);
  if (h <= 0) return 0.0;
  // the leg's length: from its hip to its sole with every joint at zero (the leg straight)
  walker::RobotData z(robot.model);
  walker::forwardKinematics(robot.model, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(robot.model.nq()), z);
  const double length = (z.pose[hipLink(robot, f)].translation() - soleIn(robot, z, f)).norm();
  return std::sqrt(std::max(length * length - h * h, 0.0));
}

physics::PhysicsParams physicsFor(double mass) {
  const double s = mass / 58.65;
  physics::PhysicsParams p;
  p.kp_leg = 15000 * s;
  p.kd_leg = 60 * s;
  p.kp_other = 300 * s;
  p.kd_other = 6 * s;
  p.motor_damping = 0.2;
  p.friction = 1.0;
  p.contact_stiffness = 2.0e6 * s;  // the same sinking (about 0.1 mm standing) whatever the mass
  p.contact_damping = 2.0e4 * s;
  p.spinning_friction = 0.03;  // a sole's rubber patch of 4.5 cm: (2/3) mu a (physics_params.h)
  return p;
}

walker::StartPose startPose(const RobotDescription& robot) {
  walker::RobotData d(robot.model);
  walker::forwardKinematics(robot.model, robot.half_sitting_base, robot.half_sitting, d);
  walker::StartPose s;
  s.com = walker::centerOfMass(robot.model, d).head<2>();
  for (int f = 0; f < 2; ++f) {
    const Eigen::Isometry3d T = robot.sole(f, d).pose;
    s.feet[f] = {T.translation().x(), T.translation().y(), yawOf(T.linear())};
  }
  return s;
}

namespace {
// The parameters adaptToRobot derived, validated: one out of range is the robot's fault (its
// posture, soles or hips), so the error names the robot file and what the value came from.
void blameTheRobot(const RobotDescription& robot, const walker::WalkerParams& p, const std::set<std::string>& set_by_config) {
  try {
    walker::validate(p);
  } catch (const walker::ParamError& e) {
    const std::string what = e.what();
    const auto field = [&](const char* name) { return e.field == name && !set_by_config.count(name); };
    char buf[256];
    std::string why;
    if (field("com_height")) {
      std::snprintf(buf, sizeof buf, "the CoM of its half-sitting posture is %.3f m above the soles", p.com_height);
      why = buf;
    } else if (field("feet_distance")) {
      std::snprintf(buf, sizeof buf, "its soles stand %.3f m apart in half-sitting", p.feet_distance);
      why = buf;
    } else if (field("foot_length") || field("foot_width") ||
               (field("cop_margin") && !(set_by_config.count("foot_length") && set_by_config.count("foot_width")))) {
      std::snprintf(buf, sizeof buf, "its soles (feet.*.sole_length x sole_width: %.3f x %.3f m) leave no room for the CoP "
                    "inside cop_margin %.3f m of their edges", p.foot_length, p.foot_width, p.cop_margin);
      why = buf;
    } else if (field("foot_trunk_angle_in") || field("foot_trunk_angle_out")) {
      why = "its hip yaw joints' limits leave the feet no turn";
    } else {
      throw;
    }
    throw walker::RobotModelError(robot.path, 0, std::string("this robot does not suit the walker: ") + why + " (" + what + ")");
  }
}
}  // namespace

std::vector<std::string> adaptToRobot(const RobotDescription& robot, walker::WalkerParams& p,
                                      const std::set<std::string>& set_by_config) {
  std::vector<std::string> warnings;
  char buf[512];
  walker::RobotData d(robot.model);
  walker::forwardKinematics(robot.model, robot.half_sitting_base, robot.half_sitting, d);
  const walker::StartPose s = startPose(robot);
  if (!set_by_config.count("com_height")) p.com_height = walker::centerOfMass(robot.model, d).z();
  if (!set_by_config.count("feet_distance"))
    p.feet_distance = std::hypot(s.feet[0].x - s.feet[1].x, s.feet[0].y - s.feet[1].y);
  if (!set_by_config.count("foot_length")) p.foot_length = std::min(robot.feet[0].length, robot.feet[1].length);
  if (!set_by_config.count("foot_width")) p.foot_width = std::min(robot.feet[0].width, robot.feet[1].width);
  // the CoP's security margin: the default where the soles leave room for it, else a quarter of
  // their smaller side (a narrow sole keeps half of its width for the CoP)
  const double side = std::min(p.foot_length, p.foot_width);
  if (!set_by_config.count("cop_margin") && !(2 * p.cop_margin < side)) {
    std::snprintf(buf, sizeof buf,
                  "%s: cop_margin %.3f m leaves no room for the CoP in soles %.3f m across: %.3f m used (a quarter of "
                  "it); set walker: {cop_margin: ...} in the robot description to choose",
                  robot.path.c_str(), p.cop_margin, side, side / 4);
    warnings.push_back(buf);
    p.cop_margin = side / 4;
  }
  // the foot-placement polygon (Fig. 1): the default is our humanoid's, whose legs reach
  // kOurLegReach from under its hips at their half-sitting height; a robot's is that scaled by its
  // own legs' reach (a straighter knee leaves less of it), moved out where its hips are wider
  // apart than the scaled inner edge
  if (!set_by_config.count("placement_x") && !set_by_config.count("placement_y")) {
    const double reach = std::min(legReach(robot, d, 0), legReach(robot, d, 1));
    const double h = std::min(hipHeight(robot, d, 0), hipHeight(robot, d, 1));
    if (h > 0 && reach < 0.1 * h)
      throw walker::RobotModelError(robot.path, 0, std::string("half_sitting leaves the legs no reach (the hips ") +
                                    std::to_string(h) + " m above the soles, " + std::to_string(reach) +
                                    " m reach): bend the knees in postures.half_sitting");
    if (h > 0) {
      const double k = reach / kOurLegReach;
      p.placement_x *= k;
      p.placement_y *= k;
      const double inner = -p.placement_y.maxCoeff();  // the nearest the swing foot lands sideways
      if (p.feet_distance > inner) p.placement_y.array() -= p.feet_distance - inner;
    } else {
      std::snprintf(buf, sizeof buf,
                    "%s: no joint between the base and a foot: the foot-placement polygon keeps its default (our "
                    "humanoid's); set walker: {placement_x: [...], placement_y: [...]} in the robot description",
                    robot.path.c_str());
      warnings.push_back(buf);
    }
  }
  // (31): a foot turns from the trunk no further than its hip's yaw joint allows, less a margin
  // for the IK (beyond it the sole's yaw target is out of reach and the swing leg jerks)
  double in = p.foot_trunk_angle_in, out = p.foot_trunk_angle_out;
  for (int f = 0; f < 2; ++f) {
    double lo, hi;  // the yaw the hip allows the foot, about the world's z
    if (!hipYawRange(robot, f, lo, hi)) {
      std::snprintf(buf, sizeof buf,
                    "%s: no vertical-axis joint on the %s leg (its hip yaw): the feet's turn from the trunk, eq. (31), "
                    "keeps the defaults foot_trunk_angle_in %.3f and foot_trunk_angle_out %.3f rad",
                    robot.path.c_str(), f == 0 ? "left" : "right", p.foot_trunk_angle_in, p.foot_trunk_angle_out);
      warnings.push_back(buf);
      continue;
    }
    const double inward = f == 0 ? -lo : hi, outward = f == 0 ? hi : -lo;  // left turns in to -yaw
    in = std::min(in, inward - kHipYawMargin);
    out = std::min(out, outward - kHipYawMargin);
  }
  if (!set_by_config.count("foot_trunk_angle_in")) p.foot_trunk_angle_in = in;
  if (!set_by_config.count("foot_trunk_angle_out")) p.foot_trunk_angle_out = out;
  blameTheRobot(robot, p, set_by_config);
  return warnings;
}

nlohmann::json describe(const RobotDescription& robot, double com_height) {
  nlohmann::json joints = nlohmann::json::array();
  for (int k = 0; k < robot.model.nq(); ++k) {
    const auto& jt = robot.model.qJoint(k);
    joints.push_back({{"name", jt.name}, {"lower", jt.lower}, {"upper", jt.upper}, {"effort", jt.effort},
                      {"velocity", jt.velocity}, {"half_sitting", robot.half_sitting[k]}});
  }
  nlohmann::json collides = nlohmann::json::object(), mimic = nlohmann::json::array();
  for (size_t l = 0; l < robot.physics.shapes.size(); ++l)
    if (!robot.physics.shapes[l].empty()) collides[robot.model.links()[l].name] = walker::describe(robot.physics.shapes[l]);
  for (const auto& j : robot.model.joints())
    if (!j.mimic_of.empty()) mimic.push_back({{"name", j.name}, {"mimics", j.mimic_of}, {"held_at", j.mimic_offset}});
  return {{"name", robot.model.name()}, {"description", robot.path}, {"urdf", robot.urdf_path},
          {"mass", robot.model.mass()}, {"dof", robot.model.nq()}, {"com_height", com_height},
          {"trunk", robot.trunk}, {"feet", {robot.feet[0].link, robot.feet[1].link}}, {"joints", joints},
          {"collides_as", collides}, {"mimic_joints", mimic}};
}

}  // namespace walksim
