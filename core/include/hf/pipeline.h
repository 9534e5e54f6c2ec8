// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hf/constraints/constraint_set.h"
#include "hf/constraints/curve_geometry.h"
#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/field/laplace_field.h"
#include "hf/field/vector_field.h"
#include "hf/geometry/head_samples.h"
#include "hf/io/samples_cache.h"
#include "hf/progress.h"
#include "hf/strands/curled_masters.h"
#include "hf/strands/edits.h"
#include "hf/strands/growth.h"
#include "hf/strands/members.h"
#include "hf/strands/strand_set.h"
#include "hf/strands/wisp_regions.h"

namespace hf {

// === Stages and their results

/// \brief The stages of the method in data-flow order (§1.4); each is one function over plain
/// inputs (see Pipeline for the table of what each reads).
enum class Stage { Head, Samples, Curves, Constraints, Field, Regions, Masters, Curl, Members, Edits, Count };
inline constexpr int kStageCount = static_cast<int>(Stage::Count);
/// \brief Lower-case stage name ("head", "samples", ...), the key of the report's `seconds`.
const char* stageName(Stage stage);

/// \brief Everything one run produced; every member is immutable and may outlive the pipeline.
struct PipelineResult {
  std::shared_ptr<const HeadModel> head;
  std::shared_ptr<const HeadSamples> samples;
  std::shared_ptr<const std::vector<CurveGeometry>> curves;
  std::shared_ptr<const ConstraintSet> constraints;
  /// The field hair grows from, as `field.method` selects.
  std::shared_ptr<const VectorField> field;
  /// Equation (1)'s field: `field` itself under `field.method` "propagation", the Laplace
  /// solve's starting field under "laplace" (for comparing the two).
  std::shared_ptr<const VectorField> propagatedField;
  /// `field.method` "laplace": how the solve went (time, iterations, residual, unknowns).
  std::optional<LaplaceStats> laplace;
  std::shared_ptr<const WispRegions> regions;
  /// Masters as grown from the field, before curl curves curl them.
  std::shared_ptr<const StrandSet> grownMasters;
  /// Masters after the curl stage and the edit list, one per wisp in wisp order.
  std::shared_ptr<const StrandSet> masters;
  /// Members of every wisp, built about the curled masters; those of the wisps an edit touched
  /// are rebuilt about `masters`.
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

/// \brief The growth options of a document's `growth` and `field.sampling` (l, s, node limit).
GrowOptions growOptionsOf(const HairstyleDocument& document);
/// \brief The member options of a document's `wisps` and `seed` (§1.3).
MemberOptions memberOptionsOf(const HairstyleDocument& document);

// === Pipeline

/// \brief Options of a pipeline that outlive one run.
struct PipelineOptions {
  /// Folder of the on-disk head-samples cache (hf/io/samples_cache.h); empty turns it off. The
  /// command line uses `$XDG_CACHE_HOME/hairflow` (or `~/.cache/hairflow`).
  std::filesystem::path samplesCacheDir;
};

/// \brief Runs the stages of the method on a document, caching every stage's result by the
/// inputs it reads: a stage is recomputed only when one of them changed since the last run.
///
/// | stage       | function (header)                                  | reads (stages; document keys)                  |
/// | ----------- | -------------------------------------------------- | ---------------------------------------------- |
/// | head        | loadHead (io/head_io.h)                            | `head`, the base folder                        |
/// | curves      | buildCurves (constraints/curves.h)                 | head; `curves`, `field.tie_offset`, `grid.cell`|
/// | samples     | fieldGrid (field/field_grid.h), cachedHeadSamples  | head, the grid over the scalp and the curves   |
/// | constraints | buildConstraints (constraints/constraint_set.h)    | curves, samples; `growth.stop`                 |
/// | field       | solveMethodField (field/field_method.h): eq. 1, or Laplace | constraints, samples; `field.sigma`, `field.method` |
/// | regions     | partitionScalp (strands/wisp_regions.h)            | head, the curves' roots; `wisps.count`, `wisps.strands`, `wisps.density`, `seed` |
/// | masters     | growWispMasters (strands/masters.h): equation 2    | field, samples, regions, curves; `growth`, `field.sampling` |
/// | curl        | curlMasters (strands/curled_masters.h)             | masters, field, curves, samples, head          |
/// | members     | buildWispMembers (strands/wisp_members.h)          | curl, regions, samples, curves; `wisps`, `seed`|
/// | edits       | editHair (strands/edited_hair.h)                   | curl, members, regions, samples, curves, head; `edits`, `growth`, `field`, `wisps`, `seed` |
///
/// Which curl curve curls a wisp is decided on the grown path of its master (curlOwners), in
/// the curl stage. Members are built about the curled masters; the edit list is then replayed
/// on those masters and only the members of the wisps it touches are rebuilt, the others come
/// from the members stage. A run computes into a copy of the cache and keeps the copy only when
/// it succeeds: a failed or cancelled run leaves the cache as it was.
///
/// Move-only: a copy would share (or have to duplicate) the cache.
class Pipeline {
 public:
  Pipeline();
  explicit Pipeline(PipelineOptions options);
  ~Pipeline();
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// \brief Runs the pipeline for `document`, whose relative paths are resolved in `baseDir`.
  /// \returns the first user error (file, stroke or parameter), naming the key at fault; the
  ///   cache is then as before the run.
  /// \throws hf::Cancelled when `progress` was cancelled (the cache is then as before the run).
  Expected<PipelineResult> run(const HairstyleDocument& document,
                               const std::filesystem::path& baseDir,
                               ProgressSink* progress = nullptr);

  /// \brief Gives the head stage a head the caller already read with `loadHead(spec, baseDir)`
  /// (the GUI checks a mesh before it becomes the document's): the next run of a document with
  /// this head (and base folder, when its mesh paths are relative) uses it instead of reading
  /// the mesh again. A head already cached under the same key is kept.
  /// \pre `head` is not null.
  void adoptHead(const HeadSpec& spec, const std::filesystem::path& baseDir,
                 std::shared_ptr<const HeadModel> head);

  /// \brief Gives the samples stage the samples another pipeline's run built (the A/B view runs
  /// the document again with the other field method): a run whose head stage yields the same
  /// head object (adopt it with adoptHead first) on the same grid uses them instead of sampling
  /// the head again. Samples of another head or grid are never used (the stage's key is the head
  /// object and the grid).
  /// \pre `samples` is not null.
  void adoptSamples(std::shared_ptr<const HeadSamples> samples);

  /// \brief Checks every parameter's range, naming the key at fault.
  static Expected<void> validate(const HairstyleDocument& document);

 private:
  struct Cache;
  PipelineOptions options_;
  std::unique_ptr<Cache> cache_;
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
