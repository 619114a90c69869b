#include "app/teleop.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>
#include <vector>

#include "walker/robot/params_reader.h"
#include "app/outputs.h"
#include "app/terminal.h"
#include "sim/driver.h"
#include "telemetry/live_window.h"

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;

struct Press {
  double t;
  std::string key;
};

// The recorded keystrokes as a session: replayed by `walksim run`, the same ticks see the
// same presses.
void writeRecord(const std::string& path, const TeleopParams& k, double duration, const std::vector<Press>& presses) {
  Session s;
  s.duration = duration;
  s.teleop = k;
  for (const Press& p : presses) {
    SessionEvent e;
    e.kind = SessionEvent::Kind::Key;
    e.t = p.t;
    e.key = p.key;
    s.events.push_back(e);
  }
  writeSession(path, s, "recorded by walksim teleop: replay with walksim run " + path);
}

// The keyboard as a command source: each tick the keys typed since the last (recorded, for the
// replay), the ramped command, and a push key's push; Esc, Ctrl-C, a signal or the session's
// longest duration end it.
class KeyboardSource : public CommandSource {
 public:
  KeyboardSource(RawTerminal& term, const TeleopParams& p, double dt, double max_duration)
      : term_(term), keys_(p), dt_(dt), max_duration_(max_duration) {}
  void next(double t, const Simulation&, TickCommand& out) override {
    quit_ = RawTerminal::quitRequested() || t > max_duration_;
    for (const std::string& k : term_.keys()) {
      if (k == "escape" || k == "ctrl-c") quit_ = true;
      else if (k == "h") term_.message(keys_.help());
      else if (keys_.knows(k)) {
        keys_.press(k);
        presses_.push_back({t, k});
      }
    }
    out.velocity = keys_.step(dt_);
    for (PushCommand p; keys_.takePush(p);) out.pushes.push_back(p);
  }
  bool done() const override { return quit_; }
  std::string help() const { return keys_.help(); }
  const std::vector<Press>& presses() const { return presses_; }

 private:
  RawTerminal& term_;
  KeyTeleop keys_;
  const double dt_, max_duration_;
  bool quit_ = false;
  std::vector<Press> presses_;
};

std::string statusLine(const Simulation& sim, bool behind, double wall) {
  const walker::VelocityCommand& c = sim.command();
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "t %6.1f s  ref vx %+.2f vy %+.2f wz %+.2f", sim.last().t, c.vx, c.vy, c.wz);
  if (sim.physics()) {
    const Measurement& m = sim.measured();
    // in the measured trunk's heading frame, like the reference
    const Eigen::Vector2d v = walker::rot2(yawOf(m.trunk.linear())).transpose() * m.com_vel.head<2>();
    n += std::snprintf(buf + n, sizeof buf - n, "  meas vx %+.2f vy %+.2f", v.x(), v.y());
  }
  std::snprintf(buf + n, sizeof buf - n, "  %s  %d steps  %.2fx real time%s%s", walker::name(sim.reference().phase).data(),
                static_cast<int>(sim.walker().footsteps().size()) - 2, wall > 0 ? sim.last().t / wall : 0.0,
                behind ? " (cannot keep up)" : "", sim.fallen() ? "  FALLEN" : "");
  return buf;
}

}  // namespace

int runTeleop(TeleopOptions opt) {
  const auto started = Clock::now();
  if (opt.live && !telemetry::LiveWindowSink::hasDisplay())
    throw std::invalid_argument(std::string("--live: no display to open a window on (") +
                                (std::getenv("DISPLAY") ? "DISPLAY names no X server that answers" : "DISPLAY is not set") +
                                "); --video FILE.mp4 records the same view headlessly");
  WalkerSetup setup = readWalkerSetup(opt.run);
  for (const auto& w : setup.warnings) std::fprintf(stderr, "walksim: warning: %s\n", w.c_str());
  const int64_t every = traceEvery(opt.run.trace_rate, setup.params.control_dt);
  const std::filesystem::path dir = opt.run.out_dir.empty() ? std::filesystem::path("out/teleop") : std::filesystem::path(opt.run.out_dir);
  RawTerminal term;  // before any output: no terminal, nothing written
  const OutputFolder folder = makeOutputFolder(dir);
  Simulation sim(simulatedRobot(setup, opt.run), setup.params, simulationOptions(opt.run));
  OutputOptions oo{dir, "teleop", every, opt.run.plots, opt.run.video, opt.run.dump_qp, false, 0.0};
  Session none;
  none.name = "teleop";
  none.teleop = opt.keys;
  Outputs out(oo, sim, {{"session", toJson(none)}, {"params", toJson(setup.params)}, {"params_source", setup.sources}, {"warnings", setup.warnings}}, started);
  std::unique_ptr<telemetry::LiveWindowSink> live;
  if (opt.live) out.sinks().add(*(live = std::make_unique<telemetry::LiveWindowSink>(opt.run.video.view, opt.run.video.fps, sim, every)));

  KeyboardSource keys(term, opt.keys, setup.params.control_dt, opt.max_duration);
  term.message("walksim teleop: " + keys.help());
  auto next_status = Clock::now();
  DriveOptions d;
  d.real_time = true;
  d.after_tick = [&](const Simulation& s, bool behind) {
    const auto now = Clock::now();
    if (now < next_status) return;
    term.status(statusLine(s, behind, std::chrono::duration<double>(now - started).count()));
    next_status = now + std::chrono::milliseconds(100);
  };
  drive(sim, keys, out.sinks(), d);
  term.status(statusLine(sim, false, std::chrono::duration<double>(Clock::now() - started).count()), true);
  out.end(sim);
  if (!opt.record.empty()) writeRecord(opt.record, opt.keys, sim.last().t, keys.presses());
  return exitCode(sim, 0);  // a signal is one way of quitting a teleop session
}

}  // namespace walksim
