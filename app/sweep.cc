#include "app/sweep.h"

#include "app/run_options.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "app/run.h"
#include "app/session.h"
#include "app/signals.h"
#include "app/sweep_spec.h"
#include "sim/driver.h"
#include "sim/simulation.h"
#include "telemetry/trace_reader.h"
#include "telemetry/trace_schema.h"

extern char** environ;

namespace walksim {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::vector<std::string> kSweepResultColumns = {
    "exit_code",           "fallen",         "fall_time_s",  "steps",           "landing_error_max_m",
    "cop_outside_max_m",   "speed_error_m_s", "qp_failures", "realtime_factor", "wall_time_s"};

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(p.string() + ": not JSON (" + e.what() + ")");
  }
}

void writeFile(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string part; std::getline(ss, part, ',');) f.push_back(part);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}

std::string quote(const std::string& s) {  // for sh
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int coresAvailable() {
  if (const char* c = std::getenv("SLURM_CPUS_PER_TASK")) return std::max(1, std::atoi(c));
  if (std::getenv("SLURM_ARRAY_TASK_ID")) return 1;  // what Slurm gives a task by default
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

std::string selfExe() { return fs::read_symlink("/proc/self/exe").string(); }

// The sweep as DIR/sweep.json has it: what identifies it, its columns and its runs.
struct Manifest {
  std::vector<std::string> header;
  nlohmann::json json;
};

Manifest manifestOf(const SweepSpec& s, const std::vector<SweepRun>& runs) {
  Manifest m;
  m.header.push_back("id");
  for (const auto& a : s.axes) m.header.push_back(a.name);
  if (s.push.used) m.header.push_back("push_time_s");
  m.header.insert(m.header.end(), kSweepResultColumns.begin(), kSweepResultColumns.end());
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : runs) rs.push_back({{"id", r.id}, {"values", r.values}});
  std::vector<std::string> axes;
  for (const auto& a : s.axes) axes.push_back(a.name);
  m.json = {{"spec", fs::absolute(s.path).lexically_normal().string()},
            {"spec_hash", std::to_string(s.hash)},
            {"axes", axes},
            {"columns", m.header},
            {"runs", rs}};
  return m;
}

// Writes DIR/sweep.json, or checks that the one there is this sweep's.
void settleManifest(const fs::path& dir, const Manifest& m) {
  const fs::path p = dir / "sweep.json";
  if (fs::exists(p)) {
    const nlohmann::json old = readJson(p);
    if (old.value("spec_hash", "") != m.json["spec_hash"] || old.value("runs", nlohmann::json()) != m.json["runs"])
      throw std::invalid_argument(dir.string() + " holds another sweep (" + old.value("spec", std::string("?")) +
                                  ", or this spec before a change): give a new --out");
    return;
  }
  fs::create_directories(dir);
  writeFile(p, m.json.dump(1) + "\n");
}

// The ids of the rows of a results file that are whole (a row cut off by a kill is not).
std::map<std::string, std::string> readRows(const fs::path& p, size_t columns) {
  std::map<std::string, std::string> rows;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return rows;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no line break after it: cut off
    const auto f = splitCsv(line);
    if (f.size() == columns && !f[0].empty()) rows.emplace(f[0], line);
  }
  return rows;
}

// One run's inputs written into its folder, and the `walksim run` command that runs them.
struct PreparedRun {
  SweepRun run;
  fs::path dir;
  std::vector<std::string> argv;
  std::string push_time;
};

using StepTimes = std::vector<std::pair<double, double>>;

// The single supports (lift-off, touch-down) by footstep index of a session run open loop with
// these parameters: the same in physics (the gait's timing is the walker's).
StepTimes stepTimes(const Session& s, const walker::WalkerParams& p) {
  Simulation sim(nullptr, p);
  SessionPlayer player(s, p.control_dt);
  struct : Sink {
    void onTick(const Simulation&, const Tick&) override {}
  } none;
  DriveOptions d;
  d.last_tick = std::llround(s.duration / p.control_dt);
  drive(sim, player, none, d);
  StepTimes t(sim.walker().footsteps().size());
  for (const auto& f : sim.walker().footsteps()) t[f.index] = {f.t_liftoff, f.t_touchdown};
  return t;
}

