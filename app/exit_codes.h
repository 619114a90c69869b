#pragma once
// walksim's exit codes, every command's (README.md lists them).
namespace walksim {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;         // a failure of the machine: a file that cannot be written, ...
constexpr int kExitBadInput = 2;      // a session, config, robot, spec or option refused, named
constexpr int kExitFell = 3;          // the robot fell: the run ended there
constexpr int kExitDiverged = 4;      // a non-finite state in the walker or the robot: the run ended there
constexpr int kExitWalkerFailed = 5;  // some translation QP had no solution (the run went on on the last plan)
constexpr int kExitInternal = 70;     // an invariant broken (walker/mpc/check.h): a bug, the place named
// SIGINT / SIGTERM: the run ended at a tick boundary, its files whole: 128 + the signal
constexpr int kExitInterrupted = 128;

}  // namespace walksim
