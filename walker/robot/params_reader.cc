#include "walker/robot/params_reader.h"

#include <map>

#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

#include <yaml-cpp/yaml.h>

#include "walker/mpc/params_fields.h"

namespace walksim {
namespace {

// Bad input at node n of the file: its file and line kept (walker::InputError).
[[noreturn]] void failAt(const std::string& path, const YAML::Node& n, const std::string& what) {
  throw ConfigError(path, n.Mark().line + 1, what);
}

}  // namespace

void applyConfigNode(const YAML::Node& root, const std::string& path, walker::WalkerParams& p,
                     std::set<std::string>* keys) {
  if (root.IsNull()) return;
  if (!root.IsMap()) failAt(path, root, "expected a mapping of parameter names to values");
  std::map<std::string, int> seen;  // a parameter given twice is a mistake, not a choice
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (const auto [it, fresh] = seen.emplace(key, kv.first.Mark().line + 1); !fresh)
      failAt(path, kv.first, std::string("'") + key + "' given twice (first at line " + std::to_string(it->second) + ")");
    if (keys) keys->insert(key);
    const YAML::Node& v = kv.second;
    bool found = false;
    walker::forEachParam(p, [&](const char* name, auto& field) {
      if (key != name) return;
      found = true;
      using T = std::remove_reference_t<decltype(field)>;
      if (!v.IsScalar()) failAt(path, v, key + ": expected a single value");
      try {
        if constexpr (std::is_same_v<T, int>) {
          field = v.as<int>();
        } else if constexpr (std::is_same_v<T, bool>) {
          field = v.as<bool>();
        } else {
          field = v.as<double>();
          if (!std::isfinite(field)) failAt(path, v, key + ": expected a finite number");
        }
      } catch (const YAML::Exception&) {
        failAt(path, v, key + ": expected " +
                          (std::is_same_v<T, int> ? "an integer" : std::is_same_v<T, bool> ? "true or false" : "a number") + ", got '" + v.Scalar() + "'");
      }
    });
    if (found) continue;
    if (key == "first_swing") {
      const std::string s = v.IsScalar() ? v.Scalar() : "";
      if (s == "left") p.first_swing = walker::Foot::Left;
      else if (s == "right") p.first_swing = walker::Foot::Right;
      else failAt(path, v, "first_swing: expected 'left' or 'right'");
    } else if (key == "placement_x" || key == "placement_y") {
      if (!v.IsSequence() || v.size() != 5) failAt(path, v, key + ": expected a list of 5 numbers");
      auto& dst = key == "placement_x" ? p.placement_x : p.placement_y;
      for (int k = 0; k < 5; ++k) {
        try {
          dst[k] = v[k].as<double>();
        } catch (const YAML::Exception&) {
          failAt(path, v[k], key + ": expected a number");
        }
      }
    } else {
      failAt(path, kv.first, std::string("unknown parameter '") + key + "'");
    }
  }
  try {
    walker::validate(p);
  } catch (const walker::ParamError& e) {  // the file's, its field kept
    ConfigError c(path, 0, e.what());
    c.field = e.field;
    throw c;
  }
}

void loadConfig(const std::string& path, walker::WalkerParams& p, std::set<std::string>* keys) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "cannot open the config file");
  std::stringstream ss;
  ss << in.rdbuf();
  applyConfig(ss.str(), path, p, keys);
}

nlohmann::json toJson(const walker::WalkerParams& p) {
  nlohmann::json j;
  walker::forEachParam(p, [&](const char* name, const auto& v) { j[name] = v; });
  j["first_swing"] = std::string(walker::name(p.first_swing));
  j["placement_x"] = std::vector<double>(p.placement_x.data(), p.placement_x.data() + 5);
  j["placement_y"] = std::vector<double>(p.placement_y.data(), p.placement_y.data() + 5);
  return j;
}

void applyConfig(const std::string& text, const std::string& path, walker::WalkerParams& p,
                 std::set<std::string>* keys) {
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw ConfigError(path, e.mark.line + 1, std::string("malformed YAML: ") + e.msg);
    }
    applyConfigNode(root, path, p, keys);
  } catch (const YAML::Exception& e) {  // yaml-cpp's own, with the file and line
    throw ConfigError(path, e.mark.line + 1, e.msg);
  }
}

}  // namespace walksim
