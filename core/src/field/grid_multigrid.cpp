// SPDX-License-Identifier: GPL-3.0-or-later
#include "grid_multigrid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <utility>

namespace hf::detail {
namespace {

/// Red-black Gauss-Seidel sweeps before and after each coarse correction: on the finest level,
/// and on the coarser ones, where a sweep is cheap (8 CG iterations on the benchmark grid, 9 with
/// two everywhere).
constexpr int kSmoothingSweeps = 2;
constexpr int kCoarseSmoothingSweeps = 3;
constexpr std::size_t kDirectNodes = 1500;  ///< coarsen until a level has at most this many free nodes
constexpr int kCoarsestSide = 2;            ///< or a side has this few nodes
/// The coarsest level is solved directly with its diagonal raised by this fraction, so that a
/// patch of free nodes cut off from every fixed one (a singular block) still has a solution.
constexpr double kCoarseRegularisation = 1e-6;
constexpr int kCoarsestSweeps = 20;  ///< symmetric sweep pairs standing in for the solve when a level stays large
constexpr std::size_t kParallelNodes = 32768;  ///< levels with fewer free nodes run serially

std::int64_t nodeCount(const std::array<int, 3>& d) { return std::int64_t{d[0]} * d[1] * d[2]; }

std::array<std::int64_t, 6> neighbourOffsets(const std::array<int, 3>& d) {
  const std::int64_t nx = d[0], nxy = std::int64_t{d[0]} * d[1];
  return {-1, 1, -nx, nx, -nxy, nxy};
}

constexpr unsigned kAllFree = 0x3f;  ///< a freeMask with all six neighbours free

/// Σ x over the neighbours of node `n` whose bits are set in `mask`; the common case, every
/// neighbour free, without a branch per neighbour.
inline Eigen::Vector3d sumNeighbours(const std::vector<Eigen::Vector3d>& x, std::size_t n, unsigned mask,
                                     const std::array<std::int64_t, 6>& offsets) {
  const auto at = [&](int b) { return x[n + static_cast<std::size_t>(offsets[static_cast<std::size_t>(b)])]; };
  if (mask == kAllFree) return (at(0) + at(1)) + (at(2) + at(3)) + (at(4) + at(5));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int b = 0; b < 6; ++b) {
    if (mask & (1u << b)) sum += at(b);
  }
  return sum;
}

/// Runs `work(first, last)` over `n` items, in parallel when there are many.
template <typename Work>
void forRange(std::size_t n, Work&& work) {
  if (n < kParallelNodes) {
    work(std::size_t{0}, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                    [&](const tbb::blocked_range<std::size_t>& range) { work(range.begin(), range.end()); });
}

/// Runs `work(first, last)` over the free nodes of `level`, in parallel on large levels.
template <typename Work>
void forFree(const MultigridLevel& level, Work&& work) {
  forRange(level.freeNodes.size(), std::forward<Work>(work));
}

MultigridLevel makeLevel(const std::array<int, 3>& dims, std::vector<NodeRole> roles, double scale) {
  MultigridLevel level;
  level.dims = dims;
  level.scale = scale;
  const auto offsets = neighbourOffsets(dims);
  const auto free = static_cast<std::size_t>(std::count(roles.begin(), roles.end(), NodeRole::Free));
  level.freeNodes.reserve(free);
  level.freeIjk.reserve(free);
  level.degree.reserve(free);
  level.freeMask.reserve(free);
  std::int64_t node = 0;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i, ++node) {
        if (roles[static_cast<std::size_t>(node)] != NodeRole::Free) continue;
        const std::array<int, 3> ijk{i, j, k};
        std::uint8_t degree = 0, mask = 0;
        for (int b = 0; b < 6; ++b) {
          const int axis = b / 2, step = (b % 2) ? 1 : -1;
          const int at = ijk[static_cast<std::size_t>(axis)] + step;
          if (at < 0 || at >= dims[static_cast<std::size_t>(axis)]) continue;
          const NodeRole role = roles[static_cast<std::size_t>(node + offsets[static_cast<std::size_t>(b)])];
          if (role == NodeRole::Out) continue;
          ++degree;
          if (role == NodeRole::Free) mask = static_cast<std::uint8_t>(mask | (1u << b));
        }
        if (degree == 0) {  // an isolated node has no equation: leave it out
          roles[static_cast<std::size_t>(node)] = NodeRole::Out;
          continue;
        }
        level.freeNodes.push_back(node);
        level.freeIjk.push_back(ijk);
        level.degree.push_back(degree);
        level.freeMask.push_back(mask);
      }
    }
  }
  // A node left out as isolated has no neighbour that is not Out, so it is no free node's
  // neighbour either: the masks above stand.
  for (std::size_t q = 0; q < level.freeNodes.size(); ++q) {
    const std::array<int, 3>& ijk = level.freeIjk[q];
    ColourNodes& colour = level.colours[static_cast<std::size_t>((ijk[0] + ijk[1] + ijk[2]) & 1)];
    colour.nodes.push_back(level.freeNodes[q]);
    colour.degree.push_back(level.degree[q]);
    colour.freeMask.push_back(level.freeMask[q]);
  }
  level.role = std::move(roles);
  const auto n = static_cast<std::size_t>(nodeCount(dims));
  // x and r zero once here: the cycle writes them only at free nodes (x after reading it only
  // where it wrote it, see relaxColour's fromZero), so at every other node they stay zero, and
  // prolongation and restriction sum them over a node's whole support without asking each
  // node's role. b is read only at free nodes, after writing it.
  level.x.assign(n, Eigen::Vector3d::Zero());
  level.b.resize(n);
  level.r.assign(n, Eigen::Vector3d::Zero());
  return level;
}

