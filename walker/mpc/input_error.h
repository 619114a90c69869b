#pragma once
// Bad input, whichever way it came in: a file (session, config, robot description, URDF, mesh,
// sweep spec, trace) or a value of the command line. One type for all of it, which `walksim`
// answers with exit 2 and its message: the message names where -- the file and line, or the
// field -- and what was expected. A bug is not bad input: an InvariantError (walker/mpc/check.h),
// exit 70.
#include <stdexcept>
#include <string>

namespace walker {

struct InputError : std::invalid_argument {
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
  // "FILE:LINE: MESSAGE" (LINE 0: no line), the file and line kept
  InputError(const std::string& file, int line, const std::string& message)
      : std::invalid_argument(located(file, line, message)), file(file), line(line) {}
  // What the input was, said before the message ("session error", ...); empty: nothing said.
  virtual const char* kind() const noexcept { return ""; }

  std::string file;   // the file at fault, where the thrower knows it
  int line = 0;       // its 1-based line; 0: not known
  std::string field;  // the field, parameter or option at fault; empty: not known

 private:
  static std::string located(const std::string& file, int line, const std::string& message) {
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    return s.append(": ").append(message);
  }
};

// A parameter out of its range: `field` is its name, the message names it and what was expected.
struct ParamError : InputError {
  ParamError(const std::string& name, const std::string& expected)
      : InputError("parameter '" + name + "': expected " + expected) {
    field = name;
  }
};

// An option's value refused by a library, which does not know the command line: `field` is
// the option's name as the library says it (e.g. "video size"), `value` what it was given. The
// command line names its flag instead (app/main.cc); the message is "FIELD VALUE: EXPECTED".
struct OptionError : InputError {
  OptionError(const std::string& name, const std::string& given, const std::string& expected)
      : InputError(name + (given.empty() ? "" : " " + given) + ": " + expected), value(given), expected(expected) {
    field = name;
  }
  std::string value, expected;
};

}  // namespace walker
