#pragma once
// trace.csv's columns, listed once: each column's name, unit and where it lives in the tick's
// FrameState. The trace writer, the trace reader (render, the figures from files) and the
// README's list come from this one table; `walksim diff` and the goldens read any column by
// name. Groups, in order: the walker's; in physics the measured robot's and a q_ column per
// joint; the next two previewed footsteps; the reference as the MPC followed it; in physics the
// state estimator's estimate, its error against the truth, and what the MPC took of it; in a
// servo's run, what the servo knew.
#include <string>
#include <vector>

#include "telemetry/csv_writer.h"
#include "telemetry/render/frame.h"
#include "telemetry/trace_reader.h"
#include "walker/robot/robot_model.h"

namespace telemetry {

struct TraceColumn {
  enum class Group { Walker, Measured, Preview, Walking, Estimated, Servo } group;
  const char* name;
  const char* unit;  // SI; "" for text, counts and flags
  void (*write)(const FrameState& f, CsvWriter& w);
  void (*read)(FrameState& f, const CsvTable& c, size_t row, int col);
};

// The fixed columns, in trace order (the q_ columns go after the Measured group).
const std::vector<TraceColumn>& traceSchema();

// The header of a trace; model: the robot's in physics (measured columns and its joints), null
// open loop; servo: a visual servo drives the run (its columns last).
std::vector<std::string> traceHeader(const walker::RobotModel* model, bool servo = false);

// One row: the columns of traceHeader(model, servo), model non-null iff f.measured, servo iff
// f.servo.active.
void writeTraceRow(const FrameState& f, CsvWriter& w);

// A trace's rows read back into the FrameStates written (the numbers exactly). Older traces
// lack the Preview and Walking groups: those read as none (walk: the ref); a trace without the
// Servo group reads as no servo.
class TraceRows {
 public:
  // model: for the q_ columns (null: no joint positions read). Throws naming a missing column.
  TraceRows(const CsvTable& trace, const walker::RobotModel* model);
  void read(size_t row, FrameState& f) const;

 private:
  const CsvTable& c_;
  std::vector<std::pair<const TraceColumn*, int>> cols_;  // present, with their CSV index
  std::vector<int> q_;
  bool measured_, walk_, servo_;
};

}  // namespace telemetry
