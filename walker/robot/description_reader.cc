#include "walker/robot/description_reader.h"

#include "walker/robot/params_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace walksim {
namespace {

// Bad input at node n of the file: its file and line kept (walker::InputError).
[[noreturn]] void failAt(const std::string& path, const YAML::Node& n, const std::string& what) {
  throw walker::RobotModelError(path, n.Mark().line + 1, what);
}

// A number of the description: finite (no .nan or .inf is a robot's).
double num(const std::string& path, const YAML::Node& n, const std::string& what) {
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    failAt(path, n, what + ": expected a number");
  }
  if (!std::isfinite(v)) failAt(path, n, what + ": expected a finite number, got " + n.Scalar());
  return v;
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
        failAt(path, value, section + "." + k + ": expected a finite number >= 0");
      return;
    }
    expected += (expected.empty() ? "" : ", ") + std::string(name);
  }
  if (*others) expected += std::string(", ") + others;
  failAt(path, key, section + ": unknown key '" + k + "' (expected " + expected + ")");
}

}  // namespace

std::string defaultRobotPath() { return std::string(WALKSIM_SOURCE_DIR) + "/assets/robots/walksim_humanoid.yaml"; }

namespace {

YAML::Node readRoot(const std::string& p) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(p);
  } catch (const YAML::ParserException& e) {
    throw walker::RobotModelError(p, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
  }
  if (!root.IsMap()) throw walker::RobotModelError(p, 1, "expected a mapping with urdf, trunk, feet, postures");
  static const std::vector<std::string> kSections = {"urdf",    "packages", "trunk",   "camera",     "feet",
                                                     "postures", "servo",    "contact", "stabilizer", "walker",
                                                     "sensors"};
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (std::find(kSections.begin(), kSections.end(), k) != kSections.end()) continue;
    std::string expected;
    for (const auto& s : kSections) expected += (expected.empty() ? "" : ", ") + s;
    failAt(p, kv.first, std::string("unknown key '") + k + "' (expected " + expected + ")");
  }
  for (const char* k : {"urdf", "trunk", "feet"})
    if (!root[k]) throw walker::RobotModelError(p, 1, "missing '" + std::string(k) + "'");
  return root;
}

// A link the description names: its index in the model.
int namedLink(const RobotDescription& r, const YAML::Node& n, const std::string& field, const std::string& name) {
  const int i = r.model.linkIndex(name);
  if (i < 0) failAt(r.path, n, field + ": no link '" + name + "' in " + r.urdf_path);
  return i;
}

// No humanoid stands on a sole longer than this [m]: a typo or a unit error (mm for m).
constexpr double kLongestSole = 1.0;

void readFeet(const YAML::Node& feet, RobotDescription& r) {
  const std::string& p = r.path;
  for (int f = 0; f < 2; ++f) {
    const char* side = f == 0 ? "left" : "right";
    const YAML::Node n = feet[side];
    if (!n) failAt(p, feet, std::string("feet: missing '") + side + "'");
    SoleDescription& s = r.feet[f];
    if (!n["link"]) failAt(p, n, std::string("feet.") + side + ": missing 'link'");
    s.link = n["link"].as<std::string>();
    s.link_index = namedLink(r, n["link"], std::string("feet.") + side + ".link", s.link);
    if (!n["sole_length"] || !n["sole_width"])
      failAt(p, n, std::string("feet.") + side + ": expected sole_length and sole_width");
    s.length = num(p, n["sole_length"], "sole_length");
    s.width = num(p, n["sole_width"], "sole_width");
    if (!(s.length > 0 && s.width > 0))
      failAt(p, n, std::string("feet.") + side + ": sole dimensions must be positive");
    if (s.length > kLongestSole || s.width > kLongestSole)
      failAt(p, n, std::string("feet.") + side + ": a sole of at most 1 m expected, got " + n["sole_length"].Scalar() + " x " + n["sole_width"].Scalar() + " m");
    if (s.link_index == r.trunk_index)
      failAt(p, n["link"], std::string("feet.") + side + ".link: '" + s.link +
                                    "' is the trunk: a foot is a link of its own below it");
    if (const YAML::Node c = n["sole_center"]) {
      if (!c.IsSequence() || c.size() != 3)
        failAt(p, c, "sole_center: expected [x, y, z] in the foot frame");
      for (int k = 0; k < 3; ++k) s.center[k] = num(p, c[k], "sole_center");
    }
  }
}

