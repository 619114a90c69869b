#include "app/sweep_spec.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "walker/robot/description_reader.h"

namespace walksim {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& what) {
  throw SweepError(path, n.Mark().line + 1, what);
}

double number(const std::string& path, const YAML::Node& n, const std::string& field) {
  try {
    const double v = n.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  fail(path, n, field + ": expected a finite number");
}

bool flag(const std::string& path, const YAML::Node& n, const std::string& field) {
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(path, n, field + ": expected true or false");
  }
}

std::string scalar(const std::string& path, const YAML::Node& n, const std::string& field) {
  if (!n.IsScalar()) fail(path, n, field + ": expected a number or a word (one value, not a list or a map)");
  return n.as<std::string>();
}

// An axis value: it becomes a field of results.csv.
std::string cell(const std::string& path, const YAML::Node& n, const std::string& field) {
  const std::string v = scalar(path, n, field);
  if (v.empty() || v.find_first_of(",\"\n\r") != std::string::npos)
    fail(path, n, field + ": expected a value without commas, quotes or line breaks (it becomes a results.csv field)");
  return v;
}

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string absolute(const std::string& spec, const YAML::Node& n, const std::string& field) {
  const fs::path p = fs::path(spec).parent_path() / scalar(spec, n, field);
  if (!fs::is_regular_file(p)) fail(spec, n, field + ": no file " + p.string());
  return fs::absolute(p).lexically_normal().string();
}

const char* const kPushFields[] = {"impulse", "force", "direction", "duration", "time", "phase", "step", "link"};

// The kinds of axis names: walker.<param>, robot.<path>, session.<path>, push.<field>.
void checkName(const std::string& spec, const YAML::Node& n, const std::string& name) {
  const size_t dot = name.find('.');
  const std::string kind = name.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : name.substr(dot + 1);
  if (kind == "push") {
    for (const char* f : kPushFields)
      if (rest == f && rest != "link") return;
    fail(spec, n, "'" + name + "': expected push.impulse, push.force, push.direction, push.duration, push.time, "
                                "push.phase or push.step");
  }
  if ((kind == "walker" || kind == "robot" || kind == "session") && !rest.empty()) return;
  fail(spec, n, "'" + name + "': expected walker.<parameter>, robot.<field>, session.<field> or push.<field>");
}

SweepAxis readAxis(const std::string& spec, const YAML::Node& a) {
  if (!a.IsMap()) fail(spec, a, "axes: expected {name: ..., values: [...]} or {name: ..., from: a, to: b, step: s}");
  for (const auto& kv : a) {
    const std::string k = kv.first.as<std::string>();
    if (k != "name" && k != "values" && k != "from" && k != "to" && k != "step" && k != "count")
      fail(spec, kv.first, "axis: unknown key '" + k + "' (expected name, values, from, to, step, count)");
  }
  if (!a["name"]) fail(spec, a, "axis: missing 'name'");
  SweepAxis ax;
  ax.name = scalar(spec, a["name"], "name");
  ax.line = a.Mark().line + 1;
  checkName(spec, a["name"], ax.name);
  const std::string what = "axis " + ax.name;
  if (a["values"]) {
    if (a["from"] || a["to"] || a["step"] || a["count"]) fail(spec, a, what + ": expected values or a range, not both");
    if (!a["values"].IsSequence() || a["values"].size() == 0) fail(spec, a["values"], what + ": values: expected a list");
    for (const auto& v : a["values"]) ax.values.push_back(cell(spec, v, what + " values"));
    return ax;
  }
  if (!a["from"] || !a["to"]) fail(spec, a, what + ": expected values: [...] or from, to (and step or count)");
  const double from = number(spec, a["from"], what + " from"), to = number(spec, a["to"], what + " to");
  if (a["step"] && a["count"]) fail(spec, a, what + ": expected step or count, not both");
  if (a["step"]) {
    const double step = number(spec, a["step"], what + " step");
    if (!(step > 0)) fail(spec, a["step"], what + ": step: expected a positive number");
    if (to < from) fail(spec, a["to"], what + ": to: expected at least from");
    const long n = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 100000) fail(spec, a["step"], what + ": more than 100000 values");
    for (long i = 0; i < n; ++i) ax.values.push_back(formatNumber(from + i * step));
  } else if (a["count"]) {
    const double c = number(spec, a["count"], what + " count");
    if (!(c >= 1 && c <= 100000 && c == std::floor(c))) fail(spec, a["count"], what + ": count: expected 1 to 100000");
    for (int i = 0; i < c; ++i) ax.values.push_back(formatNumber(c == 1 ? from : from + (to - from) * i / (c - 1)));
  } else {
    if (to < from) fail(spec, a["to"], what + ": to: expected at least from");
    ax.range = {from, to};
  }
  return ax;
}

