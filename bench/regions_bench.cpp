// SPDX-License-Identifier: GPL-3.0-or-later
// Scalp regions at large K on the built-in mannequin head: partitionScalp should grow about as
// K log K. Run: build/release/bench/hf_bench --benchmark_filter=scalpRegions (see README).
#include <benchmark/benchmark.h>

#include "hf/strands/wisp_regions.h"
#include "support/builders.h"

namespace {

using namespace hf;

/// K regions with M member roots each (M = 0 is `--strands 1`), the application's options.
void scalpRegions(benchmark::State& state) {
  const auto head = test::mannequinHeadModel();
  RegionOptions options;
  options.count = static_cast<int>(state.range(0));
  options.membersPerWisp = static_cast<int>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(partitionScalp(*head, options).centres.data());
}

BENCHMARK(scalpRegions)
    ->ArgNames({"wisps", "members"})
    ->Args({1000, 0})->Args({5000, 0})->Args({10000, 0})->Args({20000, 0})->Args({100000, 0})
    ->Args({1000, 99})->Args({20000, 99})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
