#include "app/serve.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "app/console_files.h"
#include "app/outputs.h"
#include "app/serve_api.h"
#include "app/session.h"
#include "app/signals.h"
#include "app/web_server.h"
#include "sim/driver.h"
#include "telemetry/media.h"
#include "telemetry/render/frame_renderer.h"
#include "walker/mpc/reference_limits.h"
#include "walker/robot/params_reader.h"

namespace walksim {
namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;
using Text = std::shared_ptr<const std::string>;

Text text(const json& j) {
  return std::make_shared<const std::string>(j.dump(-1, ' ', false, json::error_handler_t::replace));
}

double epochMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// What the network thread hands the simulation: a connection opened or closed, or a message
// that passed every check.
struct Inbound {
  enum class Kind { Open, Close, Message } kind = Kind::Message;
  int client = 0;
  api::ClientMessage msg;
  Clock::time_point at;
  std::string peer;
};

// The network thread's side of the door: each message of each connection rate-limited
// (a token bucket), parsed and checked (app/serve_api.h); refused ones answered with an error
// there and then, the rest queued for the simulation's next tick.
class Door : public web::Handler {
 public:
  Door(const api::Limits& limits, double rate) : limits_(limits), rate_(rate) {}
  void attach(web::WebServer& server) { server_ = &server; }

  void onOpen(int client, const std::string& peer) override {
    buckets_[client] = {2 * rate_, Clock::now(), {}, 0};
    Inbound in;
    in.kind = Inbound::Kind::Open;
    in.client = client;
    in.at = Clock::now();
    in.peer = peer;
    push(std::move(in));
  }
  void onClose(int client) override {
    buckets_.erase(client);
    Inbound in;
    in.kind = Inbound::Kind::Close;
    in.client = client;
    in.at = Clock::now();
    push(std::move(in));
  }
  void onMessage(int client, std::string_view data, bool is_text) override {
    const auto now = Clock::now();
    ++messages;
    Bucket& b = buckets_[client];
    b.tokens = std::min(2 * rate_, b.tokens + rate_ * std::chrono::duration<double>(now - b.filled).count());
    b.filled = now;
    if (b.tokens < 1.0) {  // a flood: dropped, and said so at most ten times a second
      ++rate_limited;
      ++b.dropped;
      if (now - b.last_said > std::chrono::milliseconds(100)) {
        error(client, "rate limit: " + std::to_string(b.dropped) + " messages dropped (at most " +
                          std::to_string(static_cast<int>(rate_)) + " a second are taken)", "rate");
        b.dropped = 0;
        b.last_said = now;
      }
      return;
    }
    b.tokens -= 1.0;
    if (!is_text) return refuse(client, "binary messages are not understood: send JSON text", "message");
    api::ClientMessage m;
    const std::string why = api::parse(data, limits_, m);
    if (!why.empty()) return refuse(client, why, aboutOf(why));
    Inbound in;
    in.client = client;
    in.msg = std::move(m);
    in.at = now;
    push(std::move(in));
  }

  // The simulation thread: what came since the last call (out's storage is reused).
  void take(std::vector<Inbound>& out) {
    out.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(out, inbox_);
  }
  void error(int client, const std::string& what, const std::string& about) {
    if (server_) server_->send(client, std::make_shared<const std::string>(api::errorMessage(what, about)));
  }

  std::atomic<uint64_t> messages{0}, refused{0}, rate_limited{0};

 private:
  struct Bucket {
    double tokens = 0;
    Clock::time_point filled, last_said;
    uint64_t dropped = 0;
  };
  void refuse(int client, const std::string& why, const std::string& about) {
    ++refused;
    error(client, why, about);
  }
  static std::string aboutOf(const std::string& why) {
    for (const char* t : {"command", "key", "push", "stop", "subscribe", "heartbeat"})
      if (why.rfind(std::string(t) + ":", 0) == 0) return t;
    return "message";
  }
  void push(Inbound&& in) {
    std::lock_guard<std::mutex> lock(mutex_);
    inbox_.push_back(std::move(in));
  }

