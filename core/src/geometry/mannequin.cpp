// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/geometry/mannequin.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "hf/assert.h"
#include "hf/geometry/head_model.h"

// The mannequin is a star-shaped surface: every vertex is centre + r(d) * d for a unit direction
// d, where r(d) is the outermost zero of a smooth implicit head function along the ray from the
// centre. Each triangle lies in the cone its three directions span, and those cones tile space
// without overlap, so the mesh is closed, genus 0, outward oriented and free of
// self-intersections by construction, whatever the implicit function looks like. The implicit
// function is a smooth union of ellipsoids and rounded cones placed after adult head landmarks;
// it is shaped so that the whole surface is visible from the centre (r(d) has no jumps).
//
// The directions are an icosphere's, moved twice: a conformal zoom toward the face puts more,
// equally shaped triangles where the features are, and a warp of the polar angle undoes the
// radial projection's stretch band by band, so the neck and the crown, which the centre sees
// under small solid angles, are not starved of triangles.

namespace hf {
namespace {

/// Below this |u / radii| the ellipsoid distance estimate has no gradient (the centre).
constexpr double kMinGradient = 1e-12;
/// How close to -1 the cosine to the face direction may come before the zoom is singular
/// (the point opposite the face is left as it is).
constexpr double kOppositeFace = 1e-12;
/// |y| (metres) below which a vertex of the flat cut is snapped onto y = 0.
constexpr double kCutSnap = 1e-7;

using Vec3 = Eigen::Vector3d;

// === Implicit head: negative inside, roughly a distance in metres near the surface

/// Polynomial smooth minimum (blend radius `k`, metres).
double smoothMin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * h * h * k;
}

double smoothMax(double a, double b, double k) { return -smoothMin(-a, -b, k); }

/// An ellipsoid with centre, radii and a tilt about the x axis (radians, positive turns +z
/// toward -y, i.e. tips the front down).
struct Ellipsoid {
  Vec3 centre;
  Vec3 radii;
  double tilt = 0.0;
};

/// Bound-preserving ellipsoid distance estimate (exact on the surface, sign correct).
double ellipsoidField(const Vec3& p, const Ellipsoid& e) {
  Vec3 q = p - e.centre;
  if (e.tilt != 0.0) {
    const double c = std::cos(e.tilt);
    const double s = std::sin(e.tilt);
    q = Vec3(q.x(), c * q.y() + s * q.z(), -s * q.y() + c * q.z());
  }
  const Vec3 u = q.cwiseQuotient(e.radii);
  const double k0 = u.norm();
  const double k1 = u.cwiseQuotient(e.radii).norm();
  if (k1 < kMinGradient) return -e.radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

/// A cone with rounded ends from `a` (radius `ra`) to `b` (radius `rb`), approximated.
double roundConeField(const Vec3& p, const Vec3& a, double ra, const Vec3& b, double rb) {
  const Vec3 ba = b - a;
  const double h = std::clamp((p - a).dot(ba) / ba.squaredNorm(), 0.0, 1.0);
  return (p - a - h * ba).norm() - (ra + (rb - ra) * h);
}

Vec3 mirrored(const Vec3& p) { return {std::abs(p.x()), p.y(), p.z()}; }

// Landmarks (metres), after adult anthropometric profiles: crown y = 0.30, forehead hairline
// 0.255, brow 0.205, eyes 0.185, nose tip 0.152, nose base 0.138, mouth 0.114, chin 0.07; ears
// from 0.13 up to 0.186, where the default hairline rule ends at the sides; the neck from the
// jaw down to the cut at y = 0.
const Ellipsoid kCranium{{0.0, 0.1985, -0.012}, {0.083, 0.100, 0.097}};
constexpr double kCraniumHalfWidth = 0.0785;  // parietal sides are flattened to this
const Ellipsoid kForehead{{0.0, 0.234, 0.028}, {0.061, 0.060, 0.063}};
const Ellipsoid kBrow{{0.0, 0.203, 0.076}, {0.050, 0.012, 0.014}};
const Ellipsoid kMidFace{{0.0, 0.160, 0.020}, {0.064, 0.050, 0.068}};
const Ellipsoid kCheek{{0.044, 0.168, 0.050}, {0.022, 0.017, 0.024}};
const Ellipsoid kMuzzle{{0.0, 0.122, 0.045}, {0.034, 0.030, 0.048}};
const Ellipsoid kLowerCheek{{0.034, 0.128, 0.030}, {0.028, 0.030, 0.040}};
const Ellipsoid kChin{{0.0, 0.090, 0.067}, {0.021, 0.016, 0.021}};
const Ellipsoid kUpperLip{{0.0, 0.1205, 0.0895}, {0.021, 0.0060, 0.0075}};
const Ellipsoid kLowerLip{{0.0, 0.1080, 0.0875}, {0.018, 0.0065, 0.0075}};
const Ellipsoid kNoseBase{{0.0, 0.1455, 0.095}, {0.0155, 0.0095, 0.013}};
const Ellipsoid kNoseTip{{0.0, 0.150, 0.106}, {0.009, 0.009, 0.009}};
const Ellipsoid kEyeSocket{{0.032, 0.187, 0.095}, {0.016, 0.011, 0.012}};
const Ellipsoid kEyeball{{0.032, 0.186, 0.075}, {0.012, 0.012, 0.012}};
const Ellipsoid kEar{{0.074, 0.158, -0.014}, {0.012, 0.028, 0.018}, -0.2};
const Ellipsoid kConcha{{0.088, 0.153, -0.009}, {0.008, 0.013, 0.008}, -0.2};
const Vec3 kNasion{0.0, 0.191, 0.085};
const Vec3 kNoseBridgeEnd{0.0, 0.156, 0.103};
const Vec3 kChinPoint{0.0, 0.089, 0.060};
const Vec3 kGonion{0.043, 0.102, -0.020};

double neckField(const Vec3& p) {
  // An elliptic column leaning slightly forward and flaring a little toward the cut, which is
  // flat at y = 0 with a rounded rim; closed inside the head at the top.
  const double axisZ = -0.030 + 0.12 * p.y();
  const double flare = 1.0 + 0.10 * std::clamp((0.09 - p.y()) / 0.09, 0.0, 1.0);
  const double rx = 0.048 * flare;
  const double rz = 0.053 * flare;
  const double ex = p.x() / rx;
  const double ez = (p.z() - axisZ) / rz;
  const double column = (std::sqrt(ex * ex + ez * ez) - 1.0) * rx;
  const double cut = smoothMax(column, -p.y(), 0.03);
  return smoothMax(cut, p.y() - 0.17, 0.02);
}

double headField(const Vec3& p) {
  const Vec3 m = mirrored(p);
  double skull = smoothMax(ellipsoidField(p, kCranium), m.x() - kCraniumHalfWidth, 0.035);
  skull = smoothMin(skull, ellipsoidField(p, kForehead), 0.03);
  skull = smoothMin(skull, ellipsoidField(p, kBrow), 0.02);
  double face = smoothMin(ellipsoidField(p, kMidFace), ellipsoidField(m, kCheek), 0.02);
  const double mandible = roundConeField(m, kChinPoint, 0.017, kGonion, 0.016);
  face = smoothMin(face, mandible, 0.03);
  face = smoothMin(face, ellipsoidField(m, kLowerCheek), 0.025);
  face = smoothMin(face, ellipsoidField(p, kMuzzle), 0.03);
  face = smoothMin(face, ellipsoidField(p, kChin), 0.02);
  double head = smoothMin(skull, face, 0.03);
  head = smoothMax(head, -ellipsoidField(m, kEyeSocket), 0.008);
  head = smoothMin(head, ellipsoidField(m, kEyeball), 0.006);
  double nose = smoothMin(roundConeField(p, kNasion, 0.006, kNoseBridgeEnd, 0.008),
                          ellipsoidField(p, kNoseTip), 0.006);
  nose = smoothMin(nose, ellipsoidField(p, kNoseBase), 0.006);
  head = smoothMin(head, nose, 0.015);
  // Lips follow the dental arch: bend their frame back with the square of x.
  const Vec3 arch(p.x(), p.y(), p.z() + 12.0 * p.x() * p.x());
  const double lips =
      smoothMin(ellipsoidField(arch, kUpperLip), ellipsoidField(arch, kLowerLip), 0.002);
  head = smoothMin(head, lips, 0.008);
  const double ear = smoothMax(ellipsoidField(m, kEar), -ellipsoidField(m, kConcha), 0.004);
  head = smoothMin(head, ear, 0.010);
  return smoothMin(head, neckField(p), 0.03);
}

// === Radial projection

/// Viewpoint every part of the head is visible from (inside the skull, above the neck axis).
const Vec3 kCentre{0.0, 0.140, 0.0};
/// Direction the conformal zoom concentrates vertices toward (the face), and its factor.
const Vec3 kFaceFocus = Vec3(0.0, -0.1, 1.0).normalized();
constexpr double kFaceZoom = 1.6;
constexpr double kMaxRadius = 0.26;  // beyond every part of the head, metres
constexpr double kMarchStep = 0.002;
constexpr int kBisections = 22;

/// Distance from the centre to the outermost zero of the head function along unit `d`.
double surfaceRadius(const Vec3& d) {
  double outer = kMaxRadius;
  HF_ASSERT(headField(kCentre + outer * d) > 0.0, "mannequin ray starts inside the head");
  // March inward in steps no longer than half the field value (a distance estimate), so no
  // part of the head thicker than kMarchStep is stepped over.
  double value = headField(kCentre + outer * d);
  double inner = outer - std::max(kMarchStep, 0.5 * value);
  while ((value = headField(kCentre + inner * d)) > 0.0) {
    outer = inner;
    inner -= std::max(kMarchStep, 0.5 * value);
    HF_ASSERT(inner > 0.0, "mannequin centre is outside the head");
  }
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (inner + outer);
    (headField(kCentre + mid * d) > 0.0 ? outer : inner) = mid;
  }
  return 0.5 * (inner + outer);
}

/// Unit direction at polar angle `psi` from -y (0 points down the neck) and azimuth `theta`
/// from +z (the face) toward +x.
Vec3 direction(double psi, double theta) {
  return {std::sin(psi) * std::sin(theta), -std::cos(psi), std::sin(psi) * std::cos(theta)};
}

/// Conformal map of the unit sphere that pulls directions toward `kFaceFocus`, raising the
/// vertex density there by kFaceZoom^2 (and lowering it as much at the back of the head).
/// Stereographic projection from -focus, scaling by 1 / kFaceZoom, and back; being conformal it
/// keeps triangles' shapes.
Vec3 zoomTowardFace(const Vec3& d) {
  const Vec3 f = kFaceFocus;
  const Vec3 e1 = f.unitOrthogonal();
  const Vec3 e2 = f.cross(e1);
  const double dz = d.dot(f);
  if (dz <= -1.0 + kOppositeFace) return d;
  const double sx = d.dot(e1) / (1.0 + dz) / kFaceZoom;
  const double sy = d.dot(e2) / (1.0 + dz) / kFaceZoom;
  const double s2 = sx * sx + sy * sy;
  return ((2.0 * sx) * e1 + (2.0 * sy) * e2 + (1.0 - s2) * f) / (1.0 + s2);
}

/// Re-spaces polar angles (from -y) so that, band by band, vertex density follows the face zoom
/// alone: it cancels the stretch of the radial projection, which otherwise starves the neck and
/// the crown (seen from the centre under small solid angles) of vertices.
///
/// Directions are built as zoomTowardFace(direction(warp(psi), theta)). A cell of the (psi,
/// theta) grid costs its head area times the ratio of its sphere area before and after the zoom;
/// the warp makes the cost below each latitude proportional to the sphere area below it.
class LatitudeWarp {
 public:
  LatitudeWarp() : cumulative_(kRings + 1, 0.0) {
    Ring previous = ring(0);
    for (int k = 1; k <= kRings; ++k) {
      Ring current = ring(k);
      double band = 0.0;
      for (std::size_t j = 0; j < kSectors; ++j) {
        const std::size_t jn = (j + 1) % kSectors;
        const double head = quadArea(previous.points[j], previous.points[jn], current.points[j],
                                     current.points[jn]);
        const double before = quadArea(previous.plain[j], previous.plain[jn], current.plain[j],
                                       current.plain[jn]);
        const double after = quadArea(previous.zoomed[j], previous.zoomed[jn], current.zoomed[j],
                                      current.zoomed[jn]);
        const Vec3 mid = 0.25 * (previous.points[j] + previous.points[jn] + current.points[j] +
                                 current.points[jn]);
        if (after > 0.0) band += importance(mid) * head * before / after;
      }
      cumulative_[static_cast<std::size_t>(k)] =
          cumulative_[static_cast<std::size_t>(k - 1)] + band;
      previous = std::move(current);
    }
    const double total = cumulative_.back();
    for (double& a : cumulative_) a /= total;
  }