void readPush(const std::string& spec, const YAML::Node& n, SweepPush& p) {
  if (!n.IsMap()) fail(spec, n, "push: expected {impulse | force, direction, duration, time | step and phase, link}");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    bool known = false;
    for (const char* f : kPushFields) known = known || k == f;
    if (!known) fail(spec, kv.first, "push: unknown key '" + k + "' (expected impulse, force, direction, duration, time, "
                                                                 "phase, step, link)");
    if (k == "link") p.link = scalar(spec, kv.second, "push.link");
  }
  if (n["impulse"] && n["force"]) fail(spec, n, "push: expected impulse or force, not both");
  if (n["time"] && n["step"]) fail(spec, n, "push: expected time or step (with phase), not both");
  p.used = true;
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A number of [0, 1), the same on every platform (std::uniform_*_distribution is not).
double unit(uint64_t& state) {
  state += 0x9E3779B97F4A7C15ull;  // splitmix64
  uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

YAML::Node loadYaml(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw SweepError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
  }
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, '.');) out.push_back(part);
  return out;
}

// Sets root's field at `path` (map keys, list indices) to the scalar `value`: the last key of a
// map may be new, everything above it must be there.
void setField(YAML::Node root, const std::string& path, const std::string& value, const std::string& where) {
  const std::vector<std::string> keys = split(path);
  YAML::Node n = root;
  std::string so_far;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string& k = keys[i];
    const bool last = i + 1 == keys.size();
    if (k.empty()) throw SweepError(where + ": an empty name between dots");
    YAML::Node next;
    if (n.IsSequence()) {
      size_t idx = 0;
      try {
        size_t used = 0;
        idx = std::stoul(k, &used);
        if (used != k.size()) throw std::invalid_argument(k);
      } catch (const std::exception&) {
        throw SweepError(where + ": " + (so_far.empty() ? "the file" : so_far) + " is a list: expected an index, got '" +
                         k + "'");
      }
      if (idx >= n.size())
        throw SweepError(where + ": " + so_far + " has " + std::to_string(n.size()) + " entries, no " + k);
      next = n[idx];
    } else if (n.IsMap()) {
      if (!n[k] && !last) throw SweepError(where + ": no field " + (so_far.empty() ? "" : so_far + ".") + k);
      next = n[k];
    } else {
      throw SweepError(where + ": " + (so_far.empty() ? "the file" : so_far) + " is a single value, not a map or list");
    }
    so_far += (so_far.empty() ? "" : ".") + k;
    if (last) {
      if (next.IsDefined() && (next.IsMap() || next.IsSequence()))
        throw SweepError(where + ": " + so_far + " is a map or list: expected the name of one value below it");
      next = YAML::Load(value);
    }
    n.reset(next);
  }
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

// The (name, value) pairs of a run: the fixed ones, then its axes'.
std::vector<std::pair<std::string, std::string>> assignments(const SweepSpec& s, const SweepRun& r) {
  auto v = s.fixed;
  for (size_t i = 0; i < s.axes.size(); ++i) v.emplace_back(s.axes[i].name, r.values[i]);
  return v;
}

std::string whereOf(const SweepSpec& s, const std::string& name, const std::string& value, const SweepRun& r) {
  return s.path + ": " + name + " = " + value + " (run " + r.id + ")";
}

// A push.* axis's value into `push`.
void setPushField(SweepPush& push, const std::string& rest, const std::string& value, const std::string& where) {
  double v = 0;
  try {
    size_t used = 0;
    v = std::stod(value, &used);
    if (used != value.size() || !std::isfinite(v)) throw std::invalid_argument(value);
  } catch (const std::exception&) {
    throw SweepError(where + ": expected a finite number");
  }
  if (rest == "impulse") push.impulse = v, push.by_impulse = true;
  if (rest == "force") push.force = v, push.by_impulse = false;
  if (rest == "direction") push.direction = v;
  if (rest == "duration") push.duration = v;
  if (rest == "time") push.time = v, push.step = 0;
  if (rest == "phase") push.phase = v;
  if (rest == "step") {
    if (v != std::floor(v) || v < 2) throw SweepError(where + ": expected a footstep index (2 or more: 0, 1 are the initial stances)");
    push.step = static_cast<int>(v);
  }
  if (!(push.duration > 0)) throw SweepError(where + ": push duration: expected a positive number of seconds");
  if (!(push.phase >= 0 && push.phase <= 1)) throw SweepError(where + ": push phase: expected 0 to 1 of the single support");
}

