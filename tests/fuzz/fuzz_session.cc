// libFuzzer harness of the session parser (app/session.cc): any bytes parse into a session
// whose every number is finite and in range, or throw SessionError naming the file.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "app/session.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using walksim::fuzz::finding;
  try {
    const walksim::Session s = walksim::parseSession(walksim::fuzz::text(data, size), "fuzz.yaml");
    if (!(s.duration > 0) || !std::isfinite(s.duration)) finding("duration", std::to_string(s.duration));
    double last = -1;
    for (const auto& e : s.events) {
      if (!std::isfinite(e.t) || e.t < 0 || e.t < last) finding("event time", std::to_string(e.t));
      last = e.t;
      for (const auto& v : {e.vx, e.vy, e.wz})
        if (v && !std::isfinite(*v)) finding("event command", std::to_string(*v));
      for (double f : e.force)
        if (!std::isfinite(f)) finding("push force", std::to_string(f));
    }
    // the player steps through it without trouble
    walksim::SessionPlayer player(s, 0.001);
    const int64_t ticks = std::min<int64_t>(std::llround(s.duration / 0.001), 20000);
    for (int64_t n = 0; n <= ticks; ++n) {
      const walker::VelocityCommand& c = player.commandAt(n * 0.001);
      if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.wz)) finding("played command", "non-finite");
      while (player.nextPush(n * 0.001)) {
      }
    }
  } catch (const walksim::SessionError& e) {
    if (std::string(e.what()).rfind("fuzz.yaml", 0) != 0) finding("error without the file name", e.what());
  }
  return 0;
}