RunOptions runOptions(const SweepSpec& s, const fs::path& dir, const std::string& session, const RunFiles& f) {
  RunOptions o;
  o.session_path = session;
  o.out_dir = dir.string();
  o.config_path = f.config_yaml.empty() ? s.config_path : (dir / "config.yaml").string();
  o.robot_path = !s.physics ? "" : f.robot_yaml.empty() ? s.robot_path : (dir / "robot.yaml").string();
  o.physics = s.physics;
  o.stabilizer = s.stabilizer;
  o.foot_feedback = s.foot_feedback;
  o.feedforward = s.feedforward;
  o.com_feedback = s.physics && s.com_feedback;  // open loop there is no measured CoM
  o.state_truth = s.state_truth;
  o.trace_rate = s.trace_rate;
  o.plots = s.plots;
  return o;
}

class Preparer {
 public:
  Preparer(const SweepSpec& s, const fs::path& out) : s_(s), out_(out), exe_(selfExe()), by_step_(timedByStep(s)) {}

  // The run's inputs, checked as `walksim run` would check them (bad input: exit 2 before
  // anything runs, naming the run and its axis values). Nothing is written into its folder but,
  // for a run refused, its inputs (the message names them): a sweep's folders are written as
  // its runs start (prepare), not a hundred thousand before the first.
  void check(const std::vector<SweepRun>& runs) {
    struct Scratch {  // gone however the checks end
      fs::path dir;
      ~Scratch() {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
      }
    } gone{scratch_};
    for (const auto& r : runs) inputs(r, false);
  }

  // The run's inputs written into its folder, and its command.
  PreparedRun prepare(const SweepRun& r) {
    PreparedRun p = inputs(r, true);
    std::string cmd;
    for (const auto& a : p.argv) {
      if (!cmd.empty()) cmd += ' ';
      cmd += quote(a);
    }
    writeFile(p.dir / "command.sh", "#!/bin/sh\n# this run alone\nexec " + cmd + "\n");
    return p;
  }

  std::string describe(const SweepRun& r) const {
    std::string d;
    for (size_t i = 0; i < s_.axes.size(); ++i) d += (i ? ", " : "") + s_.axes[i].name + " = " + r.values[i];
    return d;
  }

 private:
  PreparedRun inputs(const SweepRun& r, bool write) {
    PreparedRun p{r, out_ / "runs" / r.id, {}, ""};
    RunFiles f;
    std::string session_path;
    const auto put = [&p](const std::string& name, const std::string& text) {
      if (text.empty()) return;
      fs::create_directories(p.dir);
      writeFile(p.dir / name, text);
    };
    try {
      const RunFiles plain = unpushedFiles(s_, r);
      const auto putSetup = [&] {  // the run's config and robot, where its axes changed them
        put("config.yaml", plain.config_yaml);
        put("robot.yaml", plain.robot_yaml);
      };
      // the walker's setup, checked once for each distinct config and robot (it loads the URDF)
      const std::string setup_key = plain.config_yaml + '\0' + plain.robot_yaml;
      auto setup = setups_.find(setup_key);
      if (write) putSetup();
      if (setup == setups_.end()) {
        // read from a scratch folder; from the run's own when refused, the message naming its files
        const auto read = [&](const fs::path& dir) { return readWalkerSetup(runOptions(s_, dir, s_.session_path, plain)); };
        walker::WalkerParams params;
        try {
          if (!write) {
            fs::create_directories(scratch_);
            if (!plain.config_yaml.empty()) writeFile(scratch_ / "config.yaml", plain.config_yaml);
            if (!plain.robot_yaml.empty()) writeFile(scratch_ / "robot.yaml", plain.robot_yaml);
          }
          params = read(write ? p.dir : scratch_).params;
        } catch (const std::exception&) {
          if (write) throw;
          putSetup();
          params = read(p.dir).params;  // throws as the scratch did, naming the run's files
        }
        setup = setups_.emplace(setup_key, params).first;
      }
      const StepTimes* times = nullptr;
      if (by_step_) {
        const std::string key = plain.session_yaml + '\0' + plain.config_yaml + '\0' + plain.robot_yaml;
        auto it = step_times_.find(key);
        if (it == step_times_.end()) {
          const Session unpushed = plain.session_yaml.empty() ? loadSession(s_.session_path)
                                                              : parseSession(plain.session_yaml, s_.session_path);
          it = step_times_.emplace(key, stepTimes(unpushed, setup->second)).first;
        }
        times = &it->second;
      }
      f = runFiles(s_, r, times);
      session_path = s_.session_path;
      if (!f.session_yaml.empty()) {
        const std::string name = fs::path(s_.session_path).filename().string();
        session_path = (p.dir / name).string();
        if (write) put(name, f.session_yaml);
        try {
          parseSession(f.session_yaml, session_path);
        } catch (const std::exception&) {
          put(name, f.session_yaml);  // the file the message names
          putSetup();
          throw;
        }
      } else if (checked_session_.empty()) {
        loadSession(session_path);
        checked_session_ = session_path;
      }
    } catch (const SweepError&) {
      throw;
    } catch (const std::exception& e) {
      throw SweepError(s_.path, 0, std::string("run ") + r.id + " (" + describe(r) + "): " + e.what());
    }
    if (f.push_time) {  // as the session has it
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.10g", *f.push_time);
      p.push_time = buf;
    }
    // the run as a file: the child reads it whole (walksim run --options), as a user can
    const RunOptions o = runOptions(s_, p.dir, session_path, f);
    if (write) put("options.json", toJson(o).dump(2) + "\n");
    p.argv = {exe_, "run", "--options", (p.dir / "options.json").string(), "--out", o.out_dir, "--quiet"};
    return p;
  }

