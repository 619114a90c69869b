// No allocation per tick in the control loop, once the walker has warmed up.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "walker/pattern_generator.h"

// Every heap allocation goes through malloc (operator new and Eigen's aligned_malloc alike);
// count them with glibc's own entry points underneath.
namespace {
std::atomic<long> g_allocations{0};
}
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  ++g_allocations;
  return __libc_calloc(a, b);
}

namespace walker {
namespace {

TEST(Allocation, InterpolationTicksNeverAllocate) {
  PatternGenerator pg{WalkerParams{}};
  pg.setCommand({0.25, 0.0, -0.1});
  for (int n = 0; n < 3000; ++n) pg.tick();
  long between = 0;
  for (int n = 3000; n < 6000; ++n) {
    const long before = g_allocations;
    pg.tick();
    if (n % 100 != 0) between += g_allocations - before;
  }
  EXPECT_EQ(between, 0);
}

TEST(Allocation, MpcSamplesInSteadyWalking) {
  PatternGenerator pg{WalkerParams{}};
  pg.setCommand({0.25, 0.0, -0.1});
  for (int n = 0; n < 3000; ++n) pg.tick();
  const long before = g_allocations;
  for (int n = 3000; n < 6000; ++n) pg.tick();
  const long per_sample = (g_allocations - before) / 30;
  RecordProperty("allocations_per_mpc_sample", static_cast<int>(per_sample));
  std::printf("allocations per MPC sample: %ld\n", per_sample);
  EXPECT_EQ(per_sample, 0);
}

}  // namespace
}  // namespace walker
