// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/pipeline.h"

namespace hf::app {

/// \brief Overrides of `hairflow generate` on top of the document.
struct GenerateOverrides {
  std::optional<int> wisps;
  std::optional<int> strands;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> fieldMethod;  ///< `field.method`: one of kFieldMethodNames
};

/// \brief The head-samples cache folder the command line uses by default:
/// `$XDG_CACHE_HOME/hairflow`, else `$HOME/.cache/hairflow`, else none (empty).
std::filesystem::path defaultCacheDir();

/// \brief Reads `documentPath` (or the built-in default document when empty), applies the
/// overrides, and runs the pipeline with the head-samples cache in `cacheDir` (empty: off).
Expected<PipelineResult> runDocument(const std::filesystem::path& documentPath,
                                     const GenerateOverrides& overrides, HairstyleDocument* used = nullptr,
                                     const std::filesystem::path& cacheDir = {});

/// \brief Renders a result offscreen to PNG (set by the widgets layer when it is built).
using RenderFunction = std::function<Expected<void>(const PipelineResult&, const std::string& view,
                                                    int width, int height, const std::filesystem::path&)>;

/// \brief The `hairflow` command line; returns the process exit status.
int runCli(int argc, char** argv, const RenderFunction& render);

}  // namespace hf::app
