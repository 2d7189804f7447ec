// Number formatting for the outputs, per number: aar::to_chars_shortest against libstdc++'s
// std::to_chars (which it replaces, writing the same bytes), and aar::to_chars_significant at the
// time history's default 10 digits and at 17 against snprintf("%.*g") (same bytes), over
//  - Mix: what a run writes (timeseries.csv of latched_hold is ~85 % 16-17 digit values,
//    about half of them small enough for scientific notation, the rest short decimals and
//    integers): 80 % full-precision values log-uniform in 1e-9..1e7 of both signs, 10 % short
//    decimals (a 0.02 s clock), 10 % small integers (counters, flags);
//  - Full: only the full-precision values;  Short: only the short decimals and integers.
//   build/shortest_double_bench
#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "aar/shortest_double.hpp"
#include "aar/significant_double.hpp"

namespace {

enum class Kind { kMix, kFull, kShort };

std::vector<double> values(Kind kind) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> log10_magnitude(-9.0, 7.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> v(4096);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double r = u(rng);
    const bool full = kind == Kind::kFull || (kind == Kind::kMix && r < 0.8);
    if (full) {
      v[i] = ((rng() & 1) ? 1.0 : -1.0) * std::pow(10.0, log10_magnitude(rng));
    } else if ((rng() & 1) != 0) {
      v[i] = 0.02 * static_cast<double>(rng() % 3000);
    } else {
      v[i] = static_cast<double>(rng() % 2000);
    }
  }
  return v;
}

template <class Format>
void run(benchmark::State& state, Kind kind, Format format) {
  const std::vector<double> v = values(kind);
  char buf[64];
  std::size_t i = 0;
  for (auto _ : state) {
    char* end = format(buf, v[i]);
    benchmark::DoNotOptimize(end);
    benchmark::ClobberMemory();
    i = (i + 1) & (v.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

char* std_to_chars(char* buf, double x) {
  return std::to_chars(buf, buf + 64, x).ptr;
}

char* ours(char* buf, double x) {
  return aar::to_chars_shortest(buf, x);
}

char* snprintf_10(char* buf, double x) {
  return buf + std::snprintf(buf, 64, "%.10g", x);
}

char* significant_10(char* buf, double x) {
  return aar::to_chars_significant(buf, x, 10);
}

char* significant_17(char* buf, double x) {
  return aar::to_chars_significant(buf, x, 17);
}

void BM_StdToChars_Mix(benchmark::State& s) {
  run(s, Kind::kMix, std_to_chars);
}
void BM_Shortest_Mix(benchmark::State& s) {
  run(s, Kind::kMix, ours);
}
void BM_StdToChars_Full(benchmark::State& s) {
  run(s, Kind::kFull, std_to_chars);
}
void BM_Shortest_Full(benchmark::State& s) {
  run(s, Kind::kFull, ours);
}
void BM_StdToChars_Short(benchmark::State& s) {
  run(s, Kind::kShort, std_to_chars);
}
void BM_Shortest_Short(benchmark::State& s) {
  run(s, Kind::kShort, ours);
}
void BM_Snprintf10_Mix(benchmark::State& s) {
  run(s, Kind::kMix, snprintf_10);
}
void BM_Significant10_Mix(benchmark::State& s) {
  run(s, Kind::kMix, significant_10);
}
void BM_Significant17_Mix(benchmark::State& s) {
  run(s, Kind::kMix, significant_17);
}
void BM_Significant10_Full(benchmark::State& s) {
  run(s, Kind::kFull, significant_10);
}
void BM_Significant10_Short(benchmark::State& s) {
  run(s, Kind::kShort, significant_10);
}
BENCHMARK(BM_StdToChars_Mix);
BENCHMARK(BM_Shortest_Mix);
BENCHMARK(BM_StdToChars_Full);
BENCHMARK(BM_Shortest_Full);
BENCHMARK(BM_StdToChars_Short);
BENCHMARK(BM_Shortest_Short);
BENCHMARK(BM_Snprintf10_Mix);
BENCHMARK(BM_Significant10_Mix);
BENCHMARK(BM_Significant17_Mix);
BENCHMARK(BM_Significant10_Full);
BENCHMARK(BM_Significant10_Short);

}  // namespace
