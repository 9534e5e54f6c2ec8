// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/field/laplace_field.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "grid_multigrid.h"
#include "hf/assert.h"
#include "hf/exception.h"

namespace hf {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;
constexpr std::size_t kParallelRows = 32768;  ///< smaller systems multiply serially

bool reached(const VectorField& field, std::size_t node) { return field.hops[node] >= 0; }
bool isFree(const VectorField& field, std::size_t node) { return field.hops[node] > 0; }

/// Calls `visit(neighbour)` for each 6-neighbour of `node` that lies in the grid, in ascending
/// node order (-z, -y, -x, +x, +y, +z).
template <typename Visit>
void forNeighbours(const Grid& grid, std::int64_t node, Visit&& visit) {
  const auto ijk = grid.ijk(node);
  const std::int64_t stride[3] = {1, grid.dims[0], std::int64_t{grid.dims[0]} * grid.dims[1]};
  for (int axis = 2; axis >= 0; --axis) {
    if (ijk[static_cast<std::size_t>(axis)] > 0) visit(node - stride[axis]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (ijk[static_cast<std::size_t>(axis)] + 1 < grid.dims[static_cast<std::size_t>(axis)]) visit(node + stride[axis]);
  }
}

/// The system over the free nodes (Dirichlet at constrained ones) as a stencil: row r is
/// deg(i) x_i - Σ_{free j} x_j = Σ_{constrained j} c_j, with the three components of a vector
/// interleaved (x, y, z of unknown r at 3r, 3r + 1, 3r + 2).
struct Stencil {
  std::vector<std::int64_t> nodes;        // free node of each unknown, ascending
  std::vector<double> degree;             // reached 6-neighbours of each unknown
  std::vector<std::int32_t> first;        // unknown r's free neighbours: neighbours[first[r]..first[r + 1])
  std::vector<std::int32_t> neighbours;   // ascending within each unknown
  Eigen::VectorXd rhs;                    // 3 per unknown
  Eigen::VectorXd start;                  // the propagated vectors, 3 per unknown
};

Stencil buildStencil(const VectorField& field) {
  const auto n = static_cast<std::size_t>(field.grid.nodeCount());
  Stencil s;
  std::vector<std::int32_t> unknown(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (isFree(field, i)) {
      unknown[i] = static_cast<std::int32_t>(s.nodes.size());
      s.nodes.push_back(static_cast<std::int64_t>(i));
    }
  }
  const std::size_t rows = s.nodes.size();
  s.rhs = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(rows));
  s.start.resize(3 * static_cast<Eigen::Index>(rows));
  s.degree.resize(rows);
  s.first.resize(rows + 1);
  s.neighbours.reserve(6 * rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const std::int64_t node = s.nodes[r];
    const auto at = 3 * static_cast<Eigen::Index>(r);
    s.first[r] = static_cast<std::int32_t>(s.neighbours.size());
    s.start.segment<3>(at) = field.vectors[static_cast<std::size_t>(node)].cast<double>();
    double degree = 0.0;
    forNeighbours(field.grid, node, [&](std::int64_t m) {
      const auto j = static_cast<std::size_t>(m);
      if (!reached(field, j)) return;  // blocked: the head is a zero-flux boundary
      degree += 1.0;
      if (unknown[j] < 0) {
        s.rhs.segment<3>(at) += field.vectors[j].cast<double>();
      } else {
        s.neighbours.push_back(unknown[j]);
      }
    });
    s.degree[r] = degree;
  }
  s.first[rows] = static_cast<std::int32_t>(s.neighbours.size());
  return s;
}

}  // namespace

// === The stencil as a matrix-free operator for Eigen's conjugate gradient

namespace detail {
class StencilOperator;
}  // namespace detail
}  // namespace hf

namespace Eigen::internal {
template <>
struct traits<hf::detail::StencilOperator> : public traits<SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace hf::detail {

/// y = A x for the stencil's matrix acting on interleaved (x, y, z) vectors: the three
/// components are one conjugate-gradient solve of 3 × unknowns.
class StencilOperator : public Eigen::EigenBase<StencilOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

