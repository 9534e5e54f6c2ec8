// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/fill_layers.h"

#include <algorithm>
#include <limits>

namespace hf {

std::vector<FillLayer> fillLayers(const VectorField& field) {
  std::vector<FillLayer> layers;
  std::vector<double> sums;
  for (std::size_t i = 0; i < field.hops.size(); ++i) {
    const std::int32_t h = field.hops[i];
    if (h < 0) continue;
    const auto k = static_cast<std::size_t>(h);
    if (k >= layers.size()) {
      FillLayer empty;
      empty.minMagnitude = std::numeric_limits<double>::infinity();
      layers.resize(k + 1, empty);
      sums.resize(k + 1, 0.0);
    }
    const double m = field.vectors[i].norm();
    FillLayer& layer = layers[k];
    ++layer.nodes;
    sums[k] += m;
    layer.minMagnitude = std::min(layer.minMagnitude, m);
    layer.maxMagnitude = std::max(layer.maxMagnitude, m);
  }
  for (std::size_t k = 0; k < layers.size(); ++k) {
    if (layers[k].nodes == 0) {  // cannot happen for a fill, but keep the numbers finite
      layers[k].minMagnitude = 0.0;
      continue;
    }
    layers[k].meanMagnitude = sums[k] / static_cast<double>(layers[k].nodes);
  }
  return layers;
}

VectorField fieldAfterLayer(const VectorField& field, std::int32_t k) {
  VectorField out = field;
  for (std::size_t i = 0; i < out.hops.size(); ++i) {
    if (out.hops[i] > k) {  // blocked and unreached nodes (hops < 0) are never above k >= 0
      out.hops[i] = VectorField::kUnreached;
      out.vectors[i].setZero();
    }
  }
  return out;
}

}  // namespace hf