/// Roles one level down. Coarse node C sits on fine node 2C and takes its role, except that a
/// free C becomes Fixed when a fixed fine node halfway to a face neighbour, 2C ± e, would
/// otherwise have no fixed coarse node on either side (the neighbour's 2C ± 2e is not fixed): a
/// curve's constraints one node thin keep a fixed trace on every level, and thick ones do not
/// grow. Measured when this was written, with two sweeps on every level: 9 CG iterations on the
/// 64³ benchmark, against 26 when every coarse node whose restriction read a fixed node was
/// fixed (each curve became a tube that grew with every level, and the coarse correction was zero
/// around it) and 10 with injection alone, which loses thin constraints: a 31 × 5029 × 29 grid
/// then needs 129 iterations, and 9 with this rule.
std::vector<NodeRole> coarseRoles(const MultigridLevel& fine, const std::array<int, 3>& dims) {
  std::vector<NodeRole> roles(static_cast<std::size_t>(nodeCount(dims)), NodeRole::Out);
  const std::array<int, 3>& f = fine.dims;
  const auto fineRole = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= f[0] || j >= f[1] || k >= f[2]) return NodeRole::Out;
    return fine.role[static_cast<std::size_t>(i + std::int64_t{f[0]} * (j + std::int64_t{f[1]} * k))];
  };
  constexpr int kFaces[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  std::size_t node = 0;
  for (int k = 0; k < dims[2]; ++k) {
    for (int j = 0; j < dims[1]; ++j) {
      for (int i = 0; i < dims[0]; ++i, ++node) {
        NodeRole role = fineRole(2 * i, 2 * j, 2 * k);
        for (int face = 0; face < 6 && role == NodeRole::Free; ++face) {
          const int* e = kFaces[face];
          if (fineRole(2 * i + e[0], 2 * j + e[1], 2 * k + e[2]) == NodeRole::Fixed &&
              fineRole(2 * i + 2 * e[0], 2 * j + 2 * e[1], 2 * k + 2 * e[2]) != NodeRole::Fixed) {
            role = NodeRole::Fixed;
          }
        }
        roles[node] = role;
      }
    }
  }
  return roles;
}