  explicit StencilOperator(const Stencil& stencil) : s_(&stencil) {}
  Eigen::Index rows() const { return 3 * static_cast<Eigen::Index>(s_->nodes.size()); }
  Eigen::Index cols() const { return rows(); }

  template <typename Rhs>
  Eigen::Product<StencilOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<StencilOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  /// dst += alpha A x.
  void addProduct(Eigen::Ref<Eigen::VectorXd> dst, const Eigen::Ref<const Eigen::VectorXd>& x, double alpha) const {
    const Stencil& s = *s_;
    const std::size_t rows = s.nodes.size();
    const auto work = [&](std::size_t begin, std::size_t end) {
      for (std::size_t r = begin; r < end; ++r) {
        const auto at = 3 * static_cast<Eigen::Index>(r);
        Eigen::Vector3d sum = s.degree[r] * x.segment<3>(at);
        for (auto k = s.first[r]; k < s.first[r + 1]; ++k) {
          sum -= x.segment<3>(3 * static_cast<Eigen::Index>(s.neighbours[static_cast<std::size_t>(k)]));
        }
        dst.segment<3>(at) += alpha * sum;
      }
    };
    if (rows < kParallelRows) {
      work(0, rows);
      return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows, 4096),
                      [&](const tbb::blocked_range<std::size_t>& range) { work(range.begin(), range.end()); });
  }

 private:
  const Stencil* s_;
};

}  // namespace hf::detail

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<hf::detail::StencilOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<hf::detail::StencilOperator, Rhs,
                                generic_product_impl<hf::detail::StencilOperator, Rhs>> {
  using Scalar = typename Product<hf::detail::StencilOperator, Rhs>::Scalar;
  template <typename Dest>
  static void scaleAndAddTo(Dest& dst, const hf::detail::StencilOperator& lhs, const Rhs& rhs, const Scalar& alpha) {
    lhs.addProduct(dst, rhs, alpha);
  }
};
}  // namespace Eigen::internal

namespace hf {

LaplaceSystem laplaceSystem(const VectorField& field) {
  const Stencil stencil = buildStencil(field);
  LaplaceSystem s;
  s.nodes = stencil.nodes;
  const auto rows = static_cast<Eigen::Index>(s.nodes.size());
  s.rhs = stencil.rhs.reshaped<Eigen::RowMajor>(rows, 3);
  s.start = stencil.start.reshaped<Eigen::RowMajor>(rows, 3);
  s.matrix.resize(rows, rows);
  s.matrix.reserve(7 * rows);
  // The matrix is symmetric, so column r holds row r's entries; neighbours ascend, as
  // insertBack needs.
  for (Eigen::Index r = 0; r < rows; ++r) {
    const auto u = static_cast<std::size_t>(r);
    s.matrix.startVec(r);
    bool diagonal = false;
    for (auto k = stencil.first[u]; k < stencil.first[u + 1]; ++k) {
      const Eigen::Index j = stencil.neighbours[static_cast<std::size_t>(k)];
      if (!diagonal && j > r) {
        s.matrix.insertBack(r, r) = stencil.degree[u];
        diagonal = true;
      }
      s.matrix.insertBack(j, r) = -1.0;
    }
    if (!diagonal) s.matrix.insertBack(r, r) = stencil.degree[u];
  }
  s.matrix.finalize();
  return s;
}

namespace {

/// Roles of every node for the multigrid preconditioner: free, fixed (constrained) or out.
std::vector<detail::NodeRole> nodeRoles(const VectorField& field) {
  std::vector<detail::NodeRole> roles(field.hops.size(), detail::NodeRole::Out);
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (field.hops[i] == 0) roles[i] = detail::NodeRole::Fixed;
    if (field.hops[i] > 0) roles[i] = detail::NodeRole::Free;
  }
  return roles;
}

/// Solves the three components with conjugate gradient `cg` (already computed on the matrix).
template <typename Solver>
void solveComponents(Solver& cg, const LaplaceSystem& s, LaplaceField& out, ProgressSink* progress) {
  for (int c = 0; c < 3; ++c) {
    if (progress) {
      if (progress->cancelled()) throw Cancelled();
      progress->progress(c / 3.0);
    }
    const Eigen::VectorXd x = cg.solveWithGuess(s.rhs.col(c), s.start.col(c));
    out.stats.iterations += static_cast<int>(cg.iterations());
    out.stats.residual = std::max(out.stats.residual, cg.error());
    out.stats.converged = out.stats.converged && cg.info() == Eigen::Success;
    for (std::size_t r = 0; r < s.nodes.size(); ++r) {
      out.field.vectors[static_cast<std::size_t>(s.nodes[r])][c] = static_cast<float>(x[static_cast<Eigen::Index>(r)]);
    }
  }
}

}  // namespace

