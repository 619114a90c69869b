#pragma once
// The teleoperator's terminal in raw mode: key presses read without waiting, nothing echoed,
// Ctrl-C arriving as a key. The terminal's own mode comes back when this goes out of scope,
// whatever ends the session (a quit, a fall, an exception), and SIGINT or SIGTERM from
// outside only ask the session to end (quitRequested), so that it ends the same clean way.
#include <string>
#include <vector>

#include <termios.h>

#include "app/signals.h"

namespace walksim {

class RawTerminal {
 public:
  // Throws std::invalid_argument when standard input is not a terminal.
  RawTerminal();
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

  // The keys pressed since the last call, by name: up, down, left, right, space, escape,
  // ctrl-c, or the character itself.
  std::vector<std::string> keys();
  // Writes to the terminal (in raw mode a new line is "\r\n").
  void print(const std::string& s);
  // SIGINT or SIGTERM arrived.
  static bool quitRequested();

 private:
  StopSignals signals_;  // SIGINT, SIGTERM: a request to quit
  termios saved_{};
  std::string pending_;  // bytes of an escape sequence split across reads
};

}  // namespace walksim
