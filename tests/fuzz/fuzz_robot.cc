// libFuzzer harness of the robot-description parser (walker/robot/description_reader.cc): any bytes,
// as a robot YAML beside the shipped URDFs, load into a robot or throw RobotModelError; its
// walker section, if any, sets walker parameters or throws ConfigError.
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "walker/robot/params_reader.h"
#include "walker/robot/description_reader.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
const std::string& robotPath() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("walksim-fuzz-robot-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    for (const char* urdf : {"/assets/robots/walksim_humanoid.urdf", "/tests/assets/mini_biped.urdf"}) {
      const std::filesystem::path from = std::string(WALKSIM_SOURCE_DIR) + urdf, to = dir / from.filename();
      std::filesystem::remove(to);
      std::filesystem::create_symlink(from, to);
    }
    return (dir / "robot.yaml").string();
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = robotPath();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    walksim::loadRobot(path);  // its walker: section too
  } catch (const walker::RobotModelError&) {
  } catch (const walksim::ConfigError&) {
  }
  return 0;
}