  /// Warped polar angle for the unit-sphere polar angle `psi` (both from -y, radians).
  double operator()(double psi) const {
    const double target = 0.5 * (1.0 - std::cos(psi));  // sphere area fraction below psi
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), target);
    if (it == cumulative_.begin()) return 0.0;
    if (it == cumulative_.end()) return std::numbers::pi;
    const auto k = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
    const double span = cumulative_[k + 1] - cumulative_[k];
    const double f = span > 0.0 ? (target - cumulative_[k]) / span : 0.0;
    return (static_cast<double>(k) + f) * std::numbers::pi / kRings;
  }

 private:
  static constexpr int kRings = 120;
  static constexpr std::size_t kSectors = 48;

  struct Ring {
    std::vector<Vec3> plain;   ///< unit directions before the zoom
    std::vector<Vec3> zoomed;  ///< unit directions after the zoom
    std::vector<Vec3> points;  ///< head surface points
  };

  static Ring ring(int k) {
    Ring r;
    for (std::size_t j = 0; j < kSectors; ++j) {
      const double theta = 2.0 * std::numbers::pi * static_cast<double>(j) / kSectors;
      const Vec3 plain = direction(std::numbers::pi * k / kRings, theta);
      const Vec3 zoomed = zoomTowardFace(plain);
      r.plain.push_back(plain);
      r.zoomed.push_back(zoomed);
      r.points.push_back(kCentre + surfaceRadius(zoomed) * zoomed);
    }
    return r;
  }

  /// Relative vertex density wanted at head point `p`: the plain neck needs less than the head.
  static double importance(const Vec3& p) {
    return 0.5 + 0.5 * std::clamp((p.y() - 0.04) / 0.06, 0.0, 1.0);
  }

  static double quadArea(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& e) {
    return 0.5 * ((b - a).cross(c - a).norm() + (e - b).cross(c - b).norm());
  }

  std::vector<double> cumulative_;  ///< cost below ring k, as a fraction of the total
};