  api::Limits limits_;
  double rate_;
  web::WebServer* server_ = nullptr;
  std::map<int, Bucket> buckets_;  // network thread only
  std::mutex mutex_;
  std::vector<Inbound> inbox_;
};

json vec(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The frames of the clients that asked for them, drawn and JPEG-encoded on a thread of its
// own so that the simulation keeps its ticks: the simulation hands over a copy of the tick's
// record when the thread is free, and skips the frame when it is not (a frame is never queued).
class FrameWorker {
 public:
  FrameWorker(const telemetry::ViewOptions& view, const Simulation& sim, int quality, web::WebServer& server)
      : view_(view), robot_(sim.robot() ? &sim.robot()->description() : nullptr), foot_length_(sim.params().foot_length),
        foot_width_(sim.params().foot_width), quality_(quality), server_(server), thread_([this] { run(); }) {}
  ~FrameWorker() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }

  // The simulation thread: this tick's frame for these clients, unless one is still drawn.
  void offer(const Simulation& sim, const telemetry::TimingsSink& timings, const std::vector<int>& to) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (busy_) {
        ++skipped_;
        return;
      }
      frame_ = sim.record();
      frame_.qp_us = timings.qpMicroseconds();
      frame_.realtime_factor = timings.realtimeFactor();
      stepsOf(sim, steps_);
      to_ = to;
      busy_ = true;
    }
    wake_.notify_all();
  }

  json stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {{"frames_rendered", frames_},
            {"frames_skipped_busy", skipped_},
            {"frame_render_ms_mean", frames_ ? render_ms_ / frames_ : NAN},
            {"frame_encode_ms_mean", frames_ ? encode_ms_ / frames_ : NAN},
            {"renderer_error", error_}};
  }

 private:
  void run() {
    std::unique_ptr<telemetry::FrameRenderer> renderer;
    cv::Mat image;
    std::vector<unsigned char> jpeg;
    for (;;) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || busy_; });
      if (stop_) return;
      lock.unlock();  // frame_, steps_ and to_ are this thread's while busy_
      const auto t0 = Clock::now();
      try {
        if (!renderer) renderer = std::make_unique<telemetry::FrameRenderer>(view_, robot_, foot_length_, foot_width_);
        history_.add(frame_);
        renderer->draw(frame_, history_, steps_, image);
      } catch (const std::exception& e) {  // no EGL here: say so once, and stop drawing
        lock.lock();
        error_ = e.what();
        continue;  // busy_ stays: nothing more is offered
      }
      const auto t1 = Clock::now();
      const bool encoded = telemetry::media().encodeJpeg(image, quality_, jpeg);
      const auto t2 = Clock::now();
      if (encoded) {
        const Text bytes = std::make_shared<const std::string>(jpeg.begin(), jpeg.end());
        const Text announce = text({{"type", "frame"}, {"t", frame_.t}, {"seq", frames_ + 1}, {"wall_ms", epochMs()},
                                    {"bytes", jpeg.size()}, {"width", image.cols}, {"height", image.rows}});
        for (const int id : to_) server_.sendFrame(id, announce, bytes);
      }
      lock.lock();
      ++frames_;
      render_ms_ += std::chrono::duration<double, std::milli>(t1 - t0).count();
      encode_ms_ += std::chrono::duration<double, std::milli>(t2 - t1).count();
      busy_ = false;
    }
  }

  const telemetry::ViewOptions view_;
  const RobotDescription* robot_;
  const double foot_length_, foot_width_;
  const int quality_;
  web::WebServer& server_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool busy_ = false, stop_ = false;
  FrameState frame_;
  telemetry::FrameHistory history_;
  std::vector<FrameStep> steps_;
  std::vector<int> to_;
  int64_t frames_ = 0, skipped_ = 0;
  double render_ms_ = 0, encode_ms_ = 0;
  std::string error_;
  std::thread thread_;  // last: started once the rest is built
};

