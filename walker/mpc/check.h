#pragma once
// What must never happen, whatever the input: a bug. WALKSIM_CHECK(cond, what) throws an
// InvariantError naming the file and line; `walksim` exits 70 on it (bad input is exit 2).
#include <stdexcept>
#include <string>

namespace walker {

struct InvariantError : std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace walker

#define WALKSIM_CHECK(cond, what)                                                                         \
  do {                                                                                                    \
    if (!(cond))                                                                                          \
      throw ::walker::InvariantError(std::string(__FILE__) + ":" + std::to_string(__LINE__) + ": " + (what)); \
  } while (0)
