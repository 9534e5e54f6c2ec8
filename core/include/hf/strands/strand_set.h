// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace hf {

/// \brief Why a strand stopped growing. The integer values are the `stop` codes of every export.
enum class StopReason : std::uint8_t {
  WeakField = 0,     ///< |v(p)| < s (§1.2)
  MaxNodes = 1,      ///< reached the maximum node count
  LeftGrid = 2,      ///< the next node would leave the field grid
  Collision = 3,     ///< the step could not be kept outside the head
  MemberLength = 4,  ///< member strand: its own length drawn from [n - L, n] (§1.3)
  Cut = 5,           ///< shortened by a cut edit (§2.2.1)
};
inline constexpr int kStopReasonCount = 6;
/// \brief Lower-case name of a stop reason ("weak_field", "max_nodes", ...).
const char* stopReasonName(StopReason reason);

/// \brief Strands as flat arrays: points of strand i are points[offsets[i] .. offsets[i+1]),
/// root first.
/// \see Wang 2009, Sketch-Based Interactive Hairstyling, §1.1 (hair representation).
struct StrandSet {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::uint32_t> offsets{0};  ///< strandCount() + 1 entries
  std::vector<std::int32_t> wisp;         ///< wisp (scalp region) of each strand
  std::vector<std::uint8_t> master;       ///< 1 for master strands
  std::vector<StopReason> stop;           ///< why each strand stopped

  std::size_t strandCount() const noexcept { return offsets.size() - 1; }
  std::size_t pointCount() const noexcept { return points.size(); }
  std::size_t size(std::size_t strand) const noexcept { return offsets[strand + 1] - offsets[strand]; }
  const Eigen::Vector3d* begin(std::size_t strand) const noexcept {
    return points.data() + offsets[strand];
  }
  /// \brief Appends a strand (its points root first).
  void add(const std::vector<Eigen::Vector3d>& strandPoints, std::int32_t wispId, bool isMaster,
           StopReason reason);
  /// \brief Appends every strand of `other`.
  void append(const StrandSet& other);
  /// \brief Parameter s = k / (n - 1) of node k in a strand of n nodes, as the exports write it.
  static double parameter(std::size_t k, std::size_t n) noexcept {
    return n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
  }
  /// \brief Bytes held by the arrays (capacity, not size).
  std::size_t memoryBytes() const noexcept;
};

}  // namespace hf
