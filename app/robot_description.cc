#include "app/robot_description.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace walksim {
namespace {

std::string at(const std::string& path, const YAML::Node& n) {
  return path + ":" + std::to_string(n.Mark().line + 1) + ": ";
}

double num(const std::string& path, const YAML::Node& n, const std::string& what) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw walker::RobotModelError(at(path, n) + what + ": expected a number");
  }
}

// One entry of a section of named numbers: `section.key` sets *dst, which must be finite and
// >= 0; `others` names the section's other keys (may be empty), for the error on an unknown one.
using NamedNumbers = std::vector<std::pair<const char*, double*>>;
void readNumber(const std::string& path, const std::string& section, const YAML::Node& key, const YAML::Node& value,
                const NamedNumbers& fields, const char* others) {
  const std::string k = key.as<std::string>();
  std::string expected;
  for (const auto& [name, dst] : fields) {
    if (k == name) {
      *dst = num(path, value, section + "." + k);
      if (!(*dst >= 0) || !std::isfinite(*dst))
        throw walker::RobotModelError(at(path, value) + section + "." + k + ": expected a finite number >= 0");
      return;
    }
    expected += (expected.empty() ? "" : ", ") + std::string(name);
  }
  if (*others) expected += std::string(", ") + others;
  throw walker::RobotModelError(at(path, key) + section + ": unknown key '" + k + "' (expected " + expected + ")");
}

}  // namespace

