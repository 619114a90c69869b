// libFuzzer harness of the walker-parameter config parser (walker/robot/params_reader.cc): any bytes give
// parameters that validate, or throw ConfigError naming the file.
#include <cstdint>

#include "walker/robot/params_reader.h"
#include "tests/fuzz/fuzz_input.h"
#include "walker/mpc/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using walksim::fuzz::finding;
  walker::WalkerParams p;
  try {
    walksim::applyConfig(walksim::fuzz::text(data, size), "fuzz.yaml", p);
  } catch (const walksim::ConfigError& e) {
    if (std::string(e.what()).rfind("fuzz.yaml", 0) != 0) finding("error without the file name", e.what());
    return 0;
  }
  try {
    walker::validate(p);
  } catch (const std::invalid_argument& e) {
    finding("accepted parameters that do not validate", e.what());
  }
  return 0;
}