// === Icosphere

struct Icosphere {
  std::vector<Vec3> directions;
  std::vector<std::array<std::int32_t, 3>> faces;
};

Icosphere icosphere(int level) {
  Icosphere ico;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  ico.directions = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  ico.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11},
               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},  {3, 6, 8},  {3, 8, 9},
               {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},  {9, 8, 1}};
  for (auto& d : ico.directions) d.normalize();
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> midpoints;
    const auto midpoint = [&](std::int32_t a, std::int32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      ico.directions.push_back((ico.directions[static_cast<std::size_t>(a)] +
                                ico.directions[static_cast<std::size_t>(b)])
                                   .normalized());
      const auto id = static_cast<std::int32_t>(ico.directions.size() - 1);
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<std::array<std::int32_t, 3>> next;
    next.reserve(ico.faces.size() * 4);
    for (const auto& f : ico.faces) {
      const std::int32_t a = midpoint(f[0], f[1]);
      const std::int32_t b = midpoint(f[1], f[2]);
      const std::int32_t c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    ico.faces = std::move(next);
  }
  return ico;
}

}  // namespace

TriangleMesh mannequinHead(const MannequinOptions& options) {
  HF_ASSERT(options.subdivisions >= 0 && options.subdivisions <= 8,
            "mannequin subdivisions must be in [0, 8]");
  const Icosphere ico = icosphere(options.subdivisions);
  const LatitudeWarp warp;

  TriangleMesh mesh;
  mesh.vertices.reserve(ico.directions.size());
  for (const Vec3& u : ico.directions) {
    const double psi = std::acos(std::clamp(-u.y(), -1.0, 1.0));
    const double theta = std::atan2(u.x(), u.z());
    const Vec3 d = zoomTowardFace(direction(warp(psi), theta));
    Vec3 p = kCentre + surfaceRadius(d) * d;
    if (std::abs(p.y()) < kCutSnap) p.y() = 0.0;  // the flat cut lies exactly on y = 0
    mesh.vertices.push_back(p);
  }
  mesh.faces = ico.faces;

  mesh.groupNames = {"scalp", "skin"};
  mesh.groups.assign(mesh.faces.size(), 1);
  for (const std::int32_t f : scalpFacesByRule(mesh, HairlineRule{})) {
    mesh.groups[static_cast<std::size_t>(f)] = 0;
  }
  return mesh;
}

}  // namespace hf
