#pragma once
// What every parser harness shares: the bytes as text, and the rule that bad input may only
// ever end in the parser's own error (the exit-2 errors of `walksim`), never in a crash, a
// hang, another exception or a value that breaks a promise of the parser.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace walksim::fuzz {

inline std::string text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

[[noreturn]] inline void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "FINDING: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace walksim::fuzz
