#pragma once
// `walksim diff A B`: two runs (folders, or trace files) compared for regression; exit 0 within
// tolerance, 1 otherwise, 2 on bad input.
#include <string>
#include <vector>

namespace walksim {

struct DiffCommand {
  std::string a, b;
  std::vector<std::string> tol;      // COLUMN=VALUE (COLUMN may end in '*'; '*' alone: all)
  std::vector<std::string> columns;  // only these
  bool json = false;
};

int diffRuns(const DiffCommand& c);

}  // namespace walksim
