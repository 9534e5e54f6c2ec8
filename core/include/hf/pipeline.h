// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hf/constraints/constraint_set.h"
#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/io/samples_cache.h"
#include "hf/progress.h"
#include "hf/strands/edits.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

// === Stages and their results

/// \brief The stages of the method in data-flow order (§1.4).
enum class Stage { Head, Samples, Curves, Constraints, Field, Regions, Masters, Members, Edits, Count };
inline constexpr int kStageCount = static_cast<int>(Stage::Count);
/// \brief Lower-case stage name ("head", "samples", ...).
const char* stageName(Stage stage);

/// \brief The curl of one curl curve: `curve` indexes PipelineResult::curves.
struct CurveCurl {
  std::size_t curve = 0;
  CurlSummary summary;
};

/// \brief Everything one run produced; every member is immutable and may outlive the pipeline.
struct PipelineResult {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const HeadSamples> samples;
  std::shared_ptr<const std::vector<CurveGeometry>> curves;
  std::shared_ptr<const ConstraintSet> constraints;
  std::shared_ptr<const VectorField> field;
  std::shared_ptr<const WispRegions> regions;
  /// Masters as grown from the field, before curl curves curl them.
  std::shared_ptr<const StrandSet> grownMasters;
  /// Masters after curl curves and the edit list, one per wisp in wisp order.
  std::shared_ptr<const StrandSet> masters;
  /// Members of every wisp, built from `masters` (wisps an edit touched are rebuilt).
  std::shared_ptr<const StrandSet> members;
  /// One report per document edit: applied, or why not (the hairstyle is then as before it).
  std::shared_ptr<const std::vector<EditReport>> editReports;
  /// Per wisp: whether an edit changed its master.
  std::shared_ptr<const std::vector<bool>> edited;
  /// For each wisp, the index of the curl curve that curls it (curlOwners), or -1.
  std::shared_ptr<const std::vector<std::int32_t>> curlOwner;
  /// One per curl curve, in curve order: A and P fitted to it and those its masters realised
  /// (measured on the curled masters before the edit list; a curl edit's are in its report).
  std::shared_ptr<const std::vector<CurveCurl>> curls;

  /// Seconds spent in each stage by this run (0 when the stage came from the cache).
  std::array<double, kStageCount> seconds{};
  /// Whether each stage was recomputed by this run.
  std::array<bool, kStageCount> recomputed{};
  /// How the samples stage was served when this run recomputed it (Off when it came from the
  /// pipeline's own cache or no cache folder was set).
  SamplesCacheOutcome samplesCache = SamplesCacheOutcome::Off;

  /// The growth options of the document's `growth` and `field.sampling` (l, s, node limit).
  GrowOptions grow;
  /// \brief Masters followed by members, as the exports write them.
  StrandSet allStrands() const;
  /// \brief What an edit appended to this result's document sees (samples, regions, `grow`,
  /// the scalp centroid), for previewDrag; the field settings keep their defaults.
  EditContext editContext() const;
};

// === Pipeline

/// \brief Options of a pipeline that outlive one run.
struct PipelineOptions {
  /// Folder of the on-disk head-samples cache (hf/io/samples_cache.h); empty turns it off. The
  /// command line uses `$XDG_CACHE_HOME/hairflow` (or `~/.cache/hairflow`).
  std::filesystem::path samplesCacheDir;
};

/// \brief Runs document -> constraints -> field -> masters -> members -> edits, caching every stage by
/// its inputs: a stage is recomputed only when an input it reads changed since the last run.
///
/// A curl curve governs the wisps whose master root is nearer to its root (first point) than to
/// the root of any other curve; their masters are curled by its fitted A and P before members
/// are built. The edit list is replayed on the masters last; only the members of the wisps it
/// touches are rebuilt, the others come from the cached unedited members.
class Pipeline {
 public:
  Pipeline() = default;
  explicit Pipeline(PipelineOptions options) : options_(std::move(options)) {}

  /// \brief Runs the pipeline for `document`, whose relative paths are resolved in `baseDir`.
  /// \returns the first user error (file, stroke or parameter), naming the key at fault; the
  ///   cache keeps its last good stages.
  /// \throws hf::Cancelled when `progress` was cancelled.
  Expected<PipelineResult> run(const HairstyleDocument& document,
                               const std::filesystem::path& baseDir,
                               ProgressSink* progress = nullptr);

  /// \brief Checks every parameter's range, naming the key at fault.
  static Expected<void> validate(const HairstyleDocument& document);

 private:
  struct Cache;
  PipelineOptions options_;
  std::shared_ptr<Cache> cache_;
};

/// \brief `document` with `wisps.count` = `count`, its edits kept on their hair: an edit
/// without roots (a document from before issue 9) first gets the roots of the wisps it names,
/// from a run of `document` as it is (with `pipeline`, so the run at `count` reuses its head,
/// field and samples). When `document` does not run as it is, its edits keep their indices.
/// Used by `--wisps` and Python's `wisps=`.
/// \throws hf::Cancelled as Pipeline::run.
Expected<HairstyleDocument> withWispCount(Pipeline& pipeline, const HairstyleDocument& document, int count,
                                          const std::filesystem::path& baseDir);

}  // namespace hf