// The simulation thread's side: the command source of drive() (the driver's messages become
// events of the live session, played by a SessionPlayer as a replay will play them) and a
// sink that tells the clients what happened (states, frames, events).
class Console : public CommandSource, public Sink {
 public:
  Console(Door& door, web::WebServer& server, Session& live, const ServeOptions& o, const Simulation& sim,
          const telemetry::TimingsSink& timings)
      : door_(door), server_(server), live_(live), player_(live, sim.params().control_dt), dt_(sim.params().control_dt),
        o_(o), timings_(timings) {
    inbox_.reserve(256);
    telemetry::parseVideoSize(o.stream_size, view_.width, view_.height);
    view_.camera = "follow";
  }

  void start(Clock::time_point t0) { t0_ = t0; }

  void next(double t, const Simulation& sim, TickCommand& out) override {
    door_.take(inbox_);
    const auto now = Clock::now();
    for (Inbound& in : inbox_) {
      if (in.kind == Inbound::Kind::Open) opened(in, sim);
      else if (in.kind == Inbound::Kind::Close) closed(in.client, t);
      else handle(in, t);
    }
    if (driver_ >= 0 && now - heard_ > std::chrono::duration<double>(o_.deadman)) {
      addEvent(commandEvent(t, 0, 0, 0));
      ++deadman_stops_;
      broadcast({{"type", "event"}, {"event", "deadman"}, {"t", t}, {"client", driver_},
                 {"why", "the driver was silent " + std::to_string(o_.deadman) + " s: the command goes to zero"}});
      driver_ = -1;
    }
    player_.next(t, sim, out);
  }

  void onTick(const Simulation& sim, const Tick& tick) override {
    // latency: from the tick a message arrived in to the tick the walker's command changed,
    // and on to the MPC sample that planned with it
    const walker::VelocityCommand planned = sim.walker().plannedCommand();
    if (pending_ >= 0) {
      if (differ(sim.command(), last_cmd_)) {
        command_latency_.add(tick.n - pending_);
        planning_ = pending_;
      }
      pending_ = -1;
    }
    if (planning_ >= 0 && differ(planned, last_planned_)) {
      plan_latency_.add(tick.n - planning_);
      planning_ = -1;
    }
    last_planned_ = planned;
    last_cmd_ = sim.command();
    if (tick.landed > 0) {
      stepsOf(sim, steps_);
      const FrameStep& s = steps_.back();
      broadcast({{"type", "event"}, {"event", "step"}, {"t", tick.t}, {"foot", s.left ? "left" : "right"},
                 {"x", s.x}, {"y", s.y}, {"yaw", s.yaw}, {"steps", static_cast<int>(steps_.size()) - 2}});
    }
    if (tick.fell) broadcast({{"type", "event"}, {"event", "fall"}, {"t", tick.t}});
    bool state_due = false, frame_due = false;
    for (auto& [id, c] : clients_) {
      state_due = state_due || (c.state_hz > 0 && tick.t >= c.next_state - 1e-9);
      frame_due = frame_due || (c.frames && tick.t >= c.next_frame - 1e-9);
    }
    if (state_due) sendState(sim, tick);
    if (frame_due) sendFrame(sim, tick);
  }

  void onEnd(const Simulation& sim) override {
    broadcast({{"type", "event"}, {"event", "end"}, {"t", sim.last().t}, {"fallen", sim.fallen()}});
  }

  void report(json& summary) const override {
    const web::SendStats s = server_.stats();
    summary["serve"] = {
        {"clients", clients_seen_},
        {"clients_at_once", clients_most_},
        {"messages", door_.messages.load()},
        {"refused", door_.refused.load()},
        {"rate_limited", door_.rate_limited.load()},
        {"driver_events", driver_events_},
        {"deadman_stops", deadman_stops_},
        {"command_latency_ticks", command_latency_.summary()},
        {"mpc_latency_ticks", plan_latency_.summary()},
        {"states_sent", s.texts},
        {"states_dropped", s.texts_dropped},
        {"frames_sent", s.frames},
        {"frames_dropped", s.frames_dropped},
        {"bytes_sent", s.bytes},
        {"realtime_factor", realtime_factor_},
        {"late_ticks", late_ticks_},
        {"worst_lateness_ms", worst_late_ms_},
    };
    if (frames_) summary["serve"].update(frames_->stats());
  }

