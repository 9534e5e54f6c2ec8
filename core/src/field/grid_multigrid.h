// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: a geometric multigrid V-cycle for the masked 7-point Laplacian of laplace_field.cpp,
// used as the preconditioner of Eigen's conjugate gradient. The three components of the field
// are solved together: every vector holds (x, y, z) per unknown, interleaved.
#pragma once

#include <Eigen/SparseCholesky>
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace hf::detail {

/// Role of a grid node in the Laplace system.
enum class NodeRole : std::uint8_t {
  Free,   ///< an unknown
  Fixed,  ///< a Dirichlet node: its value is given (its correction is zero)
  Out,    ///< not part of the system (inside the head, or never reached)
};

/// \brief The free nodes of one colour ((i + j + k) even or odd) of a level, for red-black
/// Gauss-Seidel: each node with its stencil.
struct ColourNodes {
  std::vector<std::int64_t> nodes;    ///< ascending
  std::vector<std::uint8_t> degree;   ///< neighbours that are not Out
  std::vector<std::uint8_t> freeMask;  ///< bit b set when neighbour b is Free
  std::vector<double> prolongation;   ///< MultigridLevel::prolongation of each node
};

/// \brief One level of the hierarchy: the masked stencil deg(i) x_i - Σ_{free j} x_j scaled by
/// `scale`, on a node-centred grid of `dims` nodes.
struct MultigridLevel {
  std::array<int, 3> dims{0, 0, 0};
  std::vector<NodeRole> role;             ///< per node
  std::vector<std::int64_t> freeNodes;    ///< ascending
  std::vector<std::array<int, 3>> freeIjk;  ///< (i, j, k) of each free node
  std::vector<std::uint8_t> degree;       ///< per free node: neighbours that are not Out
  std::vector<std::uint8_t> freeMask;     ///< per free node: bit b set when neighbour b is Free
  std::array<ColourNodes, 2> colours;     ///< the free nodes split by parity of i + j + k
  /// per free node: 1 / the weights of the coarse nodes that prolongation reads there and that
  /// are not Out (empty on the coarsest level)
  std::vector<double> prolongation;
  double scale = 1.0;
  mutable std::vector<Eigen::Vector3d> x, b, r;  ///< workspace, one value per node
};

/// \brief A V-cycle hierarchy over a node grid: symmetric and positive definite on the free nodes,
/// so it can precondition conjugate gradient.
class GridMultigrid {
 public:
  GridMultigrid() = default;
  /// \brief Levels coarsened from `roles` (one per node of a `dims` grid) until a level has few
  /// enough free nodes to be solved directly (a sparse Cholesky factor, Eigen's SimplicialLLT).
  /// A coarse node takes the role of the fine node under it, or is Fixed to keep a thin fixed set
  /// represented (see coarseRoles in the source).
  GridMultigrid(const std::array<int, 3>& dims, std::vector<NodeRole> roles);

  /// \brief One V-cycle applied to `residual`: (x, y, z) of each fine free node in freeNodes
  /// order, interleaved (3 values per node).
  Eigen::VectorXd apply(const Eigen::VectorXd& residual) const;

  int levelCount() const { return static_cast<int>(levels_.size()); }
  const MultigridLevel& level(int l) const { return levels_[static_cast<std::size_t>(l)]; }

 private:
  void cycle(std::size_t l) const;
  void factorCoarsest();
  std::vector<MultigridLevel> levels_;
  std::shared_ptr<const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>> coarsest_;  ///< of the last level, when small
};

/// \brief Eigen's Preconditioner interface over a GridMultigrid set with `setMultigrid`.
class MultigridPreconditioner {
 public:
  MultigridPreconditioner() = default;
  void setMultigrid(std::shared_ptr<const GridMultigrid> multigrid) { multigrid_ = std::move(multigrid); }
  template <typename Matrix>
  MultigridPreconditioner& analyzePattern(const Matrix&) { return *this; }
  template <typename Matrix>
  MultigridPreconditioner& factorize(const Matrix&) { return *this; }
  template <typename Matrix>
  MultigridPreconditioner& compute(const Matrix&) { return *this; }
  /// \brief Called before every application (the solve's iterations): may throw to stop it.
  void setOnApply(std::function<void()> onApply) { onApply_ = std::move(onApply); }
  Eigen::VectorXd solve(const Eigen::VectorXd& residual) const {
    if (onApply_) onApply_();
    return multigrid_->apply(residual);
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  std::shared_ptr<const GridMultigrid> multigrid_;
  std::function<void()> onApply_;
};

}  // namespace hf::detail
