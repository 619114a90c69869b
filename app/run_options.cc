#include "app/run_options.h"

#include <filesystem>
#include <fstream>

#include "walker/mpc/input_error.h"

namespace walksim {
namespace {

std::string absolute(const std::string& p) { return p.empty() ? p : std::filesystem::absolute(p).lexically_normal().string(); }

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& expected) {
  walker::InputError e(path, 0, field + ": expected " + expected);
  e.field = field;
  throw e;
}

}  // namespace

nlohmann::json toJson(const RunOptions& o) {
  return {{"session", absolute(o.session_path)},
          {"out", absolute(o.out_dir)},
          {"config", absolute(o.config_path)},
          {"robot", absolute(o.robot_path)},
          {"physics", o.physics},
          {"drive_robot", o.drive_robot},
          {"stabilizer", o.stabilizer},
          {"foot_feedback", o.foot_feedback},
          {"feedforward", o.feedforward},
          {"trace_rate", o.trace_rate},
          {"plots", o.plots},
          {"dump_qp", absolute(o.dump_qp)}};
}

void applyJson(const nlohmann::json& j, const std::string& path, RunOptions& o) {
  if (!j.is_object()) fail(path, "run options", "an object of session, out, config, robot, physics, ...");
  for (const auto& [key, v] : j.items()) {
    const auto text = [&](std::string& to) {
      if (!v.is_string()) fail(path, key, "a file name (a string)");
      to = v.get<std::string>();
    };
    const auto flag = [&](bool& to) {
      if (!v.is_boolean()) fail(path, key, "true or false");
      to = v.get<bool>();
    };
    if (key == "session") text(o.session_path);
    else if (key == "out") text(o.out_dir);
    else if (key == "config") text(o.config_path);
    else if (key == "robot") text(o.robot_path);
    else if (key == "dump_qp") text(o.dump_qp);
    else if (key == "physics") flag(o.physics);
    else if (key == "drive_robot") flag(o.drive_robot);
    else if (key == "stabilizer") flag(o.stabilizer);
    else if (key == "foot_feedback") flag(o.foot_feedback);
    else if (key == "feedforward") flag(o.feedforward);
    else if (key == "plots") flag(o.plots);
    else if (key == "trace_rate") {
      if (!v.is_number()) fail(path, key, "a rate in rows per simulated second");
      o.trace_rate = v.get<double>();
    } else {
      walker::InputError e(path, 0, "unknown key '" + key + "' (expected one of: session, out, config, robot, physics, "
                                    "drive_robot, stabilizer, foot_feedback, feedforward, trace_rate, plots, dump_qp)");
      e.field = key;
      throw e;
    }
  }
  if (o.session_path.empty()) fail(path, "session", "the session's file");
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