std::string defaultRobotPath() { return std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_humanoid.yaml"; }

RobotDescription loadRobot(const std::string& given) {
  namespace fs = std::filesystem;
  fs::path path = given;
  if (path.extension() == ".urdf") path.replace_extension(".yaml");
  if (!fs::exists(path))
    throw walker::RobotModelError(path.string() + ": no robot description (expected a YAML file naming the feet and trunk)");
  const std::string p = path.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(p);
  } catch (const YAML::ParserException& e) {
    throw walker::RobotModelError(p + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw walker::RobotModelError(p + ":1: expected a mapping with urdf, trunk, feet, postures");
  static const std::vector<std::string> kSections = {"urdf",    "trunk", "camera",  "feet",
                                                     "postures", "servo", "contact", "stabilizer"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(kSections.begin(), kSections.end(), k) != kSections.end()) continue;
    std::string expected;
    for (const auto& s : kSections) expected += (expected.empty() ? "" : ", ") + s;
    throw walker::RobotModelError(at(p, kv.first) + "unknown key '" + k + "' (expected " + expected + ")");
  }
  for (const char* k : {"urdf", "trunk", "feet"})
    if (!root[k]) throw walker::RobotModelError(p + ":1: missing '" + std::string(k) + "'");
  RobotDescription r;
  r.path = p;
  r.urdf_path = (path.parent_path() / root["urdf"].as<std::string>()).string();
  r.model = walker::RobotModel::fromUrdfFile(r.urdf_path);
  const auto& m = r.model;
  r.trunk = root["trunk"].as<std::string>();
  r.trunk_index = m.linkIndex(r.trunk);
  if (r.trunk_index < 0) throw walker::RobotModelError(at(p, root["trunk"]) + "trunk: no link '" + r.trunk + "' in " + r.urdf_path);
  if (root["camera"]) {
    r.camera = root["camera"].as<std::string>();
    if (m.linkIndex(r.camera) < 0)
      throw walker::RobotModelError(at(p, root["camera"]) + "camera: no link '" + r.camera + "' in " + r.urdf_path);
  }
  const YAML::Node feet = root["feet"];
  for (int f = 0; f < 2; ++f) {
    const char* side = f == 0 ? "left" : "right";
    const YAML::Node n = feet[side];
    if (!n) throw walker::RobotModelError(at(p, feet) + "feet: missing '" + side + "'");
    SoleDescription& s = r.feet[f];
    if (!n["link"]) throw walker::RobotModelError(at(p, n) + "feet." + side + ": missing 'link'");
    s.link = n["link"].as<std::string>();
    s.link_index = m.linkIndex(s.link);
    if (s.link_index < 0)
      throw walker::RobotModelError(at(p, n["link"]) + "feet." + side + ".link: no link '" + s.link + "' in " + r.urdf_path);
    if (!n["sole_length"] || !n["sole_width"])
      throw walker::RobotModelError(at(p, n) + "feet." + side + ": expected sole_length and sole_width");
    s.length = num(p, n["sole_length"], "sole_length");
    s.width = num(p, n["sole_width"], "sole_width");
    if (!(s.length > 0 && s.width > 0))
      throw walker::RobotModelError(at(p, n) + "feet." + side + ": sole dimensions must be positive");
    if (const YAML::Node c = n["sole_center"]) {
      if (!c.IsSequence() || c.size() != 3)
        throw walker::RobotModelError(at(p, c) + "sole_center: expected [x, y, z] in the foot frame");
      for (int k = 0; k < 3; ++k) s.center[k] = num(p, c[k], "sole_center");
    }
  }
  if (const YAML::Node s = root["servo"]) {
    if (!s.IsMap()) throw walker::RobotModelError(at(p, s) + "servo: expected a map of gains");
    for (const auto& kv : s) {
      const std::string k = kv.first.as<std::string>();
      if (k == "joints") {  // per-joint gains: {name: [kp, kd]}
        for (const auto& jv : kv.second) {
          const std::string jn = jv.first.as<std::string>();
          const int ji = r.model.jointIndex(jn);
          if (ji < 0 || r.model.joints()[ji].q < 0)
            throw walker::RobotModelError(at(p, jv.first) + "servo.joints: no actuated joint '" + jn + "'");
          if (!jv.second.IsSequence() || jv.second.size() != 2)
            throw walker::RobotModelError(at(p, jv.second) + "servo.joints." + jn + ": expected [kp, kd]");
          const double kp = num(p, jv.second[0], "kp"), kd = num(p, jv.second[1], "kd");
          if (!(kp >= 0 && kd >= 0))
            throw walker::RobotModelError(at(p, jv.second) + "servo.joints." + jn + ": expected gains >= 0");
          r.physics.joint_gains.push_back({r.model.joints()[ji].q, kp, kd});
        }
        continue;
      }
      auto& sv = r.physics;
      readNumber(p, "servo", kv.first, kv.second,
                 {{"kp_leg", &sv.kp_leg}, {"kd_leg", &sv.kd_leg}, {"kp_other", &sv.kp_other},
                  {"kd_other", &sv.kd_other}, {"motor_damping", &sv.motor_damping}},
                 "joints");
    }
  }
  if (const YAML::Node s = root["contact"]) {
    if (!s.IsMap()) throw walker::RobotModelError(at(p, s) + "contact: expected a map of numbers");
    auto& c = r.physics;
    for (const auto& kv : s)
      readNumber(p, "contact", kv.first, kv.second,
                 {{"friction", &c.friction}, {"stiffness", &c.contact_stiffness}, {"damping", &c.contact_damping},
                  {"spinning_friction", &c.spinning_friction}},
                 "");
  }
  if (const YAML::Node s = root["stabilizer"]) {
    if (!s.IsMap()) throw walker::RobotModelError(at(p, s) + "stabilizer: expected a map of gains");
    for (const auto& kv : s) {
      const std::string k = kv.first.as<std::string>();
      if (k == "enabled") {
        try {
          r.stabilizer.enabled = kv.second.as<bool>();
        } catch (const YAML::Exception&) {
          throw walker::RobotModelError(at(p, kv.second) + "stabilizer.enabled: expected true or false");
        }
        continue;
      }
      auto& st = r.stabilizer;
      readNumber(p, "stabilizer", kv.first, kv.second,
                 {{"dcm_gain", &st.gain}, {"velocity_filter", &st.velocity_filter}, {"max_offset", &st.max_offset}},
                 "enabled");
    }
  }
  r.half_sitting = Eigen::VectorXd::Zero(m.nq());
  if (const YAML::Node hs = root["postures"]["half_sitting"]) {
    for (const auto& kv : hs) {
      const std::string j = kv.first.as<std::string>();
      const int ji = m.jointIndex(j);
      if (ji < 0 || m.joints()[ji].q < 0)
        throw walker::RobotModelError(at(p, kv.first) + "half_sitting: no actuated joint '" + j + "' in " + r.urdf_path);
      const double v = num(p, kv.second, j);
      const auto& jt = m.joints()[ji];
      if (v < jt.lower || v > jt.upper)
        throw walker::RobotModelError(at(p, kv.second) + "half_sitting: " + j + " = " + std::to_string(v) +
                                      " is outside its limits [" + std::to_string(jt.lower) + ", " +
                                      std::to_string(jt.upper) + "]");
      r.half_sitting[jt.q] = v;
    }
  }
  // the base pose that puts both soles on the ground, centred on the origin
  walker::RobotData d(m);
  walker::forwardKinematics(m, Eigen::Isometry3d::Identity(), r.half_sitting, d);
  r.half_sitting_base.translation() = -0.5 * (r.sole(0, d).pose.translation() + r.sole(1, d).pose.translation());
  return r;
}

}  // namespace walksim
