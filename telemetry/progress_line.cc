#include "telemetry/progress_line.h"

#include <unistd.h>

namespace telemetry {
namespace {
constexpr auto kFirst = std::chrono::seconds(1);         // runs shorter than this say nothing
constexpr auto kEvery = std::chrono::milliseconds(200);  // redraw interval
}  // namespace

ProgressLine::ProgressLine(double duration, std::FILE* out)
    : duration_(duration), out_(out), start_(Clock::now()), next_(start_ + kFirst) {}

bool ProgressLine::isTerminal(std::FILE* f) { return isatty(fileno(f)) == 1; }

void ProgressLine::format(char* buf, size_t size, double t, double duration, double wall, int steps) {
  const double rtf = wall > 0 ? t / wall : 0.0;
  if (duration > 0)
    std::snprintf(buf, size, "walksim: t %.1f / %.1f s (%3.0f%%), %.1fx real time, %d steps", t, duration,
                  100.0 * t / duration, rtf, steps);
  else
    std::snprintf(buf, size, "walksim: t %.1f s, %.1fx real time, %d steps", t, rtf, steps);
}

void ProgressLine::onTick(const walksim::Simulation& sim, const walksim::Tick& tick) {
  if (tick.n % 50 != 0) return;  // the clock is read every 50 ticks only
  const Clock::time_point now = Clock::now();
  if (now < next_) return;
  next_ = now + kEvery;
  char line[160];
  format(line, sizeof line, tick.t, duration_, std::chrono::duration<double>(now - start_).count(),
         static_cast<int>(sim.walker().footsteps().size()) - 2);
  std::fprintf(out_, "\r%s\033[K", line);
  std::fflush(out_);
  drawn_ = true;
}

void ProgressLine::onEnd(const walksim::Simulation&) {
  if (drawn_) std::fprintf(out_, "\r\033[K");
  std::fflush(out_);
}

}  // namespace telemetry