  // After every tick: how late it finished against its wall-clock due time.
  void paced(const Simulation& sim) {
    const double wall = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double late = wall - (sim.last().n + 1) * sim.params().control_dt;
    realtime_factor_ = (sim.last().n + 1) * sim.params().control_dt / wall;
    if (late > sim.params().control_dt) ++late_ticks_;
    worst_late_ms_ = std::max(worst_late_ms_, 1e3 * late);
  }

 private:
  struct Client {
    std::string peer;
    double state_hz = 0, next_state = 0, frame_hz = 30, next_frame = 0;
    bool frames = false;
  };

  void opened(const Inbound& in, const Simulation& sim) {
    clients_[in.client].peer = in.peer;
    ++clients_seen_;
    clients_most_ = std::max<int>(clients_most_, static_cast<int>(clients_.size()));
    const TeleopParams& k = live_.teleop;
    const walker::ReferenceLimits lim = walker::ReferenceLimits::of(sim.params());
    server_.send(in.client, text({{"type", "hello"},
                                  {"client", in.client},
                                  {"driver", driver_ >= 0 ? json(driver_) : json()},
                                  {"keys", k.keys},
                                  {"help", KeyTeleop(k).help()},
                                  {"limits", {{"vx_forward", std::min(k.max_vx, lim.vx_forward)},
                                              {"vx_backward", std::min(0.5 * k.max_vx, lim.vx_backward)},
                                              {"vy", std::min(k.max_vy, lim.vy)},
                                              {"wz", std::min(k.max_wz, lim.wz)}}},
                                  {"deadman", o_.deadman},
                                  {"control_dt", sim.params().control_dt},
                                  {"robot", sim.robot() ? std::filesystem::path(sim.robot()->description().path).stem().string() : "none (open loop)"},
                                  {"t", sim.nextTime()}}));
  }

  void closed(int client, double t) {
    clients_.erase(client);
    if (client != driver_) return;
    addEvent(commandEvent(t, 0, 0, 0));
    broadcast({{"type", "event"}, {"event", "driver"}, {"t", t}, {"client", json()},
               {"why", "the driver left: the command goes to zero"}});
    driver_ = -1;
  }

  void handle(const Inbound& in, double t) {
    const api::ClientMessage& m = in.msg;
    const auto c = clients_.find(in.client);
    if (c == clients_.end()) return;  // closed meanwhile
    using Type = api::ClientMessage::Type;
    if (m.type == Type::Subscribe) {
      c->second.state_hz = m.state_hz;
      c->second.next_state = t;
      c->second.frames = m.frames;
      c->second.frame_hz = m.frame_hz;
      c->second.next_frame = t;
      return;
    }
    if (m.type == Type::Heartbeat) {
      if (in.client == driver_) heard_ = std::max(heard_, in.at);
      return;
    }
    if (driver_ < 0) {
      driver_ = in.client;
      ++driver_events_;
      broadcast({{"type", "event"}, {"event", "driver"}, {"t", t}, {"client", driver_}});
    }
    if (driver_ != in.client) {
      door_.error(in.client, std::string(api::name(m.type)) + ": client " + std::to_string(driver_) +
                                 " drives; this one watches until it leaves", api::name(m.type));
      return;
    }
    heard_ = std::max(heard_, in.at);
    SessionEvent e;
    e.t = t;
    if (m.type == Type::Command) {
      e = commandEvent(t, m.vx, m.vy, m.wz);
    } else if (m.type == Type::Key) {
      e.kind = SessionEvent::Kind::Key;
      e.key = m.key;
    } else if (m.type == Type::Stop) {
      e.kind = SessionEvent::Kind::Stop;
    } else {  // a push, in the robot's heading frame
      e.kind = SessionEvent::Kind::Push;
      const double a = m.direction_deg * M_PI / 180.0;
      e.force = {m.force * std::cos(a), m.force * std::sin(a), 0.0};
      e.heading_frame = true;
      e.push_duration = m.duration;
      broadcast({{"type", "event"}, {"event", "push"}, {"t", t}, {"force", m.force}, {"direction", m.direction_deg},
                 {"duration", m.duration}, {"impulse", m.force * m.duration}});
    }
    // the tick this message could first have acted on: the one being computed when it came
    const int64_t arrived = static_cast<int64_t>(std::chrono::duration<double>(in.at - t0_).count() / dt());
    if (pending_ < 0 && m.type != Type::Push) pending_ = std::max<int64_t>(0, arrived);
    addEvent(e);
  }

