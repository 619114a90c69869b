#include "telemetry/timing_stats.h"

#include <algorithm>

namespace telemetry {

void TimingStats::add(double x) {
  ++count_;
  sum_ += x;
  max_ = count_ == 1 ? x : std::max(max_, x);
  if (sample_.size() < kReservoir) {
    sample_.push_back(x);
    return;
  }
  // Algorithm R: the count_-th sample replaces a random one with probability kReservoir / count_
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 7;
  rng_ ^= rng_ << 17;
  const uint64_t k = rng_ % count_;
  if (k < kReservoir) sample_[k] = x;
}

nlohmann::json TimingStats::json(bool with_mean) const {
  nlohmann::json j;
  if (sample_.empty()) {
    j = {{"median", 0.0}, {"p99", 0.0}, {"max", 0.0}};
  } else {
    std::vector<double> v = sample_;
    std::sort(v.begin(), v.end());
    auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * (v.size() - 1) + 0.5))]; };
    j = {{"median", q(0.5)}, {"p99", q(0.99)}, {"max", max_}};
  }
  if (with_mean) j["mean"] = mean();
  return j;
}

}  // namespace telemetry