// The run's push, as an event of its session; returns its time. A push given by footstep comes
// at that phase of the footstep's single support, as the run without its push made it.
double addPush(YAML::Node& session, const SweepPush& push, const std::vector<std::pair<double, double>>* step_times,
               const SweepSpec& s, const SweepRun& r) {
  double t = push.time;
  if (push.step > 0) {
    if (!step_times) throw SweepError(s.path, 0, "push.step needs the footsteps of the unpushed run");
    if (static_cast<size_t>(push.step) >= step_times->size())
      throw SweepError(whereOf(s, "push.step", std::to_string(push.step), r) + ": the run without its push makes only " +
                       std::to_string(step_times->size()) + " footsteps (indices 0 to " +
                       std::to_string(static_cast<int>(step_times->size()) - 1) + ")");
    const auto [lo, td] = (*step_times)[push.step];
    t = lo + push.phase * std::max(0.0, td - lo - push.duration);
  }
  const double force = push.by_impulse ? push.impulse / push.duration : push.force;
  const double a = push.direction * M_PI / 180.0;
  // ten digits: a push of 50 N at 90 degrees is [0, 50, 0], not [3.06e-15, 50, 0]
  auto tidy = [](double v) { return formatNumber(std::abs(v) < 1e-9 ? 0.0 : v); };
  YAML::Node ev(YAML::NodeType::Map), p(YAML::NodeType::Map), fv(YAML::NodeType::Sequence);
  fv.push_back(tidy(force * std::cos(a)));
  fv.push_back(tidy(force * std::sin(a)));
  fv.push_back("0");
  fv.SetStyle(YAML::EmitterStyle::Flow);
  p["force"] = fv;
  p["duration"] = tidy(push.duration);
  if (!push.link.empty()) p["link"] = push.link;
  p.SetStyle(YAML::EmitterStyle::Flow);
  ev["t"] = tidy(t);
  ev["push"] = p;
  ev.SetStyle(YAML::EmitterStyle::Flow);
  t = std::stod(tidy(t));
  if (!session["events"]) session["events"] = YAML::Node(YAML::NodeType::Sequence);
  session["events"].push_back(ev);
  return t;
}

RunFiles filesOf(const SweepSpec& s, const SweepRun& r, bool with_push,
                 const std::vector<std::pair<double, double>>* step_times) {
  RunFiles f;
  YAML::Node session = loadYaml(s.session_path), config, robot;
  bool have_config = false, have_robot = false;  // (a YAML::Node is never false: it starts as null)
  SweepPush push = s.push;
  bool session_changed = false;
  for (const auto& [name, value] : assignments(s, r)) {
    const std::string where = whereOf(s, name, value, r);
    const size_t dot = name.find('.');
    const std::string kind = name.substr(0, dot), rest = name.substr(dot + 1);
    if (kind == "session") {
      setField(session, rest, value, where);
      session_changed = true;
    } else if (kind == "walker") {
      if (!have_config) {
        have_config = true;
        config = s.config_path.empty() ? YAML::Node(YAML::NodeType::Map) : loadYaml(s.config_path);
        if (config.IsNull()) config = YAML::Node(YAML::NodeType::Map);
        if (!config.IsMap()) throw SweepError(s.config_path, 1, "expected a mapping of walker parameters");
      }
      if (rest.find('.') != std::string::npos) throw SweepError(where + ": expected walker.<parameter>, one name");
      config[rest] = YAML::Load(value);
    } else if (kind == "robot") {
      if (!have_robot) {
        have_robot = true;
        const std::string rp = s.robot_path.empty() ? defaultRobotPath() : s.robot_path;
        robot = loadYaml(rp);
        if (!robot.IsMap() || !robot["urdf"]) throw SweepError(rp, 1, "expected a robot description with urdf");
        robot["urdf"] = (fs::path(rp).parent_path() / robot["urdf"].as<std::string>()).lexically_normal().string();
      }
      setField(robot, rest, value, where);
    } else {  // push
      setPushField(push, rest, value, where);
    }
  }
  if (with_push && push.used) {
    f.push_time = addPush(session, push, step_times, s, r);
    session_changed = true;
  }
  if (session_changed) f.session_yaml = emit(session);
  if (have_config) f.config_yaml = emit(config);
  if (have_robot) f.robot_yaml = emit(robot);
  return f;
}

}  // namespace

