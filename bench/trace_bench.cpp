// SPDX-License-Identifier: GPL-3.0-or-later
// The trace overhead (issue 11 §2): tracing every master of an example style (traceGrowth)
// against growing them. Masters are grown one after another on one thread in both (growStrand
// without and traceGrowth with the observer), so the ratio is the observer's cost alone; the
// parallel growMasters of the masters stage is measured beside them.
// Run: build/h/bench/hf_bench --benchmark_filter='Trace|GrowStyle' (see the README, "Trace").
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hf/io/document_io.h"
#include "hf/pipeline.h"
#include "hf/strands/growth.h"
#include "hf/strands/growth_trace.h"
#include "support/builders.h"

namespace {

using namespace hf;

/// The example styles measured, by benchmark argument.
const std::vector<std::string>& styles() {
  static const std::vector<std::string> names{"fig10_straight.json", "fig14_five_straight.json"};
  return names;
}

/// A style's run (field, samples, roots, growth options), computed once.
const PipelineResult& styleRun(std::size_t style) {
  static std::map<std::size_t, std::unique_ptr<PipelineResult>> cache;
  auto& slot = cache[style];
  if (!slot) {
    auto doc = readDocument(test::dataPath("styles/" + styles()[style]));
    if (!doc) {
      std::fprintf(stderr, "hf_bench: %s\n", doc.error().message.c_str());
      std::exit(1);
    }
    Pipeline pipeline;
    auto run = pipeline.run(*doc, test::dataPath("styles"));
    if (!run) {
      std::fprintf(stderr, "hf_bench: %s\n", run.error().message.c_str());
      std::exit(1);
    }
    slot = std::make_unique<PipelineResult>(std::move(*run));
  }
  return *slot;
}

void setCounters(benchmark::State& state, const PipelineResult& r, std::size_t nodes) {
  state.counters["masters"] = static_cast<double>(r.regions->centres.size());
  state.counters["nodes"] = static_cast<double>(nodes);
}

/// Every master of the style grown one after another (no observer).
void GrowStyleSerial(benchmark::State& state) {
  const PipelineResult& r = styleRun(static_cast<std::size_t>(state.range(0)));
  std::size_t nodes = 0;
  for (auto _ : state) {
    nodes = 0;
    for (const Eigen::Vector3d& root : r.regions->centres) {
      const GrownStrand strand = growStrand(*r.field, *r.samples, root, r.grow);
      nodes += strand.points.size();
      benchmark::DoNotOptimize(strand.points.data());
    }
  }
  setCounters(state, r, nodes);
}

/// Every master of the style traced one after another (the observer records every step).
void TraceStyleSerial(benchmark::State& state) {
  const PipelineResult& r = styleRun(static_cast<std::size_t>(state.range(0)));
  std::size_t nodes = 0;
  for (auto _ : state) {
    nodes = 0;
    for (const Eigen::Vector3d& root : r.regions->centres) {
      const GrowthTrace trace = traceGrowth(*r.field, *r.samples, root, r.grow);
      nodes += trace.steps.size();
      benchmark::DoNotOptimize(trace.steps.data());
    }
  }
  setCounters(state, r, nodes);
}

/// The masters stage's growth: growMasters over every root, in parallel.
void GrowStyleMasters(benchmark::State& state) {
  const PipelineResult& r = styleRun(static_cast<std::size_t>(state.range(0)));
  std::vector<std::int32_t> ids(r.regions->centres.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::int32_t>(i);
  std::size_t nodes = 0;
  for (auto _ : state) {
    const StrandSet m = growMasters(*r.field, *r.samples, r.regions->centres, ids, r.grow);
    nodes = m.pointCount();
    benchmark::DoNotOptimize(m.points.data());
  }
  setCounters(state, r, nodes);
}

void styleArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"style"});
  for (std::size_t i = 0; i < styles().size(); ++i) b->Arg(static_cast<int>(i));
}

BENCHMARK(GrowStyleSerial)->Apply(styleArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(TraceStyleSerial)->Apply(styleArgs)->Unit(benchmark::kMillisecond);
BENCHMARK(GrowStyleMasters)->Apply(styleArgs)->Unit(benchmark::kMillisecond);

}  // namespace
