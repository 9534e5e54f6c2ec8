// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/curl.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "hf/constraints/curve_geometry.h"

namespace hf {
namespace {

/// Length of a frame's x axis below which it has no direction (a fallback axis is taken).
constexpr double kMinFrameAxis = 1e-9;
/// Relative slack on the wanted segment length: a strand this close to it is not resampled.
constexpr double kSegmentSlack = 1e-9;
/// Length of the transported frame vector below which a new one is chosen.
constexpr double kMinTransported = 1e-12;

}  // namespace

std::vector<Eigen::Vector3d> curlStrand(const std::vector<Eigen::Vector3d>& strand,
                                        const CurlParams& params, const Eigen::Vector3d& upTarget) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  constexpr double kFrameCarry = 1.0;  // weight of the previous x (see below)
  std::vector<Eigen::Vector3d> out = strand;
  if (strand.size() < 2 || !(params.amplitude > 0.0) || !(params.frequency > 0.0)) return out;
  const double A = params.amplitude, P = params.frequency;
  // The frames first, then the offsets. x = UP x z, blended with the previous x carried onto
  // this node's plane: where the strand runs nearly along UP (leaving the scalp radially) UP x z
  // turns fast and the paper's frame would spin the helix' axis round, a kink in the hair;
  // elsewhere the blend barely moves x. UP x z changes sign where the strand passes UP's
  // direction (as it leaves the scalp): against the carried x the blend is a saddle that holds,
  // then swings half a turn within a few nodes further down (a kink, a segment twice the
  // helix' step). So UP x z is taken with the sign that agrees with the carried x, and at the
  // end the whole frame is turned half a turn about the strand if it disagrees with UP x z
  // where that is well defined (weighted by |UP x z|): y = z x x then points towards UP along
  // the strand, as the paper's frame does, and the helix (offset by -A y) stays outside.
  std::vector<Eigen::Vector3d> xs(strand.size(), Eigen::Vector3d::Zero());
  std::vector<bool> framed(strand.size(), false);
  Eigen::Vector3d lastX = Eigen::Vector3d::Zero();
  Eigen::Vector3d lastZ = Eigen::Vector3d::Zero();
  double agreement = 0.0;  // sum of (UP x z) . x
  for (std::size_t i = 1; i < strand.size(); ++i) {
    // Frame at P_i: z from P_i to P_i+1 (the last node reuses the previous segment). A
    // zero-length segment has no direction: it keeps the last one, and before any there is
    // nothing to curl about, so the node stays.
    const Eigen::Vector3d segment =
        i + 1 < strand.size() ? strand[i + 1] - strand[i] : strand[i] - strand[i - 1];
    const double segmentLength = segment.norm();
    if (segmentLength > 0.0 && std::isfinite(segmentLength)) {
      lastZ = segment / segmentLength;
    } else if (lastZ.isZero(0.0)) {
      continue;
    }
    const Eigen::Vector3d z = lastZ;
    const Eigen::Vector3d up = upTarget - strand[i];
    const Eigen::Vector3d paper = up.norm() > 0.0 ? Eigen::Vector3d(up.normalized().cross(z)) : Eigen::Vector3d::Zero();
    Eigen::Vector3d x = paper;
    if (lastX.norm() > 0.0) {
      const Eigen::Vector3d carried = lastX - lastX.dot(z) * z;
      if (x.dot(carried) < 0.0) x = -x;
      x += kFrameCarry * carried;
    }
    if (x.norm() < kMinFrameAxis) x = lastX.norm() > 0.0 ? lastX : z.unitOrthogonal();
    x.normalize();
    lastX = x;
    agreement += paper.dot(x);
    xs[i] = x;
    framed[i] = true;
  }
  const double turn = agreement < 0.0 ? -1.0 : 1.0;
  double t = 0.0;  // arc length from the root
  lastZ.setZero();
  for (std::size_t i = 1; i < strand.size(); ++i) {
    t += (strand[i] - strand[i - 1]).norm();
    const Eigen::Vector3d segment =
        i + 1 < strand.size() ? strand[i + 1] - strand[i] : strand[i] - strand[i - 1];
    const double segmentLength = segment.norm();
    if (segmentLength > 0.0 && std::isfinite(segmentLength)) lastZ = segment / segmentLength;
    if (!framed[i]) continue;
    const Eigen::Vector3d x = turn * xs[i];
    const Eigen::Vector3d y = lastZ.cross(x);
    // Equation (4) twice: phi_x = 0, Bias_x = 0; phi_y = pi/2, Bias_y = -A (zero at the root).
    const double offsetX = A * std::sin(kTwoPi * P * t);
    const double offsetY = A * std::sin(kTwoPi * P * t + 0.5 * kTwoPi / 2.0) - A;
    out[i] = strand[i] + offsetX * x + offsetY * y;
  }
  return out;
}

