#pragma once
// Running the walksim binary from a test, as a user runs it.
#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace walksim_test {

inline const std::string kBin = WALKSIM_BINARY;
inline const std::string kSrc = WALKSIM_SOURCE_DIR;

// walksim ARGS, its output discarded; its exit code (-1 if it did not exit).
inline int run(const std::string& args) {
  const int rc = std::system((kBin + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace walksim_test