  double dt() const { return dt_; }

  static SessionEvent commandEvent(double t, double vx, double vy, double wz) {
    SessionEvent e;
    e.kind = SessionEvent::Kind::Command;
    e.t = t;
    e.vx = vx;
    e.vy = vy;
    e.wz = wz;
    return e;
  }
  // Into the live session after every event of this tick so far: the player acts on it this
  // tick, and a replay of the recorded session in the same order.
  void addEvent(const SessionEvent& e) {
    auto& ev = live_.events;
    const auto at = std::upper_bound(ev.begin(), ev.end(), e.t + 1e-9,
                                     [](double t, const SessionEvent& x) { return t < x.t; });
    ev.insert(at, e);
  }

  void broadcast(const json& j) {
    const Text m = text(j);
    for (const auto& [id, c] : clients_) server_.send(id, m);
  }

  void sendState(const Simulation& sim, const Tick& tick) {
    const FrameState& f = sim.record();
    json feet = json::array(), next = json::array();
    for (const FrameFoot& s : f.foot) feet.push_back({{"x", s.x}, {"y", s.y}, {"z", s.z}, {"yaw", s.yaw}, {"contact", s.contact}});
    for (int k = 0; k < f.next_count; ++k)
      next.push_back({{"foot", f.next[k].left ? "left" : "right"}, {"x", f.next[k].x}, {"y", f.next[k].y},
                      {"yaw", f.next[k].yaw}, {"t", f.next[k].t_touchdown}});
    const double wall = std::chrono::duration<double>(Clock::now() - t0_).count();
    json j = {{"type", "state"},
              {"t", tick.t},
              {"tick", tick.n},
              {"phase", walker::name(f.phase)},
              {"ref", vec(f.ref)},
              {"walk", vec(f.walk)},
              {"com", vec(f.com)},
              {"com_vel", vec(f.com_vel)},
              {"cop", vec(f.cop)},
              {"trunk_yaw", f.trunk_yaw},
              {"feet", feet},
              {"next_steps", next},
              {"qp_us", timings_.qpMicroseconds()},
              {"qp_iters", f.qp_iters},
              {"qp_status", f.qp_status},
              {"realtime_factor", wall > 0 ? (tick.t + sim.params().control_dt) / wall : NAN},
              {"fallen", f.fallen},
              {"driver", driver_ >= 0 ? json(driver_) : json()},
              {"clients", clients_.size()},
              {"wall_ms", epochMs()}};
    if (f.measured) {
      // the measured CoM velocity in the measured trunk's heading frame, as the reference is
      const Eigen::Vector2d v = walker::rot2(f.meas_trunk_yaw).transpose() * f.meas_com_vel;
      json soles = json::array();
      for (const auto& s : f.meas_sole) soles.push_back({s[0], s[1], s[2], s[3]});
      j["measured"] = {{"com", vec(f.meas_com)},
                       {"com_vel", vec(f.meas_com_vel)},
                       {"velocity", vec(v)},
                       {"cop", vec(f.meas_cop)},
                       {"trunk_rpy", {f.meas_trunk_roll, f.meas_trunk_pitch, f.meas_trunk_yaw}},
                       {"soles", soles},
                       {"fz", {f.contact_fz[0], f.contact_fz[1]}}};
    }
    const Text m = text(j);
    for (auto& [id, c] : clients_) {
      if (!(c.state_hz > 0 && tick.t >= c.next_state - 1e-9)) continue;
      server_.send(id, m, true);
      c.next_state = std::max(c.next_state + 1.0 / c.state_hz, tick.t);
    }
  }

