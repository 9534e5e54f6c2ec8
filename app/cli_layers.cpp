// SPDX-License-Identifier: GPL-3.0-or-later
// `hairflow layers`: the layers of equation (1) and the field as it stood after one of them
// (issue 11 §1).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli_commands.h"
#include "hf/error_text.h"
#include "hf/field/fill_layers.h"
#include "hf/file_extension.h"
#include "hf/io/atomic_file.h"
#include "hf/io/statistics.h"
#include "hf/io/strand_export.h"

namespace hf::app {
namespace {

struct LayersArgs {
  std::string document;
  std::vector<std::string> outputs;
  std::optional<int> after;
};

enum class LayersFormat { Json, Csv, Vti };

/// "%.6g" of `x`: enough digits to see σ per layer, short enough to read.
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string layersJson(const std::vector<FillLayer>& layers, const FieldStatistics& field, double sigma) {
  nlohmann::ordered_json out;
  out["hairflow_layers"] = 1;
  out["sigma"] = sigma;
  out["constrained"] = field.constrained;
  out["reached"] = field.reached;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < layers.size(); ++k) {
    list.push_back({{"layer", k},
                    {"nodes", layers[k].nodes},
                    {"mean", layers[k].meanMagnitude},
                    {"min", layers[k].minMagnitude},
                    {"max", layers[k].maxMagnitude}});
  }
  out["layers"] = std::move(list);
  return out.dump(2) + "\n";
}

std::string layersCsv(const std::vector<FillLayer>& layers) {
  std::string out = "layer,nodes,mean,min,max\n";
  for (std::size_t k = 0; k < layers.size(); ++k) {
    out += std::to_string(k) + "," + std::to_string(layers[k].nodes) + "," + number(layers[k].meanMagnitude) +
           "," + number(layers[k].minMagnitude) + "," + number(layers[k].maxMagnitude) + "\n";
  }
  return out;
}

void printTable(const std::vector<FillLayer>& layers) {
  std::printf("%5s %9s %10s %10s %10s\n", "layer", "nodes", "mean |v|", "min", "max");
  for (std::size_t k = 0; k < layers.size(); ++k) {
    std::printf("%5zu %9lld %10.6f %10.6f %10.6f\n", k, static_cast<long long>(layers[k].nodes),
                layers[k].meanMagnitude, layers[k].minMagnitude, layers[k].maxMagnitude);
  }
}

/// Each `--out` by its extension, its folder checked, before the pipeline runs.
Expected<std::vector<LayersFormat>> checkedOutputs(const LayersArgs& args) {
  std::vector<LayersFormat> formats;
  bool field = false;
  for (const std::string& o : args.outputs) {
    const std::string extension = lowerExtension(o);
    if (extension == ".json") {
      formats.push_back(LayersFormat::Json);
    } else if (extension == ".csv") {
      formats.push_back(LayersFormat::Csv);
    } else if (extension == ".vti") {
      formats.push_back(LayersFormat::Vti);
      field = true;
    } else {
      return makeError(ErrorCode::BadParameter,
                       o + ": unknown output format '" + extension + "' (expected .json or .csv for the layers, .vti for the field)");
    }
    if (auto ok = checkWritableTarget(o); !ok) return Unexpected{ok.error()};
    for (std::size_t e = 0; e + 1 < formats.size(); ++e) {
      if (std::filesystem::path(args.outputs[e]).lexically_normal() == std::filesystem::path(o).lexically_normal()) {
        return makeError(ErrorCode::BadParameter, o + ": given twice to --out");
      }
    }
  }
  if (args.after && !field) {
    return makeError(ErrorCode::BadParameter, "--after: writes the field after a layer: give a .vti file to --out");
  }
  return formats;
}

int runLayers(const LayersArgs& args) {
  auto formats = checkedOutputs(args);
  if (!formats) return fail(formats.error().message);
  HairstyleDocument used;
  auto result = runDocument(args.document, {}, &used, defaultCacheDir());
  if (!result) return fail(prefixedOnce(args.document, result.error().message));
  const VectorField& field = *result->field;
  const std::vector<FillLayer> layers = fillLayers(field);
  const auto last = static_cast<std::int32_t>(layers.size()) - 1;
  if (args.after && *args.after > last) {
    return fail("--after " + std::to_string(*args.after) + ": the fill has layers 0 to " + std::to_string(last));
  }
  const FieldStatistics stats = statisticsOf(*result).field;

  std::vector<StagedFile> staged;
  for (std::size_t i = 0; i < args.outputs.size(); ++i) {
    std::string bytes;
    switch ((*formats)[i]) {
      case LayersFormat::Json: bytes = layersJson(layers, stats, used.field.sigma); break;
      case LayersFormat::Csv: bytes = layersCsv(layers); break;
      case LayersFormat::Vti: bytes = formatVti(args.after ? fieldAfterLayer(field, *args.after) : field); break;
    }
    auto file = StagedFile::create(args.outputs[i], bytes, Durability::Atomic);
    if (!file) return fail(file.error().message);
    staged.push_back(std::move(*file));
  }
  for (auto& file : staged) {
    if (auto ok = file.commit(); !ok) return fail(ok.error().message);
  }

  if (args.outputs.empty()) {
    printTable(layers);
    return 0;
  }
  std::cout << "hairflow: " << layers.size() << " layers, " << stats.constrained << " constrained and "
            << stats.reached << " reached nodes";
  if (args.after) std::cout << "; field after layer " << *args.after;
  for (const std::string& o : args.outputs) std::cout << "; wrote " << printable(o);
  std::cout << '\n';
  return 0;
}

}  // namespace

CliVerb addLayersCommand(CLI::App& cli) {
  auto args = std::make_shared<LayersArgs>();
  auto* layers = cli.add_subcommand(
      "layers", "Print the layers of equation (1) (nodes and |v| per layer), or write them or the field after layer K");
  layers->footer(
      "Layer 0 is the constrained nodes; layer k + 1 every free node outside the head next to a node of\n"
      "layer k (a node's hops in the .vti is its layer). Per layer: node count and mean, min, max |v|;\n"
      "the mean falls by about sigma per layer (equation (1)).\n\n"
      "Examples:\n"
      "  hairflow layers doc.json                                 (print the table)\n"
      "  hairflow layers doc.json --out layers.csv\n"
      "  hairflow layers doc.json --after 5 --out after5.vti      (open in ParaView)");
  layers->add_option("document", args->document, "Hairstyle document (.json)")->required();
  layers->add_option("--out,-o", args->outputs,
                     "Files to write: .json or .csv (the layer table), .vti (the field; after layer --after)."
                     " Without --out the table is printed");
  layers->add_option("--after", args->after,
                     "K: the .vti holds the field as it stood after layer K (later nodes zero, hops -1)")
      ->check(CLI::NonNegativeNumber);
  return {layers, [args] { return runLayers(*args); }};
}

}  // namespace hf::app