SweepSpec loadSweepSpec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SweepError(path, 0, "cannot read the sweep spec");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSweepSpec(ss.str(), path);
}

namespace {

// sample: {count: N, seed: S}
void readSample(const std::string& path, const YAML::Node& v, SweepSpec& s) {
  if (!v.IsMap() || !v["count"]) fail(path, v, "sample: expected {count: N, seed: S}");
  for (const auto& f : v)
    if (f.first.as<std::string>() != "count" && f.first.as<std::string>() != "seed")
      fail(path, f.first, "sample: unknown key '" + f.first.as<std::string>() + "' (expected count, seed)");
  const double c = number(path, v["count"], "sample count");
  if (!(c >= 1 && c <= kMaxSweepRuns && c == std::floor(c)))
    fail(path, v["count"], "sample count: expected 1 to " + std::to_string(kMaxSweepRuns) + " (the most runs a sweep holds)");
  s.samples = static_cast<int>(c);
  if (v["seed"]) {
    const double seed = number(path, v["seed"], "sample seed");
    if (!(seed >= 0 && seed == std::floor(seed) && seed < 9e15)) fail(path, v["seed"], "sample seed: expected a whole number >= 0");
    s.seed = static_cast<uint64_t>(seed);
  }
}

// The push section's numbers as fixed push.* values, through the same checks as the axes'.
void readPushNumbers(const std::string& path, const YAML::Node& root, SweepSpec& s) {
  const YAML::Node p = root["push"];
  std::vector<std::pair<std::string, std::string>> given;
  if (p)
    for (const auto& kv : p)
      if (kv.first.as<std::string>() != "link")
        given.emplace_back("push." + kv.first.as<std::string>(), cell(path, kv.second, "push." + kv.first.as<std::string>()));
  s.fixed.insert(s.fixed.begin(), given.begin(), given.end());
  bool timed = false;
  for (const auto& [name, value] : s.fixed) timed = timed || name == "push.time" || name == "push.step";
  for (const auto& a : s.axes) timed = timed || a.name == "push.time" || a.name == "push.step";
  if (!timed) fail(path, p ? p : root, "push: expected its time (push.time) or its footstep (push.step, with push.phase)");
}

// What the spec's parts say together: the axes, the push, the grid's size, physics.
void checkWhole(const std::string& path, const YAML::Node& root, SweepSpec& s) {
  if (s.session_path.empty()) fail(path, root, "missing 'session' (the base session's file)");
  if (s.axes.empty()) fail(path, root, "missing 'axes' (what to vary)");
  bool push_named = false;
  for (const auto& a : s.axes) {
    push_named = push_named || a.name.rfind("push.", 0) == 0;
    if (a.range && s.samples == 0)
      throw SweepError(path, a.line, std::string("axis ") + a.name +
                       ": a range without step or count is for random samples (sample: {count: N})");
    for (const auto& b : s.axes)
      if (&a != &b && a.name == b.name) throw SweepError(path, b.line, std::string("axis ") + a.name + " twice");
  }
  for (const auto& [name, value] : s.fixed) push_named = push_named || name.rfind("push.", 0) == 0;
  if (push_named) s.push.used = true;
  if (s.push.used) readPushNumbers(path, root, s);
  if (!s.physics && s.push.used) fail(path, root, "push: pushes act on the physics only (physics: false)");
  if (s.samples == 0) {
    size_t total = 1;
    for (const auto& a : s.axes) {
      total *= a.values.size();
      if (total > kMaxSweepRuns)
        throw SweepError(path, a.line, std::string("more than ") + std::to_string(kMaxSweepRuns) +
                         " runs in the grid, the most a sweep holds: fewer values, sample it (sample: {count: N}), "
                         "or split it into sweeps");
    }
  }
  if (!s.physics) {  // open loop the walker plans for its config alone: a robot would change nothing
    const std::string why = ": the robot acts in physics only (physics: false plans from the config alone)";
    if (root["robot"]) fail(path, root["robot"], "robot" + why);
    if (root["state"]) fail(path, root["state"], "state: the robot's state acts in physics only (physics: false plans from the config alone)");
    for (const auto& a : s.axes)
      if (a.name.rfind("robot.", 0) == 0) throw SweepError(path, a.line, std::string("axis ") + a.name + why);
    for (const auto& [name, value] : s.fixed)
      if (name.rfind("robot.", 0) == 0) fail(path, root["fixed"], "fixed " + name + why);
  }
}

}  // namespace

