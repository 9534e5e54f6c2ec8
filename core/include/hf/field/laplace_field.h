// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "hf/field/vector_field.h"
#include "hf/progress.h"

namespace hf {

// === Options

/// \brief Preconditioner of the conjugate-gradient solve (the benchmark compares them).
enum class LaplacePreconditioner {
  Multigrid,           ///< a geometric multigrid V-cycle on the grid (the default: fastest)
  IncompleteCholesky,  ///< Eigen's IncompleteCholesky, natural ordering
  Jacobi,              ///< Eigen's DiagonalPreconditioner
};

/// \brief Stopping rule and preconditioner of the conjugate-gradient solve.
struct LaplaceOptions {
  /// Relative residual |b - A x| / |b| at which the solve stops: of x, y and z together under
  /// Multigrid (one solve of the interleaved components), of each component otherwise.
  double tolerance = 1e-6;
  /// Iterations (per component, except under Multigrid) before the solve gives up (reported,
  /// not thrown).
  int maxIterations = 2000;
  LaplacePreconditioner preconditioner = LaplacePreconditioner::Multigrid;
};

// === Result

/// \brief How the solve went, for the report.
struct LaplaceStats {
  double seconds = 0.0;        ///< assembly, preconditioner and the three solves
  std::int64_t unknowns = 0;   ///< free nodes solved for
  int iterations = 0;          ///< CG iterations: of the one solve under Multigrid, else summed over x, y and z
  double residual = 0.0;       ///< final relative residual |b - A x| / |b| (the largest of the three per-component solves)
  bool converged = true;       ///< every component reached `tolerance`
};

/// \brief A harmonic field and the statistics of its solve.
struct LaplaceField {
  VectorField field;
  LaplaceStats stats;
};

// === Solve

/// \brief The discrete harmonic field with the constraints of `propagated`: every constrained
/// node keeps its vector and every free node is the mean of its 6-neighbours outside the head
/// (the smooth interpolation of Fu et al. 2007 that §1.2 sets equation (1) against).
///
/// The solve reaches the nodes `propagated` reached (its `hops`, `constrained` and `curve` are
/// copied unchanged); blocked and unreached nodes stay zero. At the head and the grid's edge a
/// node averages the neighbours it has (a zero-flux boundary). Unlike equation (1) the field
/// does not decay with distance from the curves: its magnitude stays between the constraints'.
/// Solved by Eigen's conjugate gradient, starting from the propagated vectors. The default
/// preconditioner is a geometric multigrid V-cycle over the grid (red-black Gauss-Seidel
/// smoothing, full-weighting restriction, trilinear prolongation, a sparse Cholesky solve on the
/// coarsest level), and the matrix is not assembled: a stencil operator (Eigen's matrix-free
/// interface) applies it to the three components at once, interleaved, so x, y and z are one
/// solve. The other preconditioners (`options.preconditioner`, for the benchmark) solve the
/// assembled matrix (laplaceSystem) one component at a time.
/// \throws hf::Cancelled when `progress` is cancelled.
/// \complexity O(nodes × iterations).
LaplaceField solveLaplaceField(const VectorField& propagated, const LaplaceOptions& options = {},
                               ProgressSink* progress = nullptr);

/// \brief The linear system solveLaplaceField solves, assembled (for comparing solvers: the
/// benchmark factors it with CHOLMOD): unknown r is free node `nodes[r]`, and row r reads
/// deg(i) x_i - Σ_{free j} x_j = Σ_{constrained j} c_j over the reached 6-neighbours j of i.
struct LaplaceSystem {
  std::vector<std::int64_t> nodes;     ///< the free node of each unknown, ascending
  Eigen::SparseMatrix<double> matrix;  ///< symmetric positive (semi-)definite, both triangles stored
  Eigen::MatrixX3d rhs;                ///< one column per component
  Eigen::MatrixX3d start;              ///< the propagated vectors, the solve's starting guess
};
/// \brief The system of `propagated`'s free nodes (see solveLaplaceField).
LaplaceSystem laplaceSystem(const VectorField& propagated);

/// \brief The largest |deg(i) v_i - Σ v_j| over free reached nodes i (j their reached
/// 6-neighbours), relative to the largest constrained |v|: how far `field` is from harmonic.
double harmonicResidual(const VectorField& field);

}  // namespace hf
