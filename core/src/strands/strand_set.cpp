// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/strands/strand_set.h"

#include "hf/assert.h"

namespace hf {

const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::WeakField: return "weak_field";
    case StopReason::MaxNodes: return "max_nodes";
    case StopReason::LeftGrid: return "left_grid";
    case StopReason::Collision: return "collision";
    case StopReason::MemberLength: return "member_length";
    case StopReason::Cut: return "cut";
  }
  return "unknown";
}

void StrandSet::add(const std::vector<Eigen::Vector3d>& strandPoints, std::int32_t wispId,
                    bool isMaster, StopReason reason) {
  HF_ASSERT(!strandPoints.empty(), "a strand has at least its root");
  points.insert(points.end(), strandPoints.begin(), strandPoints.end());
  offsets.push_back(static_cast<std::uint32_t>(points.size()));
  wisp.push_back(wispId);
  master.push_back(isMaster ? 1 : 0);
  stop.push_back(reason);
}

void StrandSet::append(const StrandSet& other) {
  const auto base = static_cast<std::uint32_t>(points.size());
  points.insert(points.end(), other.points.begin(), other.points.end());
  for (std::size_t i = 1; i < other.offsets.size(); ++i) offsets.push_back(base + other.offsets[i]);
  wisp.insert(wisp.end(), other.wisp.begin(), other.wisp.end());
  master.insert(master.end(), other.master.begin(), other.master.end());
  stop.insert(stop.end(), other.stop.begin(), other.stop.end());
}

std::size_t StrandSet::memoryBytes() const noexcept {
  return points.capacity() * sizeof(Eigen::Vector3d) + offsets.capacity() * sizeof(std::uint32_t) +
         wisp.capacity() * sizeof(std::int32_t) + master.capacity() + stop.capacity();
}

}  // namespace hf
