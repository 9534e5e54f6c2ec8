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

#include "grid_multigrid.h"
#include "hf/exception.h"

namespace hf {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Clock = std::chrono::steady_clock;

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

}  // namespace

LaplaceSystem laplaceSystem(const VectorField& field) {
  const auto n = static_cast<std::size_t>(field.grid.nodeCount());
  LaplaceSystem s;
  std::vector<std::int64_t> unknown(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (isFree(field, i)) {
      unknown[i] = static_cast<std::int64_t>(s.nodes.size());
      s.nodes.push_back(static_cast<std::int64_t>(i));
    }
  }
  const auto rows = static_cast<Eigen::Index>(s.nodes.size());
  s.rhs = Eigen::MatrixX3d::Zero(rows, 3);
  s.start.resize(rows, 3);
  s.matrix.resize(rows, rows);
  s.matrix.reserve(7 * rows);
  // The matrix is symmetric, so column r holds row r's entries; forNeighbours visits in
  // ascending node order, so rows within a column ascend as insertBack needs.
  std::array<std::int64_t, 6> neighbours{};
  for (Eigen::Index r = 0; r < rows; ++r) {
    const std::int64_t node = s.nodes[static_cast<std::size_t>(r)];
    s.start.row(r) = field.vectors[static_cast<std::size_t>(node)].cast<double>().transpose();
    int count = 0;
    forNeighbours(field.grid, node, [&](std::int64_t m) { neighbours[static_cast<std::size_t>(count++)] = m; });
    double degree = 0.0;
    std::array<Eigen::Index, 6> columns{};
    int free = 0;
    for (int c = 0; c < count; ++c) {
      const auto j = static_cast<std::size_t>(neighbours[static_cast<std::size_t>(c)]);
      if (!reached(field, j)) continue;  // blocked: the head is a zero-flux boundary
      degree += 1.0;
      if (unknown[j] < 0) {
        s.rhs.row(r) += field.vectors[j].cast<double>().transpose();
      } else {
        columns[static_cast<std::size_t>(free++)] = static_cast<Eigen::Index>(unknown[j]);
      }
    }
    s.matrix.startVec(r);
    bool diagonal = false;
    for (int c = 0; c < free; ++c) {
      const Eigen::Index j = columns[static_cast<std::size_t>(c)];
      if (!diagonal && j > r) {
        s.matrix.insertBack(r, r) = degree;
        diagonal = true;
      }
      s.matrix.insertBack(j, r) = -1.0;
    }
    if (!diagonal) s.matrix.insertBack(r, r) = degree;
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
  LaplaceSystem s = laplaceSystem(propagated);
  out.stats.unknowns = static_cast<std::int64_t>(s.nodes.size());
  if (s.nodes.empty()) return out;
  if (progress && progress->cancelled()) throw Cancelled();
  const int iterations = std::max(1, options.maxIterations);
  switch (options.preconditioner) {
    case LaplacePreconditioner::Multigrid: {
      Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, detail::MultigridPreconditioner> cg;
      cg.preconditioner().setMultigrid(
          std::make_shared<const detail::GridMultigrid>(propagated.grid.dims, nodeRoles(propagated)));
      cg.setTolerance(options.tolerance).setMaxIterations(iterations).compute(s.matrix);
      solveComponents(cg, s, out, progress);
      break;
    }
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
