#pragma once
// Wild sessions, generated from a seed, for property tests over many of them.
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

namespace walksim_test {

// A wild session, as a careless user writes or types one: 40 events 0.05 to 0.5 s apart --
// commands far beyond the limits, stops, and key presses (held, repeated, opposite keys) -- over
// `duration` seconds (events until half a second before its end; at 20 s, 40 of them take about
// 11 s, the rest of the session walks the last command).
inline std::string wildSession(uint64_t seed, double duration = 12.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), gap(0.05, 0.5);
  const char* keys[] = {"up", "down", "left", "right", "space", "i", ",", "j", "l", "u", "o", "m", ".", "k", "J", "L"};
  std::string text = "duration: " + std::to_string(duration) + "\nevents:\n";
  double t = 0;
  for (int k = 0; k < 40 && t < duration - 0.5; ++k, t += gap(rng)) {
    char ev[160];
    const int kind = static_cast<int>(rng() % 4);
    if (kind == 0)
      std::snprintf(ev, sizeof ev, "  - {t: %.3f, set: {vx: %.3f, vy: %.3f, wz: %.3f}}\n", t, 0.6 * u(rng), 0.3 * u(rng), 1.0 * u(rng));
    else if (kind == 1)
      std::snprintf(ev, sizeof ev, "  - {t: %.3f, stop: {}}\n", t);
    else
      std::snprintf(ev, sizeof ev, "  - {t: %.3f, key: {name: \"%s\", hold: %.2f}}\n", t, keys[rng() % 16],
                    kind == 2 ? 0.0 : 0.5 * (1 + u(rng)));
    text += ev;
  }
  return text;
}

}  // namespace walksim_test