  // whether the push is timed by a footstep (push.step, unless push.time comes after it)
  static bool timedByStep(const SweepSpec& s) {
    bool by_step = false;
    for (const auto& [name, value] : s.fixed) by_step = name == "push.step" || (by_step && name != "push.time");
    for (const auto& a : s.axes) by_step = a.name == "push.step" || (by_step && a.name != "push.time");
    return by_step;
  }

  const SweepSpec& s_;
  fs::path out_, scratch_ = out_ / ".check";  // scratch_: the setups checked there
  std::string exe_;
  bool by_step_;
  std::map<std::string, walker::WalkerParams> setups_;  // by config and robot text
  std::map<std::string, StepTimes> step_times_;
  std::string checked_session_;  // the spec's own session, when no run rewrites it
};

// The run as a child process that dies with the sweep: a SIGKILLed sweep leaves no orphan
// running (PR_SET_PDEATHSIG; SIGTERM, so that it still ends at a tick boundary, files whole).
pid_t spawn(const PreparedRun& p) {
  const std::string log = (p.dir / "log.txt").string();
  std::vector<char*> argv;
  for (const auto& a : p.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  int ready[2];  // the child's exec error, if any, comes back through it (close-on-exec)
  if (pipe2(ready, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(ready[0]);
    close(ready[1]);
    throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(errno));
  }
  if (pid == 0) {  // only async-signal-safe calls from here to exec
    close(ready[0]);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(kExitInterrupted + SIGTERM);  // the sweep died before the line above
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out >= 0 && in >= 0 && dup2(in, 0) >= 0 && dup2(out, 1) >= 0 && dup2(out, 2) >= 0) execv(argv[0], argv.data());
    const int err = errno;
    (void)!write(ready[1], &err, sizeof err);
    _exit(127);
  }
  close(ready[1]);
  int err = 0;
  const bool failed = read(ready[0], &err, sizeof err) == static_cast<ssize_t>(sizeof err);
  close(ready[0]);
  if (failed) {
    waitpid(pid, nullptr, 0);
    throw std::runtime_error("cannot start " + p.argv[0] + ": " + std::strerror(err));
  }
  return pid;
}

std::string duration(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%ds", static_cast<int>(s));
  return buf;
}

bool failedRun(int code) { return code != kExitOk && code != kExitFell && code != kExitDiverged && code != kExitWalkerFailed; }

// The runs that fell and those that failed among these results rows.
std::pair<int, int> tally(const std::map<std::string, std::string>& rows, const Manifest& m) {
  int fell = 0, failed = 0;
  const size_t code_col = m.header.size() - kSweepResultColumns.size();
  for (const auto& [id, line] : rows) {
    const auto f = splitCsv(line);
    const int code = f.size() > code_col ? std::atoi(f[code_col].c_str()) : kExitError;
    fell += code == kExitFell;
    failed += failedRun(code);
  }
  return {fell, failed};
}

