// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/growth_trace.h"

#include "hf/assert.h"

namespace hf {
namespace {

/// Collects the growth loop's steps, with equation (2)'s nodes spelled out.
class TraceRecorder final : public GrowthObserver {
 public:
  TraceRecorder(const VectorField& field, std::vector<TraceStep>& steps) : field_(field), steps_(steps) {}

  void step(const GrowthStep& growth) override {
    TraceStep& out = steps_.emplace_back();
    static_cast<GrowthStep&>(out) = growth;
    out.nodes.reserve(static_cast<std::size_t>(growth.sample.count));
    for (int n = 0; n < growth.sample.count; ++n) {
      const auto c = static_cast<std::size_t>(n);
      const std::int64_t index = growth.sample.node[c];
      out.nodes.push_back(TraceNode{index, field_.grid.position(index),
                                    field_.vectors[static_cast<std::size_t>(index)].cast<double>(),
                                    growth.sample.weight[c]});
    }
  }

 private:
  const VectorField& field_;
  std::vector<TraceStep>& steps_;
};

}  // namespace

std::vector<Eigen::Vector3d> GrowthTrace::points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(steps.size());
  for (const TraceStep& s : steps) out.push_back(s.p);
  return out;
}

GrowthTrace traceGrowth(const VectorField& field, const HeadSamples& samples, const Eigen::Vector3d& root,
                        const GrowOptions& options) {
  GrowthTrace trace;
  trace.options = options;
  TraceRecorder recorder(field, trace.steps);
  const GrownStrand grown = growStrand(field, samples, root, options, &recorder);
  HF_ASSERT(grown.points.size() == trace.steps.size(), "traceGrowth: one step per node");
  trace.stop = grown.stop;
  return trace;
}

}  // namespace hf