void readServo(const YAML::Node& s, RobotDescription& r) {
  const std::string& p = r.path;
  if (!s.IsMap()) failAt(p, s, "servo: expected a map of gains");
  for (const auto& kv : s) {
    const std::string k = kv.first.as<std::string>();
    if (k == "walking_damping") {  // the legs' implicit damping while walking: hard or soft
      const std::string v = kv.second.IsScalar() ? kv.second.as<std::string>() : "";
      if (v != "hard" && v != "soft")
        failAt(p, kv.second, "servo.walking_damping: expected hard or soft");
      r.physics.soft_walking_damping = v == "soft";
      continue;
    }
    if (k == "joints") {  // per-joint gains: {name: [kp, kd]}
      for (const auto& jv : kv.second) {
        const std::string jn = jv.first.as<std::string>();
        const int ji = r.model.jointIndex(jn);
        if (ji < 0 || r.model.joints()[ji].q < 0)
          failAt(p, jv.first, std::string("servo.joints: no actuated joint '") + jn + "'");
        if (!jv.second.IsSequence() || jv.second.size() != 2)
          failAt(p, jv.second, std::string("servo.joints.") + jn + ": expected [kp, kd]");
        const double kp = num(p, jv.second[0], "kp"), kd = num(p, jv.second[1], "kd");
        if (!(kp >= 0 && kd >= 0))
          failAt(p, jv.second, std::string("servo.joints.") + jn + ": expected gains >= 0");
        r.physics.joint_gains.push_back({r.model.joints()[ji].q, kp, kd});
      }
      continue;
    }
    auto& sv = r.physics;
    readNumber(p, "servo", kv.first, kv.second,
               {{"kp_leg", &sv.kp_leg}, {"kd_leg", &sv.kd_leg}, {"kp_other", &sv.kp_other},
                {"kd_other", &sv.kd_other}, {"motor_damping", &sv.motor_damping}},
               "joints, walking_damping");
  }
}

void readContact(const YAML::Node& s, RobotDescription& r) {
  if (!s.IsMap()) failAt(r.path, s, "contact: expected a map of numbers");
  auto& c = r.physics;
  for (const auto& kv : s)
    readNumber(r.path, "contact", kv.first, kv.second,
               {{"friction", &c.friction}, {"stiffness", &c.contact_stiffness}, {"damping", &c.contact_damping},
                {"spinning_friction", &c.spinning_friction}},
               "");
}

void readStabilizer(const YAML::Node& s, RobotDescription& r) {
  const std::string& p = r.path;
  if (!s.IsMap()) failAt(p, s, "stabilizer: expected a map of gains");
  for (const auto& kv : s) {
    const std::string k = kv.first.as<std::string>();
    if (k == "enabled") {
      try {
        r.stabilizer.enabled = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        failAt(p, kv.second, "stabilizer.enabled: expected true or false");
      }
      continue;
    }
    auto& st = r.stabilizer;
    readNumber(p, "stabilizer", kv.first, kv.second,
               {{"dcm_gain", &st.gain}, {"velocity_filter", &st.velocity_filter}, {"max_offset", &st.max_offset},
                {"lift_gain", &st.lift_gain}, {"lift_deadband", &st.lift_deadband}, {"max_lift", &st.max_lift},
                {"lift_time", &st.lift_time}},
               "enabled");
  }
}

Eigen::Vector3d vec3(const std::string& path, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) failAt(path, n, what + ": expected [x, y, z]");
  return {num(path, n[0], what), num(path, n[1], what), num(path, n[2], what)};
}

// sensors: {imu: {link, rate, gyro_noise, gyro_bias, accel_noise, accel_bias}, encoder_noise, force_noise, seed,
//           push_time}
void readImu(const YAML::Node& s, RobotDescription& r) {
  const std::string& p = r.path;
  if (!s.IsMap()) failAt(p, s, "sensors.imu: expected a map");
  walker::ImuParams& imu = r.sensors.imu;
  for (const auto& kv : s) {
    const std::string k = kv.first.as<std::string>();
    if (k == "link") {
      imu.link = kv.second.as<std::string>();
      imu.link_index = namedLink(r, kv.second, "sensors.imu.link", imu.link);
    } else if (k == "gyro_bias" || k == "accel_bias") {
      (k == "gyro_bias" ? imu.gyro_bias : imu.accel_bias) = vec3(p, kv.second, "sensors.imu." + k);
    } else {
      readNumber(p, "sensors.imu", kv.first, kv.second,
                 {{"rate", &imu.rate}, {"gyro_noise", &imu.gyro_noise}, {"accel_noise", &imu.accel_noise}},
                 "link, gyro_bias, accel_bias");
    }
  }
  const double per_tick = imu.rate * r.walker.control_dt;  // samples per control tick
  const double every = std::round(1.0 / per_tick);
  if (!(imu.rate > 0) || per_tick > 1.0 + 1e-9 || std::abs(1.0 / per_tick - every) > 1e-6)
    failAt(p, s["rate"] ? s["rate"] : s,
           "sensors.imu.rate: expected a divisor of the control rate (" + std::to_string(std::lround(1.0 / r.walker.control_dt)) +
               " Hz)");
}

