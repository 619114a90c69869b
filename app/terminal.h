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
  // How standard output shows the status line: redrawn in place with ANSI erase codes, redrawn
  // with spaces only (TERM=dumb or unset), or -- output redirected to a file or a pipe -- as
  // plain lines, without a carriage return or an escape code.
  enum class Output { Ansi, Dumb, Plain };
  // A message on lines of its own (each ending "\r\n" as raw mode wants, "\n" in a file),
  // after clearing the status line.
  void message(const std::string& text);
  // Redraws the status line; `last`: the final one, ended by a new line. Into a file only the
  // final one is written (a line every 100 ms would fill a log with them).
  void status(const std::string& line, bool last = false);
  // SIGINT or SIGTERM arrived.
  static bool quitRequested();

 private:
  StopSignals signals_;  // SIGINT, SIGTERM: a request to quit
  termios saved_{};
  std::string pending_;  // bytes of an escape sequence split across reads
  Output out_ = Output::Plain;
  size_t shown_ = 0;     // length of the status line now shown (Dumb: what spaces must cover)
  void write(const std::string& s);
};

}  // namespace walksim
