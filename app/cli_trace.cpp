// SPDX-License-Identifier: GPL-3.0-or-later
// `hairflow trace DOC.json --wisp N --out TRACE.json`: one master's growth, step by step
// (issue 11 §2), as JSON.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_commands.h"
#include "hf/error_text.h"
#include "hf/file_extension.h"
#include "hf/io/atomic_file.h"
#include "hf/pipeline_trace.h"

namespace hf::app {
namespace {

struct TraceArgs {
  std::string document;
  std::int64_t wisp = 0;
  std::string out;
  GenerateOverrides overrides;
  std::string cacheDir = defaultCacheDir().string();
  bool noCache = false;
};

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

/// One step as the trace file writes it (the keys `hairflow trace --help` lists).
nlohmann::json stepJson(const TraceStep& step) {
  nlohmann::json weights = nlohmann::json::array(), nodes = nlohmann::json::array(),
                 vectors = nlohmann::json::array();
  for (const TraceNode& node : step.nodes) {
    weights.push_back(nlohmann::json::array({node.index, node.weight}));
    nodes.push_back(vec(node.position));
    vectors.push_back(vec(node.vector));
  }
  nlohmann::json out{{"p", vec(step.p)},
                     {"v", vec(step.sample.vector)},
                     {"magnitude", step.magnitude},
                     {"weights", std::move(weights)},
                     {"node_positions", std::move(nodes)},
                     {"node_vectors", std::move(vectors)},
                     {"projected", step.projected},
                     {"pushed", step.pushed}};
  if (step.sawSurface) {
    out["scalp_distance"] = step.surface.signedDistance;
    out["normal"] = vec(step.surface.normal);
    out["before"] = vec(step.before);
    out["after"] = vec(step.after);
  }
  return out;
}

nlohmann::json traceJson(const WispTrace& traced, std::size_t wisps) {
  const GrowthTrace& trace = traced.trace;
  nlohmann::json steps = nlohmann::json::array();
  for (const TraceStep& step : trace.steps) steps.push_back(stepJson(step));
  return nlohmann::json{{"wisp", traced.wisp},
                        {"wisps", wisps},
                        {"l", trace.options.step},
                        {"s", trace.options.stop},
                        {"max_nodes", trace.options.maxNodes},
                        {"sampling", trace.options.sampling == Sampling::Trilinear ? "trilinear" : "idw"},
                        {"clearance", trace.options.clearance},
                        {"gathered", traced.gathered},
                        {"nodes", trace.steps.size()},
                        {"steps", std::move(steps)},
                        {"stop", stopReasonName(trace.stop)}};
}

int runTrace(const TraceArgs& args) {
  const bool toStdout = args.out == "-";
  if (!toStdout) {
    if (lowerExtension(args.out) != ".json") {
      return fail(args.out + ": the trace is JSON: give a .json file name, or - for standard output");
    }
    if (auto ok = checkWritableTarget(args.out); !ok) return fail(ok.error().message);
  }
  if (args.wisp < 0) return fail("--wisp: expected a wisp index from 0, got " + std::to_string(args.wisp));
  const std::filesystem::path cacheDir = args.noCache ? std::filesystem::path() : std::filesystem::path(args.cacheDir);
  auto result = runDocument(args.document, args.overrides, nullptr, cacheDir);
  if (!result) return fail(prefixedOnce(args.document, result.error().message));
  const std::size_t wisps = result->regions->centres.size();
  const auto wisp = static_cast<std::size_t>(args.wisp);
  if (wisp >= wisps) {
    return fail("--wisp: " + std::to_string(args.wisp) + " is not a wisp of " + args.document + " (0 to " +
                std::to_string(wisps - 1) + ")");
  }
  auto traced = traceWisp(*result, wisp);
  if (!traced) return fail(traced.error().message);
  const std::string text = traceJson(*traced, wisps).dump(1) + "\n";
  if (toStdout) {
    std::cout << text << std::flush;
  } else {
    auto file = StagedFile::create(args.out, text, Durability::Atomic);
    if (!file) return fail(file.error().message);
    if (auto ok = file->commit(); !ok) return fail(ok.error().message);
  }
  std::ostream& summary = toStdout ? std::cerr : std::cout;
  summary << "hairflow: wisp " << wisp << ": " << traced->trace.steps.size() << " nodes, stopped: "
          << stopReasonName(traced->trace.stop);
  if (!toStdout) summary << "; wrote " << printable(args.out);
  summary << '\n';
  return 0;
}

}  // namespace

CliVerb addTraceCommand(CLI::App& cli) {
  auto args = std::make_shared<TraceArgs>();
  auto* trace = cli.add_subcommand("trace", "Write one master's growth step by step (equation 2, the collision rule) as JSON");
  trace->add_option("document", args->document, "Hairstyle document (.json)")->required();
  trace->add_option("--wisp", args->wisp, "Wisp whose master to trace (0 to wisps - 1)")->required();
  trace->add_option("--out,-o", args->out, "Trace file to write (.json, or - for standard output)")->required();
  addOverrideOptions(*trace, args->overrides);
  trace->add_option("--cache-dir", args->cacheDir,
                    "Folder of the head-samples cache (default $XDG_CACHE_HOME/hairflow or ~/.cache/hairflow)");
  trace->add_flag("--no-cache", args->noCache, "Build the head samples without reading or writing the cache");
  trace->footer(
      "Each step: p, v(p), |v(p)| (magnitude, against s), the grid nodes equation (2) read with their\n"
      "weights ([node, w], summing to 1), positions and vectors, and the collision rule: the scalp normal,\n"
      "the direction before and after projection onto the tangent plane (projected), the clearance push\n"
      "(pushed). The steps' p are the master's nodes; stop is its stop reason.\n"
      "Example: hairflow trace data/styles/fig14_five_straight.json --wisp 3 --out trace.json");
  return CliVerb{trace, [args] { return runTrace(*args); }};
}

}  // namespace hf::app
