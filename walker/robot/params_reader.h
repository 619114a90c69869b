#pragma once
// Walker parameters from YAML: any field of walker::WalkerParams by name, e.g.
//   N: 32
//   alpha: 1.0
//   first_swing: left
//   placement_x: [-0.28, -0.2, 0, 0.2, 0.28]
// Unknown keys and values out of range are errors naming the file, line and field.
#include <set>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "walker/mpc/input_error.h"
#include "walker/mpc/params.h"

namespace walksim {

struct ConfigError : walker::InputError {  // bad input (walker/mpc/input_error.h): exit 2
  using walker::InputError::InputError;
  const char* kind() const noexcept override { return "config error"; }
};

// Applies the overrides in `path` to p; throws ConfigError. `keys`, if given, receives the
// names of the parameters the file set.
void loadConfig(const std::string& path, walker::WalkerParams& p, std::set<std::string>* keys = nullptr);
void applyConfig(const std::string& text, const std::string& path, walker::WalkerParams& p,
                 std::set<std::string>* keys = nullptr);
// The same from a YAML mapping of parameters read already, e.g. a robot description's `walker:`
// section (errors name `path` and the node's line).
void applyConfigNode(const YAML::Node& node, const std::string& path, walker::WalkerParams& p,
                     std::set<std::string>* keys);

nlohmann::json toJson(const walker::WalkerParams& p);

}  // namespace walksim