// The progress bar on a terminal (redrawn), a line each tenth of the runs otherwise.
class Progress {
 public:
  // already: the runs finished before, `fell` and `failed` of them
  Progress(size_t total, size_t already, std::pair<int, int> fell_failed, bool quiet)
      : total_(total), done_(already), start_done_(already), quiet_(quiet), tty_(isatty(2)),
        fell_(fell_failed.first), failed_(fell_failed.second) {}
  void finished(int exit_code) {
    ++done_;
    fell_ += exit_code == kExitFell;
    failed_ += failedRun(exit_code);
    draw(false);
  }
  void end() { draw(true); }

 private:
  void draw(bool last) {
    if (quiet_ || total_ == 0) return;
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    const size_t made = done_ - start_done_;
    const std::string eta = made > 0 && done_ < total_ ? ", " + duration(wall / made * (total_ - done_)) + " left" : "";
    char line[256];
    const int width = 30, fill = static_cast<int>(width * done_ / total_);
    std::snprintf(line, sizeof line, "sweep [%s%s] %zu/%zu runs, %d fell, %d failed, %s%s", std::string(fill, '#').c_str(),
                  std::string(width - fill, '.').c_str(), done_, total_, fell_, failed_, duration(wall).c_str(),
                  eta.c_str());
    if (tty_) {
      std::fprintf(stderr, "\r%s\033[K%s", line, last ? "\n" : "");
    } else if ((last || done_ * 10 / total_ != (done_ - 1) * 10 / total_) && printed_ != done_) {
      std::fprintf(stderr, "%s\n", line);
      printed_ = done_;
    }
    std::fflush(stderr);
  }

  size_t total_, done_, start_done_, printed_ = static_cast<size_t>(-1);
  bool quiet_, tty_;
  int fell_, failed_;
  Clock::time_point start_ = Clock::now();
};

fs::path outDir(const SweepOptions& o) {
  // absolute: each run's command.sh works from anywhere
  return fs::absolute(o.out_dir.empty() ? fs::path("out") / fs::path(o.spec_path).stem() : fs::path(o.out_dir))
      .lexically_normal();
}

fs::path resultsFile(const fs::path& dir, const SweepOptions& o) {
  return o.task >= 0 ? dir / "tasks" / ("results-" + std::to_string(o.task) + ".csv") : dir / "results.csv";
}

// Rewrites a results file with its whole rows in the order of the runs.
void sortResults(const fs::path& p, const Manifest& m, const std::map<std::string, std::string>& rows) {
  std::string text = join(m.header) + "\n";
  for (const auto& r : m.json["runs"]) {
    auto it = rows.find(r["id"].get<std::string>());
    if (it != rows.end()) text += it->second + "\n";
  }
  writeFile(p, text);
}

}  // namespace

