#include "app/terminal.h"

#include "app/signals.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace walksim {

RawTerminal::RawTerminal() {
  if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0)
    throw std::invalid_argument("teleop: standard input is not a terminal (run walksim teleop in one, or script the "
                                "keys as a session's key events and use walksim run)");
  const char* term = std::getenv("TERM");
  out_ = !isatty(STDOUT_FILENO) ? Output::Plain
         : (!term || !*term || std::string(term) == "dumb") ? Output::Dumb
                                                            : Output::Ansi;
  termios raw = saved_;
  raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG | IEXTEN);
  raw.c_iflag &= ~static_cast<tcflag_t>(IXON | ICRNL);
  raw.c_cc[VMIN] = 0;
  raw.c_cc[VTIME] = 0;
  tcsetattr(STDIN_FILENO, TCSANOW, &raw);
}

RawTerminal::~RawTerminal() { tcsetattr(STDIN_FILENO, TCSANOW, &saved_); }

bool RawTerminal::quitRequested() { return StopSignals::received() != 0; }

void RawTerminal::write(const std::string& s) {
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

void RawTerminal::message(const std::string& text) {
  std::string lines;
  for (const char c : text)
    if (c == '\n') lines += out_ == Output::Plain ? "\n" : "\r\n";
    else if (c != '\r') lines += c;
  if (!lines.empty() && lines.back() != '\n') lines += out_ == Output::Plain ? "\n" : "\r\n";
  if (out_ == Output::Ansi && shown_ > 0) lines = "\r\033[K" + lines;
  if (out_ == Output::Dumb && shown_ > 0) lines.insert(0, std::string("\r").append(shown_, ' ').append("\r"));
  shown_ = 0;
  write(lines);
}

void RawTerminal::status(const std::string& line, bool last) {
  switch (out_) {
    case Output::Ansi:
      write("\r" + line + "\033[K" + (last ? "\r\n" : ""));
      break;
    case Output::Dumb:
      write("\r" + line + std::string(shown_ > line.size() ? shown_ - line.size() : 0, ' ') + (last ? "\r\n" : ""));
      break;
    case Output::Plain:
      if (last) write(line + "\n");
      break;
  }
  shown_ = last ? 0 : line.size();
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
