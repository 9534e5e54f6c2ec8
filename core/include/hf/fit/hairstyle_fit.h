// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <vector>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/fit/strand_distance.h"
#include "hf/geometry/head_model.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Options

/// \brief How a hairstyle document is fitted to existing strands.
struct FitOptions {
  int guides = 100;            ///< K: guide strands, one hairstyle curve and one wisp each
  double scale = 1.0;          ///< input coordinates times this are metres (0.01 for centimetres)
  double spacing = 0.005;      ///< a straight guide's curve keeps a point every this many metres
  double maxRootGap = 0.02;    ///< a strand whose root is farther than this from the scalp is left out
  double minCurlAmplitude = 0.002;  ///< a guide is a curl curve when its fitted A reaches this (m)
  int minCurlInflexions = 4;        ///< ... and its wave crosses its centre curve this often
};

// === Result

/// \brief One guide: the input strand a curve was made from.
struct FitGuide {
  std::size_t strand = 0;   ///< index in the (scaled) input
  std::size_t members = 0;  ///< input strands whose root is nearest this guide's root
  bool curl = false;        ///< written as a curl curve
  double amplitude = 0.0;   ///< the curl's fitted A, metres (0 for straight guides)
  double frequency = 0.0;   ///< the curl's fitted P, 1/metre
};

/// \brief A hairstyle document whose curves are guides chosen among existing strands.
struct HairstyleFit {
  HairstyleDocument document;   ///< `base` with curves, wisps.count and wisps.strands set
  std::vector<FitGuide> guides;  ///< one per curve, in curve order
  std::size_t used = 0;          ///< input strands with a root on the scalp and two points
  std::size_t leftOut = 0;       ///< input strands left out (root off the scalp, or one point)
};

// === Fit

/// \brief Chooses K guide strands spread over the scalp and writes them as the curves of a
/// document (§4 of issue 11): the fitted style is an ordinary, editable hairstyle.
///
/// Roots are clustered around K seeds picked by farthest-point sampling over the roots (from the
/// root nearest their centroid); each cluster's guide is the strand whose root is nearest the
/// cluster's mean root. A guide becomes a straight curve with its own 3D points (one every
/// `spacing`), or a curl curve (its points as they are) when fitCurl finds a wave of at least
/// `minCurlAmplitude` crossing its centre at least `minCurlInflexions` times. `wisps.count` is
/// K, so every guide seeds its own wisp, and `wisps.strands` the mean cluster size.
/// \returns an error naming what is wrong: no strand, K out of [1, strands], a bad scale, or
///   no strand root within `maxRootGap` of the scalp (wrong head or scale).
Expected<HairstyleFit> fitHairstyle(const StrandSet& strands, const HeadModel& head, HairstyleDocument base,
                                    const FitOptions& options = {});

/// \brief The input strands scaled to metres (`options.scale`), as fitHairstyle measures them.
StrandSet scaledStrands(const StrandSet& strands, double scale);

/// \brief How close grown hair lies to the strands it was fitted to: both directions.
struct FitDistances {
  DistanceSummary inputToGrown;  ///< every input point to the nearest grown strand
  DistanceSummary grownToInput;  ///< every grown point to the nearest input strand
};

/// \brief Both distance summaries between `input` (in metres) and `grown`.
/// \pre neither set is empty.
FitDistances fitDistances(const StrandSet& input, const StrandSet& grown);

}  // namespace hf