/// Calls `visit(coarseNode, weight)` for each coarse node that trilinear interpolation reads at
/// fine node `ijk` and that lies inside the coarse grid (`c` its dims).
template <typename Visit>
void forCoarseSupport(const std::array<int, 3>& c, const std::array<int, 3>& ijk, Visit&& visit) {
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = ijk[static_cast<std::size_t>(a)] / 2;
    hi[a] = std::min((ijk[static_cast<std::size_t>(a)] % 2) ? lo[a] + 1 : lo[a], c[static_cast<std::size_t>(a)] - 1);
  }
  const double w = ((ijk[0] % 2) ? 0.5 : 1.0) * ((ijk[1] % 2) ? 0.5 : 1.0) * ((ijk[2] % 2) ? 0.5 : 1.0);
  for (int ck = lo[2]; ck <= hi[2]; ++ck) {
    for (int cj = lo[1]; cj <= hi[1]; ++cj) {
      for (int ci = lo[0]; ci <= hi[0]; ++ci) {
        visit(static_cast<std::size_t>(ci + std::int64_t{c[0]} * (cj + std::int64_t{c[1]} * ck)), w);
      }
    }
  }
}

/// For each free node of `fine`, 1 / (the trilinear weights of the coarse nodes it reads that are
/// not Out). Prolongation scales by it, so a fine node beside the head, or on the last layer of a
/// grid with an even side, interpolates the coarse nodes it has instead of losing part of the
/// correction (18 iterations without it); restriction uses the same weights, so it stays the
/// transpose of prolongation and the cycle symmetric.
std::vector<double> prolongationScale(const MultigridLevel& fine, const MultigridLevel& coarse) {
  std::vector<double> scale(fine.freeNodes.size(), 0.0);
  for (std::size_t q = 0; q < fine.freeNodes.size(); ++q) {
    double sum = 0.0;
    forCoarseSupport(coarse.dims, fine.freeIjk[q], [&](std::size_t C, double w) {
      if (coarse.role[C] != NodeRole::Out) sum += w;
    });
    scale[q] = sum > 0.0 ? 1.0 / sum : 0.0;
  }
  return scale;
}

/// r = b - A x on the free nodes of `level` after a pre-smoothing that ended with colour 1, each
/// scaled by its prolongation weight (see prolongationScale), which is all restriction needs of
/// it. Gauss-Seidel has just zeroed the residual of every colour-1 node (none of its neighbours
/// changed since), so only colour 0 is computed, and restriction reads only colour 0.
void residual(const MultigridLevel& level) {
  const auto offsets = neighbourOffsets(level.dims);
  const ColourNodes& red = level.colours[0];
  forRange(red.nodes.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t q = first; q < last; ++q) {
      const auto n = static_cast<std::size_t>(red.nodes[q]);
      const Eigen::Vector3d neighbours = sumNeighbours(level.x, n, red.freeMask[q], offsets);
      level.r[n] = red.prolongation[q] * (level.b[n] - level.scale * (red.degree[q] * level.x[n] - neighbours));
    }
  });
}

/// One Gauss-Seidel half-sweep over the free nodes whose (i + j + k) has `parity`: each becomes
/// the value that zeroes its residual, from neighbours of the other colour only. With
/// `fromZero`, the other colour is taken as zero without being read: the first half-sweep of a
/// cycle, whose guess is zero, so that x never has to be cleared.
void relaxColour(const MultigridLevel& level, int parity, bool fromZero = false) {
  const auto offsets = neighbourOffsets(level.dims);
  const ColourNodes& colour = level.colours[static_cast<std::size_t>(parity)];
  const double inverseScale = 1.0 / level.scale;
  forRange(colour.nodes.size(), [&](std::size_t first, std::size_t last) {
    for (std::size_t q = first; q < last; ++q) {
      const auto n = static_cast<std::size_t>(colour.nodes[q]);
      const Eigen::Vector3d neighbours = sumNeighbours(level.x, n, fromZero ? 0u : colour.freeMask[q], offsets);
      level.x[n] = (inverseScale * level.b[n] + neighbours) / static_cast<double>(colour.degree[q]);
    }
  });
}

