// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace hf {

/// \brief The two offset functions of equation (4): same A and P, different φ and Bias.
///
/// We take φ_x = 0, Bias_x = 0 and φ_y = π/2, Bias_y = -A, so both offsets are zero at the root
/// (the root never moves) and the displaced strand winds around a helix of radius A whose
/// period along the strand is 1/P.
struct CurlParams {
  double amplitude = 0.0;  ///< A, metres
  double frequency = 0.0;  ///< P, cycles per metre of strand
};

/// \brief Offsets each node p of `strand` by Offset_x(t) x + Offset_y(t) y (§2.1.3), t the arc
/// length from the root, in the node's frame: z along the strand (P_i -> P_i+1), UP toward
/// `upTarget` (the scalp centroid), x = UP x z normalised, y = z x x. Where the strand runs
/// nearly along UP, UP x z swings round within a few nodes; x is therefore blended with the
/// previous node's x (carried onto this node's plane, weight 0.3 against |UP x z| <= 1), which
/// keeps the helix' axis from jumping there and barely moves x elsewhere.
/// The frames are those of the input strand.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.3, equation (4).
std::vector<Eigen::Vector3d> curlStrand(const std::vector<Eigen::Vector3d>& strand,
                                        const CurlParams& params, const Eigen::Vector3d& upTarget);

/// \brief Fewest segments per period 1/P a curled strand gets (see resampleForCurl).
constexpr int kCurlSegmentsPerPeriod = 8;

/// \brief `strand` resampled evenly along its length so that a period 1/P spans at least
/// kCurlSegmentsPerPeriod segments, or `strand` itself when its segments are already that short
/// (or P is not positive). Curling a strand whose steps are a large part of the period gives
/// angular zig-zags instead of waves; the resampled strand keeps its root and its end and gets
/// two light smoothing passes (resampleCurve), so its corners turn over a few nodes.
/// At most `maxNodes` nodes (the strand is resampled no finer than that).
std::vector<Eigen::Vector3d> resampleForCurl(const std::vector<Eigen::Vector3d>& strand, double frequency,
                                             std::size_t maxNodes = 4000);

// === Measuring a curl

/// \brief A curl as realised on a strand: what equation (4)'s A and 1/P came out as.
struct CurlMeasurement {
  bool measured = false;  ///< false when the strand is too short or too straight to measure
  double amplitude = 0.0;  ///< metres: mean over whole periods of the peak distance from the axis
  double frequency = 0.0;  ///< 1/metre: 1 / period along the axis (crossings are 1/(2P) apart)
  int halfPeriods = 0;     ///< half periods between the first and last crossing counted
};

/// \brief Measures the amplitude and frequency of the waves of `strand` (a curled master, for
/// instance), given the period it should have along its axis (`period`, metres, > 0: 1/P fitted).
///
/// The axis is the moving average of the strand over one period of its own arc length (the
/// period times the strand's length over its axis' length, found by three fixed-point rounds),
/// evaluated exactly on the polyline; only nodes whose whole window lies on the strand count.
/// The distance of each node from the axis gives the amplitude: its peak (refined by a parabola
/// through the neighbouring nodes) in every whole period of axis length, averaged over the
/// periods (as fitCurl takes A from the sketched waves' peaks; a helix of radius A and a planar
/// wave of amplitude A both measure A). The period is twice the mean spacing, along the axis,
/// of the zero crossings of the node's offset from the axis along a frame transported on the
/// axis (the component with the most energy; crossings closer than noise are ignored): a helix
/// of pitch 1/P and a planar wave of wavelength 1/P both measure P.
/// \returns `measured` false when fewer than three crossings (one whole period) are found.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §2.1.3 (A and 1/P read off a curve).
CurlMeasurement measureCurl(const std::vector<Eigen::Vector3d>& strand, double period);

/// \brief Fitted and realised curl of a curl curve or a curl edit, for reports.
struct CurlSummary {
  double fittedAmplitude = 0.0;    ///< A fitted to the stroke, metres
  double fittedFrequency = 0.0;    ///< P fitted to the stroke, 1/metre
  std::size_t wisps = 0;           ///< masters curled
  std::size_t measured = 0;        ///< of those, the masters measureCurl could measure
  double realisedAmplitude = 0.0;  ///< mean measured A over the measured masters (0 if none)
  double realisedFrequency = 0.0;  ///< mean measured P over the measured masters (0 if none)
};

/// \brief Measures every curled master of `curled` (measureCurl, with the fitted period) and
/// summarises them against the fitted `params`.
CurlSummary summariseCurl(const CurlParams& params, const std::vector<std::vector<Eigen::Vector3d>>& curled);

/// \brief One line for a report: "curl A 6.0 mm, P 40 /m; wisps now A 5.8 mm, P 41 /m"
/// ("; 3 wisps, too short to measure" when none could be measured).
std::string describeCurl(const CurlSummary& summary);

}  // namespace hf
