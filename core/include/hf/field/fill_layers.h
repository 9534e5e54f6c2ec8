// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <vector>

#include "hf/field/vector_field.h"

namespace hf {

// === The layers of equation (1)

/// \brief One layer of the fill: the nodes equation (1) set in the same pass.
struct FillLayer {
  std::int64_t nodes = 0;      ///< nodes set in this layer
  double meanMagnitude = 0.0;  ///< mean |V_i| over them
  double minMagnitude = 0.0;
  double maxMagnitude = 0.0;
};

/// \brief The layers of `field`'s fill, layer 0 first: entry k describes the nodes whose `hops`
/// is k. `hops` is exactly the layer index: layer 0 is the constrained nodes, and layer k + 1
/// is every node outside the head, not yet set, that is a 6-neighbour of a node of layer k
/// (so it is also the 6-connected hop distance from the nearest constraint around the head).
/// The mean magnitude of layer k falls by about σ per layer: the decay of equation (1).
/// \see §1.2 (equation (1)).
std::vector<FillLayer> fillLayers(const VectorField& field);

/// \brief `field` as it stood after layer `k`: nodes of later layers are zero and unreached
/// (`hops` = kUnreached), every other node as in `field`. Equation (1) reads only earlier
/// layers, so this is exactly the fill stopped after k layers, without recomputing it.
/// A negative `k` leaves no node set; a `k` past the last layer returns `field` unchanged.
VectorField fieldAfterLayer(const VectorField& field, std::int32_t k);

}  // namespace hf