/// Calls `visit(fineNode, weight)` for every fine node of colour 0 within one step of 2C (C =
/// `ijk` on the coarse level), with the trilinear weight that prolongation gives it: 2C is of
/// colour 0, and so is 2C + (di, dj, dk) when an even number of the steps is not zero.
template <typename Visit>
void forFineSupport(const std::array<int, 3>& fine, const std::array<int, 3>& ijk, Visit&& visit) {
  for (int dk = -1; dk <= 1; ++dk) {
    const int fk = 2 * ijk[2] + dk;
    if (fk < 0 || fk >= fine[2]) continue;
    for (int dj = -1; dj <= 1; ++dj) {
      const int fj = 2 * ijk[1] + dj;
      if (fj < 0 || fj >= fine[1]) continue;
      for (int di = -1; di <= 1; ++di) {
        const int fi = 2 * ijk[0] + di;
        if (fi < 0 || fi >= fine[0] || ((di + dj + dk) & 1)) continue;
        const double w = (di ? 0.5 : 1.0) * (dj ? 0.5 : 1.0) * (dk ? 0.5 : 1.0);
        visit(static_cast<std::size_t>(fi + std::int64_t{fine[0]} * (fj + std::int64_t{fine[1]} * fk)), w);
      }
    }
  }
}

/// coarse.b = P^T r / 8 (full weighting) on the coarse free nodes, reading the residual of
/// colour 0 only (that of colour 1 is zero: see residual).
void restrictResidual(const MultigridLevel& fine, const MultigridLevel& coarse) {
  forFree(coarse, [&](std::size_t first, std::size_t last) {
    for (std::size_t q = first; q < last; ++q) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      forFineSupport(fine.dims, coarse.freeIjk[q], [&](std::size_t f, double w) { sum += w * fine.r[f]; });
      coarse.b[static_cast<std::size_t>(coarse.freeNodes[q])] = sum / 8.0;
    }
  });
}

/// fine.x += P coarse.x (trilinear, scaled by prolongationScale), reading only the coarse free nodes.
void prolongCorrection(const MultigridLevel& coarse, const MultigridLevel& fine) {
  forFree(fine, [&](std::size_t first, std::size_t last) {
    for (std::size_t q = first; q < last; ++q) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      forCoarseSupport(coarse.dims, fine.freeIjk[q], [&](std::size_t C, double w) { sum += w * coarse.x[C]; });
      fine.x[static_cast<std::size_t>(fine.freeNodes[q])] += fine.prolongation[q] * sum;
    }
  });
}

}  // namespace

GridMultigrid::GridMultigrid(const std::array<int, 3>& dims, std::vector<NodeRole> roles) {
  levels_.push_back(makeLevel(dims, std::move(roles), 1.0));
  while (true) {
    const MultigridLevel& fine = levels_.back();
    if (fine.freeNodes.size() <= kDirectNodes) break;
    if (*std::min_element(fine.dims.begin(), fine.dims.end()) <= kCoarsestSide) break;
    const std::array<int, 3> coarse{(fine.dims[0] + 1) / 2, (fine.dims[1] + 1) / 2, (fine.dims[2] + 1) / 2};
    MultigridLevel next = makeLevel(coarse, coarseRoles(fine, coarse), fine.scale / 4.0);
    if (next.freeNodes.empty()) break;
    levels_.push_back(std::move(next));
  }
  for (std::size_t l = 0; l + 1 < levels_.size(); ++l) {
    MultigridLevel& level = levels_[l];
    level.prolongation = prolongationScale(level, levels_[l + 1]);
    for (std::size_t q = 0; q < level.freeNodes.size(); ++q) {  // in makeLevel's order of the colours
      const std::array<int, 3>& ijk = level.freeIjk[q];
      level.colours[static_cast<std::size_t>((ijk[0] + ijk[1] + ijk[2]) & 1)].prolongation.push_back(level.prolongation[q]);
    }
  }
  factorCoarsest();
}