std::vector<std::string> runResults(const std::string& run_dir, int exit_code) {
  const fs::path d(run_dir);
  std::vector<std::string> out(kSweepResultColumns.size());
  out[0] = std::to_string(exit_code);
  if (!fs::exists(d / "run.json")) return out;  // it failed before running
  const nlohmann::json j = readJson(d / "run.json");
  const nlohmann::json& s = j["summary"];
  const bool physics = j["mode"] != "open_loop";
  auto get = [&](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
  out[1] = physics ? (s["fallen"].get<bool>() ? "1" : "0") : "0";
  out[2] = physics ? num(get(s["fall_time_s"])) : "";
  out[3] = num(get(s["steps"]));
  out[7] = num(get(s["qp"]["failures"]));
  out[8] = physics ? num(get(s["realtime_factor"])) : "";
  out[9] = num(get(s["wall_time_s"]));

  // the landing error: the measured sole at touch-down against the plan (rows 0, 1: initial stances)
  if (physics && fs::exists(d / "footsteps.csv")) {
    const auto steps = telemetry::CsvTable::load((d / "footsteps.csv").string());
    double worst = 0;
    const int x = steps.column("x"), y = steps.column("y"), mx = steps.column("meas_x"), my = steps.column("meas_y");
    for (size_t r = 2; r < steps.rows(); ++r)
      worst = std::max(worst, std::hypot(steps.number(r, mx) - steps.number(r, x), steps.number(r, my) - steps.number(r, y)));
    out[4] = num(worst);
  }
  if (!fs::exists(d / "trace.csv")) return out;
  const auto tr = telemetry::CsvTable::load((d / "trace.csv").string());
  if (tr.rows() < 2) return out;
  const telemetry::TraceRows rows(tr, nullptr);  // the trace's columns (telemetry/trace_schema.h)
  telemetry::FrameState f;
  const double half_l = physics ? j["params"]["foot_length"].get<double>() / 2 : 0;
  const double half_w = physics ? j["params"]["foot_width"].get<double>() / 2 : 0;
  double cop_worst = 0, t0 = 0;
  Eigen::Vector2d ref(0, 0), p0(0, 0);
  for (size_t r = 0; r < tr.rows(); ++r) {
    rows.read(r, f);
    // the measured CoP against the stance sole in single support
    if (physics && walker::single(f.phase)) {
      const Eigen::Vector4d& s = f.meas_sole[static_cast<int>(walker::stance(f.phase))];
      const Eigen::Vector2d p = Eigen::Rotation2Dd(-s[3]) * Eigen::Vector2d(f.meas_cop.x() - s[0], f.meas_cop.y() - s[1]);
      cop_worst = std::max(cop_worst, std::hypot(std::max(std::abs(p.x()) - half_l, 0.0), std::max(std::abs(p.y()) - half_w, 0.0)));
    }
    // the mean of the reference planned for, world frame
    ref += Eigen::Rotation2Dd(f.trunk_yaw) * Eigen::Vector2d(f.walk.x(), f.walk.y());
    if (r == 0) t0 = f.t, p0 = (physics ? f.meas_com : f.com).head<2>();
  }
  if (physics) out[5] = num(cop_worst);
  // the mean speed error: the CoM's mean velocity against the mean of the reference planned for
  ref /= static_cast<double>(tr.rows());
  const double span = f.t - t0;
  if (span > 0) {
    const Eigen::Vector2d p1 = (physics ? f.meas_com : f.com).head<2>();
    const Eigen::Vector2d v((p1.x() - p0.x()) / span, (p1.y() - p0.y()) / span);
    out[6] = num((v - ref).norm());
  }
  return out;
}

namespace {

// A sweep's spec, runs and folder, its sweep.json written or checked: what running it locally,
// as a task, and submitting it share. A folder holding a sweep already needs --resume (a task
// always goes on with the one its submission wrote).
struct OpenSweep {
  SweepSpec spec;
  std::vector<SweepRun> all;
  fs::path dir;
  Manifest m;
};

OpenSweep openSweep(const SweepOptions& o) {
  OpenSweep w{loadSweepSpec(o.spec_path), {}, outDir(o), {}};
  w.all = sweepRuns(w.spec);
  w.m = manifestOf(w.spec, w.all);
  if (o.task < 0 && !o.resume && fs::exists(w.dir / "sweep.json"))
    throw std::invalid_argument(w.dir.string() + " holds a sweep already: --resume to go on with it, or a new --out");
  if (o.task < 0 && o.resume && !fs::exists(w.dir / "sweep.json"))
    throw std::invalid_argument("--resume: " + w.dir.string() + " holds no sweep to go on with (no sweep.json): give the "
                                "folder of the interrupted sweep, or leave --resume out to start this one");
  settleManifest(w.dir, w.m);
  return w;
}

// A finished run's row of results.csv: its id, its values, its push's time, what its files say
// (only its exit code where they cannot be read, said in `errors`).
std::string resultRow(const SweepSpec& spec, const PreparedRun& p, int code, std::vector<std::string>& errors) {
  std::vector<std::string> row = {p.run.id};
  row.insert(row.end(), p.run.values.begin(), p.run.values.end());
  if (spec.push.used) row.push_back(p.push_time);
  std::vector<std::string> res;
  try {
    res = runResults(p.dir.string(), code);
  } catch (const std::exception& e) {
    res = std::vector<std::string>(kSweepResultColumns.size());
    res[0] = std::to_string(code);
    errors.push_back("run " + p.run.id + ": its files: " + e.what());
  }
  row.insert(row.end(), res.begin(), res.end());
  return join(row);
}

}  // namespace

int runSweep(const SweepOptions& o) {
  if (o.task >= 0 && !(o.of > 0 && o.task < o.of)) throw std::invalid_argument("--task I --of K: expected 0 <= I < K");
  const OpenSweep w = openSweep(o);
  const SweepSpec& spec = w.spec;
  const std::vector<SweepRun>& all = w.all;
  const fs::path& dir = w.dir;
  const Manifest& m = w.m;
  const fs::path results = resultsFile(dir, o);
  fs::create_directories(results.parent_path());
  auto done = readRows(results, m.header.size());
  std::vector<SweepRun> todo;
  for (const auto& r : all)
    if ((o.task < 0 || r.index % o.of == o.task) && !done.count(r.id)) todo.push_back(r);
  const size_t mine = o.task < 0 ? all.size() : todo.size() + done.size();
  if (!o.quiet && !done.empty())
    std::fprintf(stderr, "sweep: resuming, %zu of %zu runs finished already\n", done.size(), mine);

  // every run's inputs, checked before the first starts
  Preparer prep(spec, dir);
  prep.check(todo);

  if (!fs::exists(results) || fs::file_size(results) == 0) writeFile(results, join(m.header) + "\n");
  else sortResults(results, m, done);  // drops a row cut off by a kill
  std::FILE* out = std::fopen(results.c_str(), "a");
  if (!out) throw std::runtime_error(results.string() + ": cannot append");

  const int jobs = o.jobs > 0 ? o.jobs : coresAvailable();
  const StopSignals signals;
  Progress progress(mine, done.size(), tally(done, m), o.quiet);
  std::map<pid_t, PreparedRun> running;
  size_t next = 0;
  std::vector<std::string> errors;
  int signal = 0;
  while ((next < todo.size() && !signal) || !running.empty()) {
    if (!signal && (signal = StopSignals::received()))
      for (const auto& [pid, p] : running) kill(pid, signal);  // each ends at a tick boundary, its files whole
    while (!signal && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      PreparedRun p = prep.prepare(todo[next++]);  // its folder written as it starts
      const pid_t pid = spawn(p);
      running.emplace(pid, std::move(p));
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const PreparedRun p = std::move(it->second);
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == kExitInterrupted + SIGINT || code == kExitInterrupted + SIGTERM) continue;  // not finished: run again
    const std::string row = resultRow(spec, p, code, errors);
    std::fprintf(out, "%s\n", row.c_str());
    std::fflush(out);
    done.emplace(p.run.id, row);
    if (failedRun(code))
      errors.push_back("run " + p.run.id + " exited " + std::to_string(code) + " (" + (p.dir / "log.txt").string() + ")");
    progress.finished(code);
  }
  std::fclose(out);
  progress.end();
  if (signal) {
    std::fprintf(stderr, "sweep: stopped by %s, %zu of %zu runs finished: --resume goes on\n",
                 signal == SIGINT ? "SIGINT" : "SIGTERM", done.size(), mine);
    return kExitInterrupted + signal;
  }
  sortResults(results, m, done);
  const auto [fell, failed] = tally(done, m);
  for (size_t i = 0; i < errors.size() && i < 10; ++i) std::fprintf(stderr, "sweep: %s\n", errors[i].c_str());
  if (!o.quiet)
    std::printf("sweep: %zu runs, %d fell, %d failed: %s\n", mine, fell, failed, results.c_str());
  return errors.empty() ? kExitOk : kExitError;
}

namespace {

// Runs a command (argv[0] looked up on PATH) and returns its stdout; throws when it fails.
std::string capture(const std::vector<std::string>& args) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error(args[0] + ": cannot run it (" + std::strerror(rc) + "): is Slurm installed here?");
  }
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, n);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(args[0] + " failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  return text;
}

