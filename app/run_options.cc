#include "app/run_options.h"

#include <filesystem>
#include <fstream>

#include "walker/mpc/input_error.h"

namespace walksim {
namespace {

std::string absolute(const std::string& p) { return p.empty() ? p : std::filesystem::absolute(p).lexically_normal().string(); }

// Bad input in the file at `field` (the message names it).
[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& what) {
  walker::InputError e(path, 0, what);
  e.field = field;
  throw e;
}

// The run options by name, once: the file's keys, written and read.
struct Field {
  const char* name;
  std::string RunOptions::*path = nullptr;  // a file name (absolute in the file)
  bool RunOptions::*flag = nullptr;
  double RunOptions::*number = nullptr;
};
const Field kFields[] = {
    {"session", &RunOptions::session_path},    {"out", &RunOptions::out_dir},
    {"config", &RunOptions::config_path},      {"robot", &RunOptions::robot_path},
    {"physics", nullptr, &RunOptions::physics}, {"drive_robot", nullptr, &RunOptions::drive_robot},
    {"stabilizer", nullptr, &RunOptions::stabilizer}, {"foot_feedback", nullptr, &RunOptions::foot_feedback},
    {"feedforward", nullptr, &RunOptions::feedforward}, {"com_feedback", nullptr, &RunOptions::com_feedback},
    {"state_truth", nullptr, &RunOptions::state_truth}, {"trace_rate", nullptr, nullptr, &RunOptions::trace_rate},
    {"plots", nullptr, &RunOptions::plots},    {"dump_qp", &RunOptions::dump_qp},
};

std::string fieldNames() {
  std::string s;
  for (const Field& f : kFields) s += (s.empty() ? "" : ", ") + std::string(f.name);
  return s;
}

}  // namespace

nlohmann::json toJson(const RunOptions& o) {
  nlohmann::json j = nlohmann::json::object();
  for (const Field& f : kFields) {
    if (f.path) j[f.name] = absolute(o.*f.path);
    else if (f.flag) j[f.name] = o.*f.flag;
    else j[f.name] = o.*f.number;
  }
  return j;
}

void applyJson(const nlohmann::json& j, const std::string& path, RunOptions& o) {
  if (!j.is_object()) fail(path, "", "run options: expected an object of " + fieldNames());
  for (const auto& [key, v] : j.items()) {
    const Field* f = nullptr;
    for (const Field& g : kFields)
      if (key == g.name) f = &g;
    if (!f) fail(path, key, "unknown key '" + key + "' (expected one of: " + fieldNames() + ")");
    if (f->path) {
      if (!v.is_string()) fail(path, key, key + ": expected a file name (a string)");
      o.*f->path = v.get<std::string>();
    } else if (f->flag) {
      if (!v.is_boolean()) fail(path, key, key + ": expected true or false");
      o.*f->flag = v.get<bool>();
    } else {
      if (!v.is_number()) fail(path, key, key + ": expected a rate in rows per simulated second");
      o.*f->number = v.get<double>();
    }
  }
  if (o.session_path.empty()) fail(path, "session", "session: expected the session's file");
}

RunOptions loadRunOptions(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw walker::InputError(path, 0, "cannot read the run options");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw walker::InputError(path, 0, std::string("malformed JSON: ") + e.what());
  }
  if (j.is_object() && j.contains("run_options")) j = j["run_options"];  // a run's run.json
  RunOptions o;
  applyJson(j, path, o);
  return o;
}

}  // namespace walksim