void GridMultigrid::factorCoarsest() {
  const MultigridLevel& level = levels_.back();
  const auto n = static_cast<Eigen::Index>(level.freeNodes.size());
  if (n > static_cast<Eigen::Index>(4 * kDirectNodes)) return;  // too large: smoothed instead
  std::vector<std::int64_t> position(level.role.size(), -1);
  for (std::size_t q = 0; q < level.freeNodes.size(); ++q) position[static_cast<std::size_t>(level.freeNodes[q])] = static_cast<std::int64_t>(q);
  const auto offsets = neighbourOffsets(level.dims);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(7 * static_cast<std::size_t>(n));
  for (Eigen::Index q = 0; q < n; ++q) {
    const auto uq = static_cast<std::size_t>(q);
    entries.emplace_back(q, q, level.scale * level.degree[uq] * (1.0 + kCoarseRegularisation));
    for (int b = 0; b < 6; ++b) {
      if (!(level.freeMask[uq] & (1u << b))) continue;
      const auto m = static_cast<std::size_t>(level.freeNodes[uq] + offsets[static_cast<std::size_t>(b)]);
      entries.emplace_back(q, static_cast<Eigen::Index>(position[m]), -level.scale);
    }
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  auto factor = std::make_shared<Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>>(a);
  if (factor->info() == Eigen::Success) coarsest_ = std::move(factor);  // else smoothed, as a large level
}

void GridMultigrid::cycle(std::size_t l) const {
  const MultigridLevel& level = levels_[l];
  if (l + 1 == levels_.size()) {
    if (!coarsest_) {
      for (int sweep = 0; sweep < kCoarsestSweeps; ++sweep) {
        relaxColour(level, 0, sweep == 0);
        relaxColour(level, 1);
        relaxColour(level, 1);
        relaxColour(level, 0);
      }
      return;
    }
    Eigen::MatrixX3d b(static_cast<Eigen::Index>(level.freeNodes.size()), 3);
    for (std::size_t q = 0; q < level.freeNodes.size(); ++q) b.row(static_cast<Eigen::Index>(q)) = level.b[static_cast<std::size_t>(level.freeNodes[q])].transpose();
    const Eigen::MatrixX3d x = coarsest_->solve(b);
    for (std::size_t q = 0; q < level.freeNodes.size(); ++q) level.x[static_cast<std::size_t>(level.freeNodes[q])] = x.row(static_cast<Eigen::Index>(q)).transpose();
    return;
  }
  const int sweeps = l == 0 ? kSmoothingSweeps : kCoarseSmoothingSweeps;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    relaxColour(level, 0, sweep == 0);
    relaxColour(level, 1);
  }
  residual(level);
  restrictResidual(level, levels_[l + 1]);
  cycle(l + 1);
  prolongCorrection(levels_[l + 1], level);
  for (int sweep = 0; sweep < sweeps; ++sweep) {  // the reverse order keeps the cycle symmetric
    relaxColour(level, 1);
    relaxColour(level, 0);
  }
}

Eigen::VectorXd GridMultigrid::apply(const Eigen::VectorXd& residual) const {
  const MultigridLevel& top = levels_.front();
  for (std::size_t q = 0; q < top.freeNodes.size(); ++q) {
    top.b[static_cast<std::size_t>(top.freeNodes[q])] = residual.segment<3>(3 * static_cast<Eigen::Index>(q));
  }
  cycle(0);
  Eigen::VectorXd out(3 * static_cast<Eigen::Index>(top.freeNodes.size()));
  for (std::size_t q = 0; q < top.freeNodes.size(); ++q) {
    out.segment<3>(3 * static_cast<Eigen::Index>(q)) = top.x[static_cast<std::size_t>(top.freeNodes[q])];
  }
  return out;
}

}  // namespace hf::detail