std::vector<Eigen::Vector3d> resampleForCurl(const std::vector<Eigen::Vector3d>& strand, double frequency,
                                             std::size_t maxNodes) {
  if (strand.size() < 2 || !(frequency > 0.0) || !std::isfinite(frequency)) return strand;
  double length = 0.0, longest = 0.0;
  for (std::size_t i = 1; i < strand.size(); ++i) {
    const double segment = (strand[i] - strand[i - 1]).norm();
    length += segment;
    longest = std::max(longest, segment);
  }
  const double wanted = 1.0 / (kCurlSegmentsPerPeriod * frequency);
  if (!(length > 0.0) || !std::isfinite(length) || longest <= wanted * (1.0 + kSegmentSlack))
    return strand;
  const double finest = length / static_cast<double>(std::max<std::size_t>(2, maxNodes) - 1);
  // Two light smoothing passes spread each grown corner over a few of the new nodes, so the
  // frames (whose z is the next segment) turn gradually instead of jumping there.
  return resampleCurve(strand, std::max(wanted, finest), 2);
}

namespace {

/// Arc length at every node of a polyline.
std::vector<double> arcAt(const std::vector<Eigen::Vector3d>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  return s;
}

/// The integral of a polyline's points over a parameter s ascending along it (by default its
/// arc length), from s[0] to any s: exact for the piecewise-linear curve, so a box average over
/// a window is exact too.
class ArcIntegral {
 public:
  explicit ArcIntegral(const std::vector<Eigen::Vector3d>& p) : ArcIntegral(p, arcAt(p)) {}
  ArcIntegral(const std::vector<Eigen::Vector3d>& p, std::vector<double> s)
      : p_(p), s_(std::move(s)), prefix_(p.size()) {
    prefix_[0].setZero();
    for (std::size_t j = 1; j < p.size(); ++j) {
      prefix_[j] = prefix_[j - 1] + 0.5 * (s_[j] - s_[j - 1]) * (p[j - 1] + p[j]);
    }
  }
  const std::vector<double>& arc() const { return s_; }
  Eigen::Vector3d operator()(double s) const {
    if (s <= s_.front()) return Eigen::Vector3d::Zero();
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    if (it == s_.end()) return prefix_.back();
    const auto j = static_cast<std::size_t>(it - s_.begin()) - 1;
    const double len = s_[j + 1] - s_[j];
    const double f = len > 0.0 ? (s - s_[j]) / len : 0.0;
    return prefix_[j] + len * (f * p_[j] + 0.5 * f * f * (p_[j + 1] - p_[j]));
  }

 private:
  const std::vector<Eigen::Vector3d>& p_;
  std::vector<double> s_;
  std::vector<Eigen::Vector3d> prefix_;
};

/// Positions along `a` (ascending) where `y` crosses zero, ignoring excursions within ±noise.
std::vector<double> zeroCrossings(const std::vector<double>& a, const std::vector<double>& y, double noise) {
  std::vector<double> out;
  int sign = 0;
  std::size_t last = 0;  // the last node beyond the noise band
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i]) <= noise) continue;
    const int s = y[i] > 0.0 ? 1 : -1;
    if (sign != 0 && s != sign) {
      // The crossing between the last sign change of the samples from `last` to i.
      std::size_t k = i;
      while (k > last + 1 && (y[k - 1] > 0.0 ? 1 : -1) == s) --k;
      const double y0 = y[k - 1], y1 = y[k];
      const double t = y0 != y1 ? y0 / (y0 - y1) : 0.5;
      out.push_back(a[k - 1] + std::clamp(t, 0.0, 1.0) * (a[k] - a[k - 1]));
    }
    sign = s;
    last = i;
  }
  return out;
}