// camera: LINK, or {link: LINK, width, height, hfov_deg, rate, noise, latency_frames, exposure,
// exposure_samples}
void readCamera(const YAML::Node& c, RobotDescription& r) {
  const std::string& p = r.path;
  if (c.IsScalar()) {
    r.camera = c.as<std::string>();
    namedLink(r, c, "camera", r.camera);
    return;
  }
  if (!c.IsMap() || !c["link"]) failAt(p, c, "camera: expected a link name, or {link: LINK, width, height, hfov_deg, rate}");
  walker::CameraParams& k = r.camera_params;
  double width = k.width, height = k.height, latency = k.latency_frames, samples = k.exposure_samples;
  for (const auto& kv : c) {
    const std::string key = kv.first.as<std::string>();
    if (key == "link") {
      r.camera = kv.second.as<std::string>();
      namedLink(r, kv.second, "camera.link", r.camera);
    } else {
      readNumber(p, "camera", kv.first, kv.second,
                 {{"width", &width}, {"height", &height}, {"hfov_deg", &k.hfov_deg}, {"rate", &k.rate},
                  {"noise", &k.noise}, {"latency_frames", &latency}, {"exposure", &k.exposure},
                  {"exposure_samples", &samples}},
                 "link");
    }
  }
  auto whole = [&](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi) || v != std::floor(v))
      failAt(p, c[name] ? c[name] : c, std::string("camera.") + name + ": expected a whole number from " +
                                           std::to_string(static_cast<int>(lo)) + " to " + std::to_string(static_cast<int>(hi)));
    return static_cast<int>(v);
  };
  k.width = whole("width", width, 16, 4096);
  k.height = whole("height", height, 16, 4096);
  k.latency_frames = whole("latency_frames", latency, 0, 30);
  k.exposure_samples = whole("exposure_samples", samples, 2, 16);
  if (!(k.hfov_deg > 1 && k.hfov_deg < 170)) failAt(p, c["hfov_deg"], "camera.hfov_deg: expected 1 to 170 degrees");
  if (!(k.rate > 0 && k.rate <= 1.0 / r.walker.control_dt))
    failAt(p, c["rate"], "camera.rate: expected a positive number of frames a second, at most the control rate");
  if (!(k.noise >= 0 && k.noise <= 100)) failAt(p, c["noise"], "camera.noise: expected 0 to 100 grey levels");
  if (!(k.exposure >= 0 && k.exposure < 1.0 / k.rate))
    failAt(p, c["exposure"], "camera.exposure: expected 0 (no motion blur) or seconds shorter than a frame (1/rate)");
}

void readSensors(const YAML::Node& s, RobotDescription& r) {
  const std::string& p = r.path;
  if (!s.IsMap()) failAt(p, s, "sensors: expected a map (imu, encoder_noise, force_noise, seed, push_time)");
  for (const auto& kv : s) {
    const std::string k = kv.first.as<std::string>();
    if (k == "imu") {
      readImu(kv.second, r);
    } else if (k == "seed") {
      const double v = num(p, kv.second, "sensors.seed");
      if (!(v >= 0) || v != std::floor(v) || v > 9007199254740992.0)
        failAt(p, kv.second, "sensors.seed: expected a whole number >= 0");
      r.sensors.seed = static_cast<uint64_t>(v);
    } else {
      readNumber(p, "sensors", kv.first, kv.second,
                 {{"encoder_noise", &r.sensors.encoder_noise}, {"force_noise", &r.sensors.force_noise},
                  {"push_time", &r.sensors.push_time}},
                 "imu, seed");
    }
  }
  if (!(r.sensors.push_time >= 0 && r.sensors.push_time < 1))
    failAt(p, s["push_time"], "sensors.push_time: expected 0 (no push measured) or a time constant under 1 s");
}