SweepSpec parseSweepSpec(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SweepError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
  }
  if (!root.IsMap()) throw SweepError(path, 1, "expected a mapping with session and axes");
  SweepSpec s;
  s.path = path;
  s.hash = fnv1a(text);
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    if (k == "session") s.session_path = absolute(path, v, k);
    else if (k == "robot") s.robot_path = absolute(path, v, k);
    else if (k == "config") s.config_path = absolute(path, v, k);
    else if (k == "physics") s.physics = flag(path, v, k);
    else if (k == "stabilizer") s.stabilizer = flag(path, v, k);
    else if (k == "foot_feedback") s.foot_feedback = flag(path, v, k);
    else if (k == "feedforward") s.feedforward = flag(path, v, k);
    else if (k == "com_feedback") s.com_feedback = flag(path, v, k);
    else if (k == "state") {
      const std::string st = v.IsScalar() ? v.as<std::string>() : "";
      if (st != "estimated" && st != "truth") fail(path, v, "state: expected estimated or truth");
      s.state_truth = st == "truth";
    }
    else if (k == "plots") s.plots = flag(path, v, k);
    else if (k == "trace_rate") s.trace_rate = number(path, v, k);
    else if (k == "push") readPush(path, v, s.push);
    else if (k == "fixed") {
      if (!v.IsMap()) fail(path, v, "fixed: expected {axis name: value, ...}");
      for (const auto& f : v) {
        const std::string name = f.first.as<std::string>();
        checkName(path, f.first, name);
        s.fixed.emplace_back(name, cell(path, f.second, "fixed " + name));
      }
    } else if (k == "axes") {
      if (!v.IsSequence() || v.size() == 0) fail(path, v, "axes: expected a list of axes");
      for (const auto& a : v) s.axes.push_back(readAxis(path, a));
    } else if (k == "sample") {
      readSample(path, v, s);
    } else {
      fail(path, kv.first, "unknown key '" + k + "' (expected session, robot, config, physics, stabilizer, foot_feedback, "
                           "feedforward, com_feedback, state, plots, trace_rate, push, fixed, axes, sample)");
    }
  }
  checkWhole(path, root, s);
  return s;
}

std::vector<SweepRun> sweepRuns(const SweepSpec& s) {
  std::vector<SweepRun> runs;
  size_t total = 1;
  if (s.samples > 0) {
    total = s.samples;
  } else {
    for (const auto& a : s.axes) total *= a.values.size();  // at most kMaxSweepRuns (parseSweepSpec)
  }
  const int width = std::min<int>(12, std::max<int>(4, std::to_string(total - 1).size()));
  uint64_t rng = s.seed;
  for (size_t i = 0; i < total; ++i) {
    SweepRun r;
    r.index = static_cast<int>(i);
    char id[64];
    std::snprintf(id, sizeof id, "%0*zu", width, i);
    r.id = id;
    size_t rest = i;
    r.values.resize(s.axes.size());
    for (size_t k = s.axes.size(); k-- > 0;) {  // the grid: the last axis fastest
      const SweepAxis& a = s.axes[k];
      if (s.samples == 0) {
        r.values[k] = a.values[rest % a.values.size()];
        rest /= a.values.size();
      }
    }
    if (s.samples > 0)
      for (size_t k = 0; k < s.axes.size(); ++k) {
        const SweepAxis& a = s.axes[k];
        const double u = unit(rng);
        if (a.range) {
          char buf[40];
          std::snprintf(buf, sizeof buf, "%.17g", a.range->first + (a.range->second - a.range->first) * u);
          r.values[k] = buf;
        } else {
          r.values[k] = a.values[std::min(a.values.size() - 1, static_cast<size_t>(u * a.values.size()))];
        }
      }
    runs.push_back(r);
  }
  return runs;
}

RunFiles runFiles(const SweepSpec& s, const SweepRun& r, const std::vector<std::pair<double, double>>* step_times) {
  return filesOf(s, r, true, step_times);
}

RunFiles unpushedFiles(const SweepSpec& s, const SweepRun& r) { return filesOf(s, r, false, nullptr); }

}  // namespace walksim
