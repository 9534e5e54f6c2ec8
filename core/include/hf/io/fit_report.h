// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/fit/hairstyle_fit.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Result

/// \brief A fit and how well the hair grown from it matches its input (issue 11 §4): what
/// `hairflow fit` and Python's `hairflow.fit` report.
struct FitRun {
  HairstyleFit fit;          ///< the fitted document and its guides
  std::size_t inputStrands = 0;
  std::size_t inputPoints = 0;
  std::size_t grownStrands = 0;  ///< strands grown from the fitted document (masters and members)
  std::size_t grownPoints = 0;
  FitDistances distances;    ///< input (scaled to metres) against the grown hair, both ways
  double fitSeconds = 0.0;   ///< fitHairstyle, head loading included
  double growSeconds = 0.0;  ///< the pipeline run on the fitted document
  double measureSeconds = 0.0;  ///< fitDistances
};

// === Fit, regrow, measure

/// \brief The settings a fit keeps from `document` (head, grid, field, growth, wisps, seed):
/// its curves and edits dropped, its head and scalp mesh paths made absolute against `folder`
/// (the document's own), so the fit and its written document can live anywhere.
HairstyleDocument fitSettings(HairstyleDocument document, const std::filesystem::path& folder);

/// \brief Fits a document to `strands` on the head of `base` (its `head` resolved in
/// `baseDir`), grows the fitted document and measures both distances.
/// \param cacheDir the head-samples cache folder (empty: off).
/// \returns the errors of loadHead, fitHairstyle and Pipeline::run, one line each; an error
///   when the fitted document grows no strand.
Expected<FitRun> fitAndRegrow(const StrandSet& strands, const HairstyleDocument& base,
                              const std::filesystem::path& baseDir, const FitOptions& options,
                              const std::filesystem::path& cacheDir = {});

/// \brief The JSON report of `run`: input counts (with `skipped`, the file's strands of fewer
/// than two points), guides, curves by kind, both distance summaries in millimetres, every
/// guide, and seconds per step (`readSeconds` for reading the strand file).
std::string formatFitReport(const FitRun& run, std::size_t skipped, double readSeconds);

}  // namespace hf
