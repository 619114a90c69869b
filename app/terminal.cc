#include "app/terminal.h"

#include "app/signals.h"

#include <csignal>
#include <cstdio>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace walksim {

RawTerminal::RawTerminal() {
  if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0)
    throw std::invalid_argument("teleop: standard input is not a terminal (run walksim teleop in one, or script the "
                                "keys as a session's key events and use walksim run)");
  termios raw = saved_;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG | IEXTEN);
  raw.c_iflag &= ~static_cast<tcflag_t>(IXON | ICRNL);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  tcsetattr(STDIN_FILENO, TCSANOW, &raw);
}

RawTerminal::~RawTerminal() { tcsetattr(STDIN_FILENO, TCSANOW, &saved_); }

bool RawTerminal::quitRequested() { return StopSignals::received() != 0; }

void RawTerminal::print(const std::string& s) {
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

std::vector<std::string> RawTerminal::keys() {
  char buf[64];
  ssize_t n;
  while ((n = read(STDIN_FILENO, buf, sizeof buf)) > 0) pending_.append(buf, static_cast<size_t>(n));
  std::vector<std::string> out;
  size_t i = 0;
  while (i < pending_.size()) {
    const unsigned char c = pending_[i];
    if (c == 0x1b) {
      if (i + 1 == pending_.size()) {  // a lone Esc
        out.push_back("escape");
        ++i;
        continue;
      }
      if (pending_[i + 1] == '[' || pending_[i + 1] == 'O') {
        if (i + 2 >= pending_.size()) break;  // the rest comes with the next read
        const char k = pending_[i + 2];
        const char* name = k == 'A' ? "up" : k == 'B' ? "down" : k == 'C' ? "right" : k == 'D' ? "left" : nullptr;
        if (name) out.push_back(name);
        i += 3;
        continue;
      }
      out.push_back("escape");
      ++i;
      continue;
    }
    if (c == 0x03) out.push_back("ctrl-c");
    else if (c == ' ') out.push_back("space");
    else if (c >= 0x21 && c < 0x7f) out.push_back(std::string(1, static_cast<char>(c)));
    ++i;
  }
  pending_.erase(0, i);
  return out;
}

}  // namespace walksim
