#pragma once
// Every translation QP of a run in plain text, so that solvers can be compared offline on
// real problems. Format (one block per QP, numbers as %.17g, infinities as inf/-inf):
//   qp <index> t <seconds> n <n> meq <meq> mA <mA> bounds <0|1>
//   Q        then n lines of n numbers
//   p        then one line of n numbers
//   Aeq      then meq lines of n numbers;  beq  then one line of meq numbers
//   A        then mA lines of n numbers;   lA / uA  then one line of mA numbers each
//   lb / ub  then one line of n numbers each (only when bounds is 1)
//   status <optimal|infeasible|max_iterations|unbounded> iterations <k>
//   x        then one line of n numbers (the solution)
//   active <ids...>   constraint ids: equalities 0..meq-1, then 2r / 2r+1 for the lower /
//                     upper side of row r of A (offset by meq), then the bounds likewise
//   end
#include <cstdio>
#include <string>

#include "sim/sink.h"
#include "walker/mpc/qp_solver.h"

namespace telemetry {

class QpDump {
 public:
  ~QpDump();
  void open(const std::string& path);  // throws std::runtime_error
  void close();                        // throws std::runtime_error naming the file if a write failed
  void write(int index, double t, const walker::QpProblem& qp, const walker::QpResult& r);

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

// The dump as a sink of the simulation: every translation QP, at its sample.
class QpDumpSink : public walksim::Sink {
 public:
  explicit QpDumpSink(const std::string& path) { dump_.open(path); }
  void onTick(const walksim::Simulation& sim, const walksim::Tick& tick) override {
    if (!tick.sample) return;
    const walker::TranslationQp& qp = sim.walker().translation();
    dump_.write(solves_++, tick.t, qp.problem(), qp.result());
  }
  void onEnd(const walksim::Simulation&) override { dump_.close(); }

 private:
  QpDump dump_;
  int solves_ = 0;
};

// Reads one block back (for tests and offline tools); false at end of file.
bool readQpBlock(std::FILE* f, walker::QpProblem& qp, walker::QpResult& r, double& t);

}  // namespace telemetry
