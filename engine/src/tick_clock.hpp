#pragma once
// Internal to aar_engine: a cheap clock for the run's own instruments (the time spent sampling and
// writing the rows, the per-substep timer of --timing), each of whose readings would otherwise
// add to what it measures. On this project's virtual machine a steady_clock reading costs about
// 56 ns (kvm-clock through the vDSO), a read of the x86 time-stamp counter 11 ns; the recorder
// reads twice a row and the substep timer once a substep. Ticks become seconds at the rate
// measured against steady_clock over the same interval (TickRate), so a counter of any fixed
// frequency will do; the counter is invariant (constant_tsc, nonstop_tsc) on current x86 CPUs.
// Elsewhere the ticks are steady_clock's own.

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace aar {

struct TickClock {
  using Ticks = std::uint64_t;
  static Ticks now() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<Ticks>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
  }
  // Ticks from `from` to `to`; 0 if the counter went back (read on two cores whose counters
  // disagree), never a wrapped-around huge value.
  static Ticks between(Ticks from, Ticks to) noexcept {
    return to > from ? to - from : 0;
  }
};

// Seconds per tick over an interval read on both clocks.
class TickRate {
 public:
  void start() noexcept {
    t0_ = std::chrono::steady_clock::now();
    k0_ = TickClock::now();
  }
  void stop() noexcept {
    t1_ = std::chrono::steady_clock::now();
    k1_ = TickClock::now();
  }
  double seconds_per_tick() const noexcept {
    const TickClock::Ticks ticks = TickClock::between(k0_, k1_);
    return ticks == 0
               ? 0.0
               : std::chrono::duration<double>(t1_ - t0_).count() / static_cast<double>(ticks);
  }

 private:
  std::chrono::steady_clock::time_point t0_{}, t1_{};
  TickClock::Ticks k0_ = 0, k1_ = 0;
};

}  // namespace aar