  void sendFrame(const Simulation& sim, const Tick& tick) {
    if (!frames_) frames_ = std::make_unique<FrameWorker>(view_, sim, o_.jpeg_quality, server_);
    frame_to_.clear();
    for (auto& [id, c] : clients_) {
      if (!(c.frames && tick.t >= c.next_frame - 1e-9)) continue;
      frame_to_.push_back(id);
      c.next_frame = std::max(c.next_frame + 1.0 / c.frame_hz, tick.t);
    }
    frames_->offer(sim, timings_, frame_to_);
  }

  Door& door_;
  web::WebServer& server_;
  Session& live_;
  SessionPlayer player_;
  const double dt_;
  const ServeOptions& o_;
  const telemetry::TimingsSink& timings_;
  std::vector<Inbound> inbox_;
  std::map<int, Client> clients_;
  int driver_ = -1;
  Clock::time_point heard_, t0_ = Clock::now();
  // command latency [ticks]: the tick a message arrived in (-1: none waits)
  struct Latency {
    int64_t n = 0, sum = 0, max = 0;
    void add(int64_t ticks) {
      ++n;
      sum += ticks;
      max = std::max(max, ticks);
    }
    json summary() const { return {{"mean", n ? static_cast<double>(sum) / n : NAN}, {"max", max}, {"count", n}}; }
  };
  static bool differ(const walker::VelocityCommand& a, const walker::VelocityCommand& b) {
    return a.vx != b.vx || a.vy != b.vy || a.wz != b.wz;
  }
  int64_t pending_ = -1, planning_ = -1;
  Latency command_latency_, plan_latency_;
  walker::VelocityCommand last_cmd_, last_planned_;
  // frames
  telemetry::ViewOptions view_;
  std::unique_ptr<FrameWorker> frames_;
  std::vector<int> frame_to_;
  std::vector<FrameStep> steps_;
  // statistics
  int clients_seen_ = 0, clients_most_ = 0, driver_events_ = 0, deadman_stops_ = 0;
  int64_t late_ticks_ = 0;
  double worst_late_ms_ = 0, realtime_factor_ = NAN;
};

// ADDR:PORT, [IPv6]:PORT.
void parseListen(const std::string& s, std::string& addr, uint16_t& port) {
  const size_t colon = s.rfind(':');
  const std::string bad = "--listen " + s + ": expected ADDRESS:PORT, e.g. 127.0.0.1:8080 (port 0: any free one)";
  if (colon == std::string::npos || colon == 0) throw std::invalid_argument(bad);
  addr = s.substr(0, colon);
  if (addr.size() > 2 && addr.front() == '[' && addr.back() == ']') addr = addr.substr(1, addr.size() - 2);
  const std::string p = s.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos || std::stoi(p) > 65535)
    throw std::invalid_argument(bad);
  port = static_cast<uint16_t>(std::stoi(p));
}

std::string makeToken() {
  std::random_device rd;
  char buf[33];
  for (int i = 0; i < 4; ++i) std::snprintf(buf + 8 * i, 9, "%08x", rd());
  return buf;
}

void checkToken(const std::string& t) {
  if (t.size() < 8 || t.size() > 128 ||
      t.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_.~") != std::string::npos)
    throw std::invalid_argument("--token: expected 8 to 128 characters of A-Z a-z 0-9 - _ . ~ (or auto)");
}

}  // namespace

