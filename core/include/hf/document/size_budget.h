// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

#include "hf/document/hairstyle_document.h"
#include "hf/expected.h"
#include "hf/geometry/head_model.h"

namespace hf {

// === Size limits: what a document may make the pipeline allocate

/// \brief The most nodes a field grid may have (`grid.cell` and `grid.padding` over the scalp's
/// box); measured 134 bytes a node for the head samples and the field, so about 1.1 GB.
inline constexpr std::int64_t kMaxGridNodes = 8LL * 1024 * 1024;
/// \brief The most memory a document may need at the pipeline's peak, bytes (4 GB).
inline constexpr double kMemoryBudgetBytes = 4e9;

/// \brief A document's peak memory, estimated from its sizes alone before anything is allocated.
///
/// Every strand is counted at `growth.max_nodes` (the most it may grow), so this is an upper
/// bound. The per-item bytes are measured (`/usr/bin/time -v hairflow generate ... --out x.obj`
/// over K, N and max_nodes, fitted; see docs/document-format.md): peak resident memory while the
/// most expensive format (.obj, .vtp) is written, with masters, members, the exported copy and
/// the format's text buffer alive together.
struct MemoryEstimate {
  double gridBytes = 0.0;    ///< head samples and field
  double regionBytes = 0.0;  ///< scalp samples, the regions and the masters
  double strandBytes = 0.0;  ///< members, the exported copy of every strand and its text
  double fixedBytes = 0.0;   ///< the program, the head and its spatial indices
  std::int64_t strands = 0;  ///< wisps.count x the strands grown per wisp
  std::int64_t nodes = 0;    ///< strands x growth.max_nodes
  double total() const noexcept { return gridBytes + regionBytes + strandBytes + fixedBytes; }
};

/// \brief Estimates the peak memory of `document` with a field grid of `gridNodes` nodes (0 when
/// the grid is not known yet: then only the strands, regions and fixed part are counted).
/// \pre the document's sizes are in range (validateDocument checks them first).
MemoryEstimate estimateMemory(const HairstyleDocument& document, std::int64_t gridNodes = 0);

/// \brief Nodes of the field grid that `document` asks for over `covered` (the pipeline's
/// fieldGridBox: the scalp's box grown to hold the curves) plus grid.padding, as
/// Grid::covering lays it out; 0 when the grid keys are out of range (their own check reports it).
std::int64_t gridNodesFor(const HairstyleDocument& document, const Box3& covered);
/// \brief The same over `head`'s scalp box alone (a document whose curves lie within it).
std::int64_t gridNodesFor(const HairstyleDocument& document, const HeadModel& head);

/// \brief Refuses a document whose estimated peak memory is over kMemoryBudgetBytes, with one
/// line naming the key most above its default and the keys that lower it, e.g.
/// `wisps.count: 20000 wisps x 100 strands x 25 nodes need up to about 6.7 GB, over the 4.0 GB
/// limit (lower wisps.count, wisps.strands or growth.max_nodes)`, naming the grid's nodes when
/// it is counted (the grid alone stays under the budget: kMaxGridNodes caps it). Costs a few
/// multiplications, allocates nothing.
Expected<void> checkSizeBudget(const HairstyleDocument& document, std::int64_t gridNodes = 0);
/// \brief The same with the real grid over `covered` (the pipeline calls this before sampling,
/// with the box its grid covers); a grid over kMaxGridNodes is left to the grid's own check,
/// which names `grid.cell`, `grid.padding` or the curve that reaches too far.
Expected<void> checkSizeBudget(const HairstyleDocument& document, const Box3& covered);
/// \brief The same over `head`'s scalp box alone.
Expected<void> checkSizeBudget(const HairstyleDocument& document, const HeadModel& head);

}  // namespace hf