LaplaceField solveLaplaceField(const VectorField& propagated, const LaplaceOptions& options, ProgressSink* progress) {
  const auto started = Clock::now();
  LaplaceField out;
  out.field = propagated;
  const int iterations = std::max(1, options.maxIterations);
  if (options.preconditioner == LaplacePreconditioner::Multigrid) {
    const Stencil stencil = buildStencil(propagated);
    out.stats.unknowns = static_cast<std::int64_t>(stencil.nodes.size());
    if (stencil.nodes.empty()) return out;
    if (progress && progress->cancelled()) throw Cancelled();
    auto multigrid = std::make_shared<const detail::GridMultigrid>(propagated.grid.dims, nodeRoles(propagated));
    HF_ASSERT(multigrid->level(0).freeNodes == stencil.nodes, "the multigrid's unknowns are the system's");
    const detail::StencilOperator matrix(stencil);
    Eigen::ConjugateGradient<detail::StencilOperator, Eigen::Lower | Eigen::Upper, detail::MultigridPreconditioner> cg;
    cg.preconditioner().setMultigrid(std::move(multigrid));
    // Each application of the preconditioner is one iteration: cancel there, report progress.
    int applied = 0;
    cg.preconditioner().setOnApply([&] {
      if (!progress) return;
      if (progress->cancelled()) throw Cancelled();
      progress->progress(std::min(0.95, ++applied / 30.0));
    });
    cg.setTolerance(options.tolerance).setMaxIterations(iterations).compute(matrix);
    const Eigen::VectorXd x = cg.solveWithGuess(stencil.rhs, stencil.start);
    out.stats.iterations = static_cast<int>(cg.iterations());
    out.stats.residual = cg.error();
    out.stats.converged = cg.info() == Eigen::Success;
    for (std::size_t r = 0; r < stencil.nodes.size(); ++r) {
      out.field.vectors[static_cast<std::size_t>(stencil.nodes[r])] =
          x.segment<3>(3 * static_cast<Eigen::Index>(r)).cast<float>();
    }
    out.stats.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return out;
  }
  LaplaceSystem s = laplaceSystem(propagated);
  out.stats.unknowns = static_cast<std::int64_t>(s.nodes.size());
  if (s.nodes.empty()) return out;
  if (progress && progress->cancelled()) throw Cancelled();
  switch (options.preconditioner) {
    case LaplacePreconditioner::Multigrid: break;  // solved above
    case LaplacePreconditioner::IncompleteCholesky: {
      Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper,
                               Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>
          cg;
      cg.setTolerance(options.tolerance).setMaxIterations(iterations).compute(s.matrix);
      solveComponents(cg, s, out, progress);
      break;
    }
    case LaplacePreconditioner::Jacobi: {
      Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper> cg;
      cg.setTolerance(options.tolerance).setMaxIterations(iterations).compute(s.matrix);
      solveComponents(cg, s, out, progress);
      break;
    }
  }
  out.stats.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return out;
}

double harmonicResidual(const VectorField& field) {
  const auto n = static_cast<std::size_t>(field.grid.nodeCount());
  double scale = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (field.hops[i] == 0) scale = std::max(scale, static_cast<double>(field.vectors[i].norm()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!isFree(field, i)) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double degree = 0.0;
    forNeighbours(field.grid, static_cast<std::int64_t>(i), [&](std::int64_t m) {
      const auto j = static_cast<std::size_t>(m);
      if (!reached(field, j)) return;
      sum += field.vectors[j].cast<double>();
      degree += 1.0;
    });
    worst = std::max(worst, (degree * field.vectors[i].cast<double>() - sum).norm());
  }
  return scale > 0.0 ? worst / scale : worst;
}

}  // namespace hf
