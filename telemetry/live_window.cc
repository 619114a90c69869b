#include "telemetry/live_window.h"

#include <cstdlib>

#include <dlfcn.h>

#include "sim/simulation.h"
#include "telemetry/media.h"

namespace telemetry {
namespace {
const char* kWindow = "walksim";
}

bool LiveWindowSink::hasDisplay() {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) return false;
  // ask the X server itself (libX11, loaded only for this): a DISPLAY may name no server
  void* x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
  if (!x11) return false;
  using Open = void* (*)(const char*);
  using Close = int (*)(void*);
  const auto open = reinterpret_cast<Open>(dlsym(x11, "XOpenDisplay"));
  const auto close = reinterpret_cast<Close>(dlsym(x11, "XCloseDisplay"));
  void* display = open ? open(d) : nullptr;
  if (display && close) close(display);
  dlclose(x11);
  return display != nullptr;
}

LiveWindowSink::LiveWindowSink(const ViewOptions& view, double fps, const walksim::Simulation& sim, int64_t every)
    : RowSink(every),
      renderer_(view, sim.robot() ? &sim.robot()->description() : nullptr, sim.params().foot_length,
                sim.params().foot_width),
      fps_(fps) {
  media();  // a missing module fails here, before the run
}

LiveWindowSink::~LiveWindowSink() { media().closeWindow(kWindow); }

void LiveWindowSink::onRow(const walksim::Simulation& sim) {
  const FrameState& f = sim.record();
  history_.add(f);
  if (f.t < frames_ / fps_ - 1e-9) return;
  walksim::stepsOf(sim, steps_);
  renderer_.draw(f, history_, steps_, image_);
  media().show(kWindow, image_);
  ++frames_;
}

}  // namespace telemetry