/// Twicing (Tukey): where the strand bends, a box average over `window` cuts the corner by
/// about W^2/24R; averaging the average again and taking 2 m - MA(m) removes that first-order
/// bias. It needs one window more of strand, so a strand too short keeps the plain average
/// (`nodes` and `axis` unchanged). `s` is the strand's arc length at every node.
void applyTwicing(const std::vector<double>& s, double window, std::vector<std::size_t>& nodes,
                  std::vector<Eigen::Vector3d>& axis) {
  std::vector<double> sAxis(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) sAxis[k] = s[nodes[k]];
  const ArcIntegral again(axis, sAxis);
  std::vector<std::size_t> twiceNodes;
  std::vector<Eigen::Vector3d> twiceAxis;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (sAxis[k] < sAxis.front() + 0.5 * window || sAxis[k] > sAxis.back() - 0.5 * window) continue;
    twiceNodes.push_back(nodes[k]);
    twiceAxis.push_back(2.0 * axis[k] -
                        (again(sAxis[k] + 0.5 * window) - again(sAxis[k] - 0.5 * window)) / window);
  }
  if (twiceNodes.size() >= 5 && s[twiceNodes.back()] - s[twiceNodes.front()] >= 1.5 * window) {
    nodes = std::move(twiceNodes);
    axis = std::move(twiceAxis);
  }
}

/// The axis window's stretch (see measureCurl) is iterated until it moves by less than this
/// fraction, or for this many rounds.
constexpr double kStretchTolerance = 1e-4;
constexpr int kStretchRounds = 40;

/// Slack (metres of axis length) that still counts a period ending at the axis' end as whole.
constexpr double kWholePeriodSlack = 1e-12;

/// The amplitude's sum: the peak of `distance` (refined by a parabola through a local maximum
/// and its neighbours) in every whole period of `measuredPeriod` along the axis arc `a`, summed;
/// `periods` is set to how many whole periods there were.
double sumOfPeriodPeaks(const std::vector<double>& a, const std::vector<double>& distance,
                        double measuredPeriod, int& periods) {
  const std::size_t n = distance.size();
  double sum = 0.0;
  periods = 0;
  std::size_t k = 0;
  for (double from = a.front(); from + measuredPeriod <= a.back() + kWholePeriodSlack;
       from += measuredPeriod) {
    double peak = 0.0;
    for (; k < n && a[k] < from + measuredPeriod; ++k) {
      double p = distance[k];
      if (k > 0 && k + 1 < n && distance[k] >= distance[k - 1] && distance[k] >= distance[k + 1]) {
        const double curve = distance[k - 1] - 2.0 * distance[k] + distance[k + 1];
        if (curve < 0.0) {
          const double diff = distance[k + 1] - distance[k - 1];
          p = distance[k] - diff * diff / (8.0 * curve);
        }
      }
      peak = std::max(peak, p);
    }
    sum += peak;
    ++periods;
  }
  return sum;
}

}  // namespace

