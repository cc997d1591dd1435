// SPDX-License-Identifier: Apache-2.0
// Internal: aerolpv's own primal-dual interior-point method for the SDPs of
// sdp/sdp_solver.h (backend SdpBackend::kInteriorPoint), written for what
// the toolkit builds: many small dense LMI blocks whose coefficient matrices
// have few nonzeros.
//
// Standard form (SDPA's "dual"), block-diagonal, with a box on y:
//
//   (D)  max b'y  s.t.  Z_l = C_l - sum_i y_i A_il >= 0  (every block l),
//                       -bound <= y_i <= bound;
//   (P)  min sum_l <C_l, X_l> + bound * sum_i (u_i + w_i)
//        s.t. sum_l <A_il, X_l> + u_i - w_i = b_i,  X_l >= 0, u, w >= 0.
//
// Method: infeasible-start path following with the Nesterov-Todd scaling
// and Mehrotra's predictor-corrector (as described by Todd, Toh & Tutuncu
// 1998 and Vandenberghe 2010); the Schur complement
// M_ij = sum_l <A_jl, W_l A_il W_l> + box terms is assembled block by block
// from each coefficient's nonzeros and factored by a dense Cholesky (Eigen
// LLT, with a tiny diagonal shift when rounding makes it fail). The primal
// step is formed in the scaled space. Near the optimum W is ill-conditioned;
// once a step fails to reduce the primal residual as it should, the rest of
// the run assembles M as the Gram matrix of the scaled coefficients
// G' A_il G and forms every term of the direction in the scaled space.
//
// Termination: the relative gap is the complementarity <X, Z> + box terms
// over 1 + |pobj| + |dobj| (as SDPT3, SeDuMi and cvxopt measure it); the
// caller (sdp_solver.cc) also compares c'x at the verified point with the
// method's bound. A run that stalls near the optimum is returned as
// kOptimalReducedAccuracy when its best iterate is within 10 times every
// tolerance, otherwise as kStalled.
//
// One thread, a fixed order of every sum: the scaled mode's products are
// coefficient-based or Eigen's one-thread rank update, and the remaining
// general products are of single blocks, whose depth Eigen does not split
// between threads below about 248 rows (the toolkit's blocks are far
// smaller; ReliabilityDeterminism checks 1 and 2 threads). The result is the
// same bit for bit on every run.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace aerolpv::sdp::internal {

/// One coefficient A_il of a block: its upper-triangle nonzeros.
struct IpmTerm {
  int var = 0;
  std::vector<int> row, col;  ///< row <= col
  std::vector<double> value;
};

struct IpmBlock {
  int size = 0;
  Eigen::MatrixXd C;            ///< symmetric
  std::vector<IpmTerm> terms;   ///< sorted by var
};

struct IpmProblem {
  int m = 0;                    ///< number of y
  Eigen::VectorXd b;
  std::vector<IpmBlock> blocks;
  double bound = 1e7;           ///< |y_i| <= bound
};

struct IpmOptions {
  double gap_tolerance = 1e-8;          ///< relative gap: complementarity <X, Z> + box terms over (1 + |pobj| + |dobj|)
  double feasibility_tolerance = 1e-8;  ///< relative primal and dual residuals
  int max_iterations = 200;
  bool verbose = false;                 ///< one line per iteration to stdout
};

enum class IpmOutcome {
  kOptimal,          ///< gap and residuals below the tolerances
  /// No progress near the optimum (rounding; W ill-conditioned), with the
  /// best iterate's gap and residuals within 10 times the tolerances.
  kOptimalReducedAccuracy,
  kDualInfeasible,   ///< (D) infeasible: a certificate X, u, w (checked by the caller)
  kIterationLimit,
  kStalled,          ///< no progress (steps too short, or rounding): the best iterate is returned
  kNumericalFailure, ///< a factorisation failed
};

struct IpmResult {
  IpmOutcome outcome = IpmOutcome::kNumericalFailure;
  std::string message;
  Eigen::VectorXd y;
  std::vector<Eigen::MatrixXd> X;  ///< primal blocks (the certificate for kDualInfeasible)
  Eigen::VectorXd u, w;            ///< primal box multipliers
  double primal_objective = 0.0;   ///< sum <C, X> + bound * sum (u + w)
  double dual_objective = 0.0;     ///< b'y
  double relative_gap = 0.0;
  double primal_infeasibility = 0.0;  ///< ||b - A(X) - u + w|| / (1 + ||b|| + ||A(X)||)
  double dual_infeasibility = 0.0;    ///< ||C - Z - A'y|| / (1 + ||C|| + ||A'y||)
  int iterations = 0;
};

IpmResult solve_interior_point(const IpmProblem& problem, const IpmOptions& options);

}  // namespace aerolpv::sdp::internal
