#pragma once
// A stream of timings summarised in fixed memory, however long the run: the count, mean and
// maximum exactly, the median and 99th percentile from a uniform reservoir of samples (exact
// while the run has no more samples than the reservoir holds). The reservoir's random choices
// come from a fixed seed, so a summary depends on its samples alone.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

namespace telemetry {

class TimingStats {
 public:
  static constexpr size_t kReservoir = 8192;
  TimingStats() { sample_.reserve(kReservoir); }
  void add(double x);
  size_t count() const { return count_; }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double max() const { return max_; }
  // {median, p99, max}; with `mean`, {median, p99, max, mean}.
  nlohmann::json json(bool with_mean = false) const;

 private:
  std::vector<double> sample_;
  size_t count_ = 0;
  double sum_ = 0, max_ = 0;
  uint64_t rng_ = 0x9e3779b97f4a7c15ull;
};

}  // namespace telemetry
