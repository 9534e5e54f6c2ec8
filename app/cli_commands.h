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

namespace CLI {
class App;
}

namespace hf::app {

// === Helpers the commands share (app/cli_commands.cpp)

/// \brief Prints "hairflow: <message>" (control characters escaped) on stderr; returns 1, the
/// exit status of a user error.
int fail(const std::string& message);

/// \brief `message` about `path`, naming the path once: readers that already name it are left alone.
std::string prefixedOnce(const std::string& path, const std::string& message);

/// \brief Checks a `--report` target: a .json name, writable, and not the file `input` itself.
Expected<void> checkReportTarget(const std::string& report, const std::string& input);

/// \brief A command registered beside generate, render and head (each in its own
/// app/cli_<verb>.cpp): its subcommand, and what runs it once the command line is parsed.
struct CliVerb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

/// \brief `hairflow fit` (app/cli_fit.cpp).
CliVerb addFitCommand(CLI::App& cli);
/// \brief `hairflow layers` (app/cli_layers.cpp).
CliVerb addLayersCommand(CLI::App& cli);
/// \brief `hairflow trace` (app/cli_trace.cpp).
CliVerb addTraceCommand(CLI::App& cli);

/// \brief Overrides of `hairflow generate` on top of the document.
struct GenerateOverrides {
  std::optional<int> wisps;
  std::optional<int> strands;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> fieldMethod;  ///< `field.method`: one of kFieldMethodNames
};

/// \brief Adds generate's overrides (--wisps, --strands, --seed) to `command`.
void addOverrideOptions(CLI::App& command, GenerateOverrides& overrides);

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