std::string jobId(const std::string& parsable) {  // "123" or "123;cluster"
  std::string id = parsable.substr(0, parsable.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch: expected a job id, got '" + parsable + "'");
  return id;
}

}  // namespace

int submitSweep(const SweepOptions& o) {
  if (o.array_max < 0) throw std::invalid_argument("--array-max: expected a positive number of tasks");
  const OpenSweep w = openSweep(o);
  const SweepSpec& spec = w.spec;
  const std::vector<SweepRun>& all = w.all;
  const fs::path& dir = w.dir;
  {  // every run's inputs checked here, before anything is queued
    Preparer prep(spec, dir);
    prep.check(all);  // each task writes its runs' folders as they start
  }
  const int tasks = static_cast<int>(std::min<size_t>(all.size(), o.array_max > 0 ? o.array_max : 1000));
  fs::create_directories(dir / "slurm");
  const std::string exe = selfExe(), spec_abs = fs::absolute(o.spec_path).lexically_normal().string();
  std::string task = "#!/bin/sh\n# one task of the sweep's job array: the runs whose index % " + std::to_string(tasks) +
                     " is this task's\nexec " + quote(exe) + " sweep " + quote(spec_abs) + " --out " + quote(dir.string()) +
                     " --task \"$SLURM_ARRAY_TASK_ID\" --of " + std::to_string(tasks) + " --quiet" +
                     (o.jobs > 0 ? " --jobs " + std::to_string(o.jobs) : "") + "\n";
  writeFile(dir / "slurm" / "task.sh", task);
  fs::permissions(dir / "slurm" / "task.sh", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  std::vector<std::string> common = {"sbatch", "--parsable"};
  if (!o.partition.empty()) common.insert(common.end(), {"--partition", o.partition});
  std::vector<std::string> array = common;
  array.insert(array.end(), {"--job-name", "walksim-sweep", "--array", "0-" + std::to_string(tasks - 1), "--output",
                             (dir / "slurm" / "task-%a.log").string(), (dir / "slurm" / "task.sh").string()});
  const std::string array_id = jobId(capture(array));
  std::vector<std::string> collect = common;
  collect.insert(collect.end(), {"--job-name", "walksim-collect", "--dependency", "afterany:" + array_id, "--output",
                                 (dir / "slurm" / "collect.log").string(), "--wrap",
                                 quote(exe) + " sweep --collect " + quote(dir.string())});
  const std::string collect_id = jobId(capture(collect));
  writeFile(dir / "slurm" / "jobs.json",
            nlohmann::json{{"array", array_id}, {"tasks", tasks}, {"collect", collect_id}}.dump(1) + "\n");
  std::printf("sweep: %zu runs submitted as job array %s (%d tasks) and collect job %s: %s when it is done\n", all.size(),
              array_id.c_str(), tasks, collect_id.c_str(), (dir / "results.csv").c_str());
  return kExitOk;
}

int collectSweep(const std::string& dir_arg) {
  const fs::path dir(dir_arg);
  if (!fs::exists(dir / "sweep.json")) throw std::invalid_argument(dir.string() + ": no sweep.json (not a sweep's folder)");
  const nlohmann::json j = readJson(dir / "sweep.json");
  Manifest m;
  m.json = j;
  m.header = j["columns"].get<std::vector<std::string>>();
  std::map<std::string, std::string> rows = readRows(dir / "results.csv", m.header.size());
  if (fs::is_directory(dir / "tasks"))
    for (const auto& e : fs::directory_iterator(dir / "tasks"))
      if (e.path().extension() == ".csv")
        for (auto& [id, line] : readRows(e.path(), m.header.size())) rows.emplace(id, line);
  sortResults(dir / "results.csv", m, rows);
  std::vector<std::string> missing;
  for (const auto& r : j["runs"])
    if (!rows.count(r["id"].get<std::string>())) missing.push_back(r["id"].get<std::string>());
  std::printf("sweep: collected %zu of %zu runs into %s\n", j["runs"].size() - missing.size(), j["runs"].size(),
              (dir / "results.csv").c_str());
  if (missing.empty()) return kExitOk;
  std::string list;
  for (size_t i = 0; i < missing.size() && i < 20; ++i) list += (i ? " " : "") + missing[i];
  std::fprintf(stderr, "sweep: %zu runs missing: %s%s\n", missing.size(), list.c_str(), missing.size() > 20 ? " ..." : "");
  return kExitError;
}

}  // namespace walksim