CurlMeasurement measureCurl(const std::vector<Eigen::Vector3d>& strand, double period) {
  CurlMeasurement out;
  if (strand.size() < 5 || !(period > 0.0) || !std::isfinite(period)) return out;
  const ArcIntegral integral(strand);
  const std::vector<double>& s = integral.arc();
  const double length = s.back();
  if (!(length > 0.0) || !std::isfinite(length)) return out;
  // The axis: a box average over one period, a window of the strand's own arc length. A helix
  // is longer than its axis (by about sqrt(1 + (2 pi P A)^2)), so the window is `period` times
  // that stretch, found as a fixed point: a window short of a whole turn leaves part of the helix
  // in the average, whose wiggle makes the axis longer and the next stretch too small again. It
  // must converge before the axis is used: a leftover wiggle is in phase with the helix and takes
  // from every distance, and twicing doubles it (three rounds left the measured A of a perfect
  // helix 11 % short).
  std::vector<std::size_t> nodes;
  std::vector<Eigen::Vector3d> axis;
  double stretch = 1.0;
  for (int round = 0; round < kStretchRounds; ++round) {
    const double window = period * stretch;
    nodes.clear();
    axis.clear();
    for (std::size_t i = 0; i < strand.size(); ++i) {
      if (s[i] < 0.5 * window || s[i] > length - 0.5 * window) continue;
      nodes.push_back(i);
      axis.push_back((integral(s[i] + 0.5 * window) - integral(s[i] - 0.5 * window)) / window);
    }
    if (axis.size() < 5) return out;
    const std::vector<double> along = arcAt(axis);
    if (!(along.back() > 0.0)) return out;
    const double next = (s[nodes.back()] - s[nodes.front()]) / along.back();
    const bool converged = std::abs(next - stretch) <= kStretchTolerance * stretch;
    stretch = next;
    if (converged) break;
  }
  applyTwicing(s, period * stretch, nodes, axis);
  const std::vector<double> a = arcAt(axis);
  // Offsets from the axis in a frame transported along it.
  const std::size_t n = axis.size();
  std::vector<double> distance(n), u(n), v(n);
  Eigen::Vector3d e1 = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d tangent =
        (axis[std::min(k + 1, n - 1)] - axis[k > 0 ? k - 1 : 0]).normalized();
    const Eigen::Vector3d d = strand[nodes[k]] - axis[k];
    distance[k] = d.norm();
    if (k == 0) e1 = tangent.unitOrthogonal();
    e1 -= e1.dot(tangent) * tangent;
    e1 = e1.norm() > kMinTransported ? Eigen::Vector3d(e1.normalized()) : tangent.unitOrthogonal();
    const Eigen::Vector3d e2 = tangent.cross(e1);
    u[k] = d.dot(e1);
    v[k] = d.dot(e2);
  }
  double energyU = 0.0, energyV = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    energyU += u[k] * u[k];
    energyV += v[k] * v[k];
  }
  const std::vector<double>& y = energyU >= energyV ? u : v;
  const double rms = std::sqrt(std::max(energyU, energyV) / static_cast<double>(n));
  const std::vector<double> crossings = zeroCrossings(a, y, 0.25 * rms);
  if (crossings.size() < 3) return out;
  const double half = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  if (!(half > 0.0)) return out;
  out.frequency = 1.0 / (2.0 * half);
  out.halfPeriods = static_cast<int>(crossings.size() - 1);
  int periods = 0;
  const double sum = sumOfPeriodPeaks(a, distance, 2.0 * half, periods);
  if (periods == 0) return out;
  out.amplitude = sum / static_cast<double>(periods);
  out.measured = true;
  return out;
}

CurlSummary summariseCurl(const CurlParams& params, const std::vector<std::vector<Eigen::Vector3d>>& curled) {
  CurlSummary out;
  out.fittedAmplitude = params.amplitude;
  out.fittedFrequency = params.frequency;
  out.wisps = curled.size();
  if (!(params.frequency > 0.0)) return out;
  double amplitude = 0.0, frequency = 0.0;
  for (const auto& strand : curled) {
    const CurlMeasurement m = measureCurl(strand, 1.0 / params.frequency);
    if (!m.measured) continue;
    ++out.measured;
    amplitude += m.amplitude;
    frequency += m.frequency;
  }
  if (out.measured > 0) {
    out.realisedAmplitude = amplitude / static_cast<double>(out.measured);
    out.realisedFrequency = frequency / static_cast<double>(out.measured);
  }
  return out;
}

std::string describeCurl(const CurlSummary& summary) {
  auto figures = [](double amplitude, double frequency) {
    char text[96];
    std::snprintf(text, sizeof text, "A %.1f mm, P %.0f /m", 1e3 * amplitude, frequency);
    return std::string(text);
  };
  std::string line = "curl " + figures(summary.fittedAmplitude, summary.fittedFrequency);
  const std::string wisps = std::to_string(summary.wisps) + (summary.wisps == 1 ? " wisp" : " wisps");
  if (summary.measured > 0) {
    line += "; " + wisps + " now " + figures(summary.realisedAmplitude, summary.realisedFrequency);
    if (summary.measured < summary.wisps) line += " (" + std::to_string(summary.measured) + " long enough to measure)";
  } else {
    line += "; " + wisps + ", too short to measure";
  }
  return line;
}

}  // namespace hf