int runServe(ServeOptions opt) {
  const auto started = Clock::now();
  web::ServerOptions so;
  parseListen(opt.listen, so.address, so.port);
  if (opt.token == "auto") opt.token = makeToken();
  if (!opt.token.empty()) checkToken(opt.token);
  if (!web::isLoopback(so.address) && opt.token.empty())
    throw std::invalid_argument("--listen " + opt.listen + ": a non-loopback address is open to the network: it needs "
                                "--token TOKEN (or --token auto, which makes one and prints the URL with it)");
  so.token = opt.token;
  so.origins = opt.origins;
  if (!(opt.deadman > 0 && opt.deadman <= 60)) throw std::invalid_argument("--deadman: expected 0 to 60 seconds");
  if (!(opt.rate_limit >= 1 && opt.rate_limit <= 100000)) throw std::invalid_argument("--rate-limit: expected 1 to 100000 messages a second");
  if (opt.jpeg_quality < 1 || opt.jpeg_quality > 100) throw std::invalid_argument("--jpeg-quality: expected 1 to 100");
  int w = 0, h = 0;
  telemetry::parseVideoSize(opt.stream_size, w, h);

  Session live;
  live.name = "serve";
  live.teleop = opt.keys;
  if (!opt.session_path.empty()) {
    const Session s = loadSession(opt.session_path);
    live.events = s.events;
    live.teleop = s.teleop;
    live.name = s.name;
    live.path = s.path;
  }
  WalkerSetup setup = readWalkerSetup(opt.run);
  for (const auto& warning : setup.warnings) std::fprintf(stderr, "walksim: warning: %s\n", warning.c_str());
  const int64_t every = traceEvery(opt.run.trace_rate, setup.params.control_dt);
  const std::filesystem::path dir = opt.run.out_dir.empty() ? std::filesystem::path("out/serve") : std::filesystem::path(opt.run.out_dir);
  const OutputFolder folder = makeOutputFolder(dir);
  Simulation sim(simulatedRobot(setup, opt.run), setup.params, simulationOptions(opt.run));
  OutputOptions oo{dir, "serve", every, opt.run.plots, opt.run.video, opt.run.dump_qp, false, 0.0};
  Outputs out(oo, sim, {{"session", toJson(live)}, {"params", toJson(setup.params)}, {"params_source", setup.sources},
                        {"warnings", setup.warnings}}, started);
  if (!opt.stream_size.empty()) telemetry::media();  // a missing media module fails here, before serving

  api::Limits limits;
  limits.keys = live.teleop.keys;
  Door door(limits, opt.rate_limit);
  so.files = consoleFiles();
  web::WebServer server(so, door);
  door.attach(server);
  Console console(door, server, live, opt, sim, out.timings());
  out.sinks().add(console);

  const std::string host = so.address.find(':') != std::string::npos ? "[" + so.address + "]" : so.address;
  const std::string url = "http://" + host + ":" + std::to_string(server.port()) + "/";
  const std::string query = opt.token.empty() ? "" : "?token=" + opt.token;
  std::printf("walksim serve: the console at %s%s (the WebSocket API at ws://%s:%d/ws%s); Ctrl-C ends it\n", url.c_str(),
              query.c_str(), host.c_str(), server.port(), query.c_str());
  std::fflush(stdout);

  const StopSignals signals;
  DriveOptions d;
  d.real_time = true;
  d.last_tick = std::llround(opt.max_duration / setup.params.control_dt);
  d.stop = [] { return StopSignals::received() != 0; };
  d.after_tick = [&](const Simulation& s, bool) { console.paced(s); };
  console.start(Clock::now());
  drive(sim, console, out.sinks(), d);
  const int signal = StopSignals::received();
  if (signal) out.summary().interrupted(signal == SIGINT ? "SIGINT" : "SIGTERM");
  out.end(sim);
  if (!opt.record.empty()) {
    live.duration = sim.last().t;
    std::erase_if(live.events, [&](const SessionEvent& e) { return e.t > live.duration + 1e-9; });
    writeSession(opt.record, live, "recorded by walksim serve: replay with walksim run " + opt.record);
  }
  return exitCode(sim, 0);  // a signal is how a server is told to end
}

}  // namespace walksim
