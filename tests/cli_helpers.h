#pragma once
// Running the walksim binary from a test, as a user runs it.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <sys/wait.h>
#include <unistd.h>

namespace walksim_test {

inline const std::string kBin = WALKSIM_BINARY;
inline const std::string kSrc = WALKSIM_SOURCE_DIR;

// walksim ARGS, its output discarded; its exit code (-1 if it did not exit).
inline int run(const std::string& args) {
  const int rc = std::system((kBin + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// walksim ARGS: its exit code and what it wrote on stderr (stdout too with `and_stdout`).
inline std::pair<int, std::string> runCapturing(const std::string& args, bool and_stdout = false) {
  const auto f = std::filesystem::temp_directory_path() / ("walksim-captured-" + std::to_string(::getpid()));
  const int rc = std::system((kBin + " " + args + (and_stdout ? " > " + f.string() + " 2>&1" : " 2> " + f.string() + " > /dev/null")).c_str());
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::remove(f);
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

// A fresh, empty folder of this test process: /tmp/walksim-NAME-PID.
inline std::filesystem::path tempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("walksim-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace walksim_test