void readHalfSitting(const YAML::Node& hs, RobotDescription& r) {
  const auto& m = r.model;
  r.half_sitting = Eigen::VectorXd::Zero(m.nq());
  if (!hs || hs.IsNull()) return;
  if (!hs.IsMap()) failAt(r.path, hs, "half_sitting: expected a map of joint: angle");
  for (const auto& kv : hs) {
    const std::string j = kv.first.as<std::string>();
    const int ji = m.jointIndex(j);
    if (ji < 0 || m.joints()[ji].q < 0)
      failAt(r.path, kv.first, std::string("half_sitting: no actuated joint '") + j + "' in " +
                                    r.urdf_path);
    const double v = num(r.path, kv.second, j);
    const auto& jt = m.joints()[ji];
    if (v < jt.lower || v > jt.upper)
      failAt(r.path, kv.second, std::string("half_sitting: ") + j + " = " + std::to_string(v) +
                                    " is outside its limits [" + std::to_string(jt.lower) + ", " +
                                    std::to_string(jt.upper) + "]");
    r.half_sitting[jt.q] = v;
  }
}

}  // namespace

static RobotDescription loadRobotYaml(const std::string& given) {
  namespace fs = std::filesystem;
  fs::path path = given;
  if (path.extension() == ".urdf") path.replace_extension(".yaml");
  if (!fs::exists(path))
    throw walker::RobotModelError(path.string() + ": no robot description (expected a YAML file naming the feet and trunk)");
  RobotDescription r;
  r.path = path.string();
  const YAML::Node root = readRoot(r.path);
  r.urdf_path = (path.parent_path() / root["urdf"].as<std::string>()).string();
  r.model = walker::RobotModel::fromUrdfFile(r.urdf_path);
  r.physics = physicsFor(r.model.mass());  // what the servo: and contact: sections do not say
  r.physics.collision.urdf_path = r.urdf_path;
  if (const YAML::Node pk = root["packages"]) {  // package://NAME/... folders, relative to this file
    if (!pk.IsMap()) failAt(r.path, pk, "packages: expected a map of NAME: folder");
    for (const auto& kv : pk) {
      const std::string name = kv.first.as<std::string>();
      if (!kv.second.IsScalar())
        failAt(r.path, kv.second, std::string("packages.") + name + ": expected a folder");
      const fs::path dir = path.parent_path() / kv.second.as<std::string>();
      if (!fs::is_directory(dir))
        failAt(r.path, kv.second, std::string("packages.") + name + ": no folder " + dir.string());
      r.physics.collision.packages[name] = dir.string();
    }
  }
  r.trunk = root["trunk"].as<std::string>();
  r.trunk_index = namedLink(r, root["trunk"], "trunk", r.trunk);
  if (const YAML::Node c = root["camera"]) readCamera(c, r);
  readFeet(root["feet"], r);
  for (int f = 0; f < 2; ++f) r.physics.collision.soles[f] = {r.feet[f].length, r.feet[f].width, r.feet[f].center};
  try {  // every collision and visual mesh read now, so that a bad one is bad input, named
    const int feet[2] = {r.feet[0].link_index, r.feet[1].link_index};
    r.physics.shapes = walker::collisionShapes(r.model, r.physics.collision, feet);
    walker::checkVisualMeshes(r.model, r.physics.collision);
  } catch (const walker::MeshError& e) {
    throw walker::RobotModelError(r.path, 0, e.what());
  }
  if (const YAML::Node s = root["walker"]) applyConfigNode(s, r.path, r.walker, &r.walker_keys);
  if (const YAML::Node s = root["servo"]) readServo(s, r);
  if (const YAML::Node s = root["contact"]) readContact(s, r);
  if (const YAML::Node s = root["stabilizer"]) readStabilizer(s, r);
  if (const YAML::Node s = root["sensors"]) readSensors(s, r);
  if (r.sensors.imu.link_index < 0) {  // on the trunk unless said
    r.sensors.imu.link = r.trunk;
    r.sensors.imu.link_index = r.trunk_index;
  }
  const YAML::Node postures = root["postures"];
  if (postures && !postures.IsMap())
    failAt(r.path, postures, "postures: expected a map of named postures (half_sitting)");
  readHalfSitting(postures ? postures["half_sitting"] : YAML::Node(YAML::NodeType::Undefined), r);
  // the base pose that puts both soles on the ground, centred on the origin
  walker::RobotData d(r.model);
  walker::forwardKinematics(r.model, Eigen::Isometry3d::Identity(), r.half_sitting, d);
  r.half_sitting_base.translation() = -0.5 * (r.sole(0, d).pose.translation() + r.sole(1, d).pose.translation());
  return r;
}

RobotDescription loadRobot(const std::string& given) {
  try {
    return loadRobotYaml(given);
  } catch (const YAML::Exception& e) {  // yaml-cpp's own, with the file and line
    throw walker::RobotModelError(given, e.mark.line + 1, e.msg);
  }
}

}  // namespace walksim
