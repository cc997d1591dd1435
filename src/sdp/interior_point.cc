// SPDX-License-Identifier: Apache-2.0
// aerolpv's primal-dual interior-point method (interior_point.h).
#include "interior_point.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <fmt/format.h>

namespace aerolpv::sdp::internal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kReducedAccuracy = 10.0;  // a stalled run within this factor of every tolerance

// <A, V> for a symmetric V, from A's upper-triangle nonzeros.
double term_dot(const IpmTerm& t, const MatrixXd& V) {
  double s = 0.0;
  for (size_t e = 0; e < t.value.size(); ++e) {
    const int r = t.row[e], c = t.col[e];
    s += t.value[e] * (r == c ? V(r, c) : V(r, c) + V(c, r));
  }
  return s;
}

// V += a * A.
void term_add(const IpmTerm& t, double a, MatrixXd* V) {
  for (size_t e = 0; e < t.value.size(); ++e) {
    const int r = t.row[e], c = t.col[e];
    (*V)(r, c) += a * t.value[e];
    if (r != c) (*V)(c, r) += a * t.value[e];
  }
}

// A coefficient for <A, T> with a symmetric T: the positions of its upper
// nonzeros in T's column-major storage and value * (1 or 2).
struct FlatTerm {
  int var = 0;
  std::vector<int> pos;
  std::vector<double> weight;
};

FlatTerm flatten(const IpmTerm& t, int size) {
  FlatTerm f;
  f.var = t.var;
  for (size_t e = 0; e < t.value.size(); ++e) {
    f.pos.push_back(t.row[e] + size * t.col[e]);
    f.weight.push_back(t.row[e] == t.col[e] ? t.value[e] : 2.0 * t.value[e]);
  }
  return f;
}

// Four partial sums (a fixed order, so the same result on every run): the
// inner loop of the Schur complement, bound by the latency of one chain of
// additions otherwise.
double flat_dot(const FlatTerm& f, const double* T) {
  const size_t n = f.pos.size();
  const int* pos = f.pos.data();
  const double* w = f.weight.data();
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  size_t e = 0;
  for (; e + 4 <= n; e += 4) {
    s0 += w[e] * T[pos[e]];
    s1 += w[e + 1] * T[pos[e + 1]];
    s2 += w[e + 2] * T[pos[e + 2]];
    s3 += w[e + 3] * T[pos[e + 3]];
  }
  for (; e < n; ++e) s0 += w[e] * T[pos[e]];
  return (s0 + s1) + (s2 + s3);
}

double term_norm(const IpmTerm& t) {
  double s = 0.0;
  for (size_t e = 0; e < t.value.size(); ++e) s += (t.row[e] == t.col[e] ? 1.0 : 2.0) * t.value[e] * t.value[e];
  return std::sqrt(s);
}

double inner(const MatrixXd& A, const MatrixXd& B) { return (A.array() * B.array()).sum(); }

void symmetrize(MatrixXd* A) { *A = 0.5 * (*A + A->transpose()).eval(); }

// The Nesterov-Todd scaling of one block: G with G^{-1} X G^{-T} = G^T Z G
// = diag(lambda), W = G G^T (so W Z W = X). From square factors X = Lx Lx',
// Z = Lz Lz' and the SVD Lz' Lx = U diag(lambda) V':
// G = Lx V diag(lambda)^{-1/2}. The iterates are kept as these factors,
// updated in the scaled space (X+ = G (diag(lambda) + a dx) G', so
// Lx+ = G chol(diag(lambda) + a dx)): forming X and Z and factoring them
// again loses their smallest eigenvalues to rounding near the optimum.
struct Scaling {
  MatrixXd G, Ginv, W;
  VectorXd lambda;
};

bool nt_scaling(const MatrixXd& Lx, const MatrixXd& Lz, Scaling* s) {
  Eigen::JacobiSVD<MatrixXd> svd(Lz.transpose() * Lx, Eigen::ComputeFullU | Eigen::ComputeFullV);
  s->lambda = svd.singularValues();
  if (!(s->lambda.minCoeff() > 0.0) || !s->lambda.allFinite()) return false;
  s->G = Lx * svd.matrixV() * s->lambda.array().rsqrt().matrix().asDiagonal();
  // G^T Z G = diag(lambda)  =>  G^{-1} = diag(lambda)^{-1} G^T Lz Lz^T.
  s->Ginv = s->lambda.cwiseInverse().asDiagonal() * ((s->G.transpose() * Lz) * Lz.transpose());
  s->W = s->G * s->G.transpose();
  symmetrize(&s->W);
  return true;
}

// The factor of diag(lambda) + alpha D (Cholesky), for the update of a
// factor in the scaled space; false if it is not positive definite.
bool scaled_factor(const VectorXd& lambda, const MatrixXd& D, double alpha, MatrixXd* L) {
  MatrixXd S = alpha * D;
  symmetrize(&S);
  S.diagonal() += lambda;
  Eigen::LLT<MatrixXd> llt(S);
  if (llt.info() != Eigen::Success) return false;
  *L = llt.matrixL();
  return true;
}

// Largest step alpha with diag(lambda) + alpha D >= 0 (D symmetric, scaled).
double max_step(const VectorXd& lambda, const MatrixXd& D) {
  const VectorXd isq = lambda.array().rsqrt();
  MatrixXd S = isq.asDiagonal() * D * isq.asDiagonal();
  symmetrize(&S);
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(S, Eigen::EigenvaluesOnly);
  const double e = es.eigenvalues().minCoeff();
  return e < 0.0 ? -1.0 / e : kInf;
}

double max_step_lp(const VectorXd& x, const VectorXd& dx) {
  double a = kInf;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (dx(i) < 0.0) a = std::min(a, -x(i) / dx(i));
  }
  return a;
}


// The lower triangle of M_ij = sum_l <A_jl, W_l A_il W_l>: T = W A_i W once
// per term (W A_i from A_i's nonzeros, then a dense product), then every
// later term's nonzeros.
void schur_complement(const IpmProblem& P, const std::vector<std::vector<FlatTerm>>& flat,
                      const std::vector<const MatrixXd*>& Ws, MatrixXd* M) {
  M->setZero(P.m, P.m);
  MatrixXd AW, T;
  for (size_t l = 0; l < P.blocks.size(); ++l) {
    const auto& blk = P.blocks[l];
    const MatrixXd& W = *Ws[l];
    AW.resize(blk.size, blk.size);
    T.resize(blk.size, blk.size);
    const std::vector<FlatTerm>& ft = flat[l];
    for (size_t ti = 0; ti < blk.terms.size(); ++ti) {
      const IpmTerm& a = blk.terms[ti];
      // W A by columns (contiguous): column c gets A(r, c) W(:, r).
      AW.setZero();
      for (size_t e = 0; e < a.value.size(); ++e) {
        const int r = a.row[e], c = a.col[e];
        AW.col(c) += a.value[e] * W.col(r);
        if (r != c) AW.col(r) += a.value[e] * W.col(c);
      }
      T.noalias() = AW.lazyProduct(W);  // coefficient-based: no packing for these small sizes
      const int gi = a.var;
      for (size_t tj = ti; tj < ft.size(); ++tj) {
        const int gj = ft[tj].var;
        (*M)(std::max(gi, gj), std::min(gi, gj)) += flat_dot(ft[tj], T.data());
      }
    }
  }
}


// A symmetric n x n matrix as a vector of n (n + 1) / 2 entries (its upper
// triangle by columns, the off-diagonal ones times sqrt 2), so that
// <A, B> = pack(A)' pack(B).
constexpr double kSqrt2 = 1.4142135623730951;

void pack(const MatrixXd& S, double* p) {
  const Eigen::Index n = S.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < j; ++i) *p++ = kSqrt2 * S(i, j);
    *p++ = S(j, j);
  }
}

// S -= unpack(p), for a symmetric S.
void subtract_unpacked(const double* p, MatrixXd* S) {
  const Eigen::Index n = S->rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < j; ++i) {
      const double v = *p++ / kSqrt2;
      (*S)(i, j) -= v;
      (*S)(j, i) -= v;
    }
    (*S)(j, j) -= *p++;
  }
}

// The scaled coefficients of one block, At_i = G' A_i G (W = G G'), as the
// columns pack(At_i) of a matrix (one per term, in the block's term order).
void scaled_terms(const IpmBlock& blk, const MatrixXd& G, MatrixXd* cols) {
  const int n = blk.size, t = static_cast<int>(blk.terms.size());
  cols->resize(n * (n + 1) / 2, t);
  MatrixXd AG(n, n), At(n, n);
  for (int ti = 0; ti < t; ++ti) {
    const IpmTerm& a = blk.terms[ti];
    // A G from A's nonzeros (rows of G), then G' (A G).
    AG.setZero();
    for (size_t e = 0; e < a.value.size(); ++e) {
      const int r = a.row[e], c = a.col[e];
      AG.row(r) += a.value[e] * G.row(c);
      if (r != c) AG.row(c) += a.value[e] * G.row(r);
    }
    At.noalias() = G.transpose().lazyProduct(AG);  // coefficient-based: no thread-dependent blocking
    pack(At, cols->col(ti).data());
  }
}

// The lower triangle of the same M as schur_complement, as the Gram matrix
// of the scaled coefficients: M_ij = sum_l <At_il, At_jl>. Slower (dense
// products of every pair of a block's terms), but its rounding is relative
// to the scaled terms, not to ||W||^2 ||A_i|| ||A_j||: near the optimum,
// where W is ill-conditioned, M stays accurate enough to be factored.
// `gram` is a workspace.
void schur_complement_scaled(const IpmProblem& P, const std::vector<MatrixXd>& cols, MatrixXd* gram, MatrixXd* M) {
  M->setZero(P.m, P.m);
  for (size_t l = 0; l < P.blocks.size(); ++l) {
    const auto& terms = P.blocks[l].terms;
    // The lower triangle by a rank update (Eigen's SYRK: one thread, a
    // fixed blocking; its GEMM picks the blocking, the order of the sums,
    // by the number of threads).
    gram->setZero(cols[l].cols(), cols[l].cols());
    gram->selfadjointView<Eigen::Lower>().rankUpdate(cols[l].transpose());
    for (size_t ti = 0; ti < terms.size(); ++ti)
      for (size_t tj = ti; tj < terms.size(); ++tj) {
        const int gi = terms[ti].var, gj = terms[tj].var;
        (*M)(std::max(gi, gj), std::min(gi, gj)) += (*gram)(tj, ti);
      }
  }
}

// out_i += sum_l <At_il, S_l> (the scaled form of A(G S G')).
void add_scaled_At(const IpmProblem& P, const std::vector<MatrixXd>& cols, const std::vector<MatrixXd>& S,
                   VectorXd* out) {
  VectorXd p;
  for (size_t l = 0; l < P.blocks.size(); ++l) {
    p.resize(cols[l].rows());
    pack(S[l], p.data());
    const VectorXd v = cols[l].transpose() * p;
    for (size_t ti = 0; ti < P.blocks[l].terms.size(); ++ti) (*out)(P.blocks[l].terms[ti].var) += v(ti);
  }
}

}  // namespace

IpmResult solve_interior_point(const IpmProblem& P, const IpmOptions& options) {
  IpmResult res;
  const int m = P.m;
  const int nb = static_cast<int>(P.blocks.size());
  const double bound = P.bound;
  double dim = 2.0 * m;
  for (const auto& blk : P.blocks) dim += blk.size;
  const double normb = P.b.norm();
  double normC = 0.0;
  for (const auto& blk : P.blocks) normC += blk.C.squaredNorm();
  normC = std::sqrt(normC);

  // A(V) and A'(y).
  const auto apply_A = [&](const std::vector<MatrixXd>& V) {
    VectorXd out = VectorXd::Zero(m);
    for (int l = 0; l < nb; ++l)
      for (const auto& t : P.blocks[l].terms) out(t.var) += term_dot(t, V[l]);
    return out;
  };
  // out = C_l - Z - A_l'(y) (the dual residual) or out = R - A_l'(y).
  const auto minus_At = [&](const VectorXd& y, int l, MatrixXd* out) {
    for (const auto& t : P.blocks[l].terms) term_add(t, -y(t.var), out);
  };

  std::vector<std::vector<FlatTerm>> flat(nb);
  for (int l = 0; l < nb; ++l)
    for (const auto& t : P.blocks[l].terms) flat[l].push_back(flatten(t, P.blocks[l].size));

  // Starting point (as SDPT3's infeasible start): X = xi I, Z = eta I, y = 0;
  // the box slacks are exactly feasible, z = bound.
  std::vector<MatrixXd> X(nb), Z(nb), Lx(nb), Lz(nb);
  double mu0 = 0.0;
  for (int l = 0; l < nb; ++l) {
    const auto& blk = P.blocks[l];
    const double k = blk.size, sk = std::sqrt(k);
    double xi = std::max(10.0, sk), eta = std::max(10.0, sk), amax = 0.0;
    for (const auto& t : blk.terms) {
      const double na = term_norm(t);
      amax = std::max(amax, na);
      xi = std::max(xi, k * (1.0 + std::abs(P.b(t.var))) / (1.0 + na));
    }
    eta = std::max(eta, (1.0 + std::max(amax, blk.C.norm())) / sk);
    X[l] = xi * MatrixXd::Identity(blk.size, blk.size);
    Z[l] = eta * MatrixXd::Identity(blk.size, blk.size);
    Lx[l] = std::sqrt(xi) * MatrixXd::Identity(blk.size, blk.size);
    Lz[l] = std::sqrt(eta) * MatrixXd::Identity(blk.size, blk.size);
    mu0 = std::max(mu0, xi * eta);
  }
  if (mu0 == 0.0) mu0 = 100.0;
  VectorXd y = VectorXd::Zero(m);
  VectorXd zu = VectorXd::Constant(m, bound), zw = VectorXd::Constant(m, bound);
  VectorXd u = VectorXd::Constant(m, mu0 / bound), w = VectorXd::Constant(m, mu0 / bound);

  std::vector<Scaling> sc(nb);
  std::vector<MatrixXd> Aty(nb), Rd(nb), WRdW(nb), Rc(nb), Rcs(nb), dZ(nb), dXa(nb), dZa(nb), dXs(nb), dZs(nb);
  std::vector<MatrixXd> cols(nb), RdS(nb);  // the scaled mode's coefficients and G' Rd G
  MatrixXd gram;                            // its workspace
  Eigen::LLT<MatrixXd> llt(m);              // the Schur complement's factor (its storage kept)
  bool scaled = false;
  double rp_before = kInf, ap_before = 0.0;  // the last step's primal residual and length
  MatrixXd M(m, m);
  int small_steps = 0;
  double best_merit = kInf;
  double progress_merit = kInf;
  int progress_iter = 0;
  IpmResult best;
  res.outcome = IpmOutcome::kIterationLimit;
  res.message = fmt::format("iteration limit ({}) reached", options.max_iterations);

  for (int iter = 0;; ++iter) {
    // Residuals (relative to the size of the terms they are the difference
    // of, so that rounding in A(X) and A'y, large when X or y is, counts as
    // zero), objectives, gap.
    const VectorXd AX = apply_A(X);
    VectorXd rp = P.b - AX - u + w;
    double rd2 = 0.0, aty2 = 0.0, pobj = bound * (u.sum() + w.sum()), comp = u.dot(zu) + w.dot(zw);
    for (int l = 0; l < nb; ++l) {
      Aty[l].setZero(P.blocks[l].size, P.blocks[l].size);
      minus_At(y, l, &Aty[l]);
      aty2 += Aty[l].squaredNorm();
      Rd[l] = P.blocks[l].C - Z[l] + Aty[l];
      rd2 += Rd[l].squaredNorm();
      pobj += inner(P.blocks[l].C, X[l]);
      comp += inner(X[l], Z[l]);
    }
    const VectorXd rdu = VectorXd::Constant(m, bound) - zu - y;
    const VectorXd rdw = VectorXd::Constant(m, bound) - zw + y;
    rd2 += rdu.squaredNorm() + rdw.squaredNorm();
    const double dobj = P.b.dot(y);
    const double mu = comp / dim;
    const double denom = 1.0 + std::abs(pobj) + std::abs(dobj);
    res.primal_objective = pobj;
    res.dual_objective = dobj;
    res.relative_gap = comp / denom;
    res.primal_infeasibility = rp.norm() / (1.0 + normb + AX.norm());
    res.dual_infeasibility = std::sqrt(rd2) / (1.0 + normC + std::sqrt(aty2));
    res.iterations = iter;
    res.y = y;
    if (options.verbose) {
      std::printf("ipm %3d  pobj %+.12e  dobj %+.12e  gap %.2e  pinf %.2e  dinf %.2e  mu %.2e\n", iter, pobj, dobj,
                  res.relative_gap, res.primal_infeasibility, res.dual_infeasibility, mu);
    }
    if (!std::isfinite(pobj) || !std::isfinite(dobj) || !std::isfinite(comp)) {
      res.outcome = IpmOutcome::kNumericalFailure;
      res.message = fmt::format("non-finite iterate at iteration {}", iter);
      break;
    }
    // The switch to the scaled mode: a primal step of length ap should
    // scale the primal residual by (1 - ap).
    if (!scaled && ap_before >= 0.5 && rp.norm() > (1.0 - 0.5 * ap_before) * rp_before &&
        res.primal_infeasibility > 0.1 * options.feasibility_tolerance) {
      scaled = true;
      if (options.verbose) std::printf("        the scaled Schur complement from here on (the primal residual did not fall)\n");
    }
    rp_before = rp.norm();
    // Progress: the worst of the three measures against its tolerance. Near
    // the optimum (within 1e4 of the tolerances) rounding can stop progress
    // short of them (the Schur complement is ill-conditioned): after 8
    // iterations that did not take the merit below 0.7 times its value at
    // the last such progress, the best iterate is returned. Far from it the
    // measures need not fall monotonically.
    const double merit = std::max({res.relative_gap / options.gap_tolerance,
                                   res.primal_infeasibility / options.feasibility_tolerance,
                                   res.dual_infeasibility / options.feasibility_tolerance});
    if (merit < best_merit) {
      best_merit = merit;
      best = res;
      best.X = X;
      best.u = u;
      best.w = w;
    }
    // Converged first: a converged iterate is never reported as a stall.
    if (merit <= 1.0) {
      res.outcome = IpmOutcome::kOptimal;
      res.message = fmt::format("converged: relative gap {:.2e}, primal/dual residuals {:.2e}/{:.2e}",
                                res.relative_gap, res.primal_infeasibility, res.dual_infeasibility);
      break;
    }
    if (merit < 0.7 * progress_merit) {
      progress_merit = merit;
      progress_iter = iter;
    } else if (best_merit <= 1e4 && iter - progress_iter >= 8) {
      res = best;
      res.outcome = best_merit <= kReducedAccuracy ? IpmOutcome::kOptimalReducedAccuracy : IpmOutcome::kStalled;
      res.message = fmt::format("no progress for 8 iterations after iteration {} (relative gap {:.2e}, "
                                "primal/dual residuals {:.2e}/{:.2e}{})", progress_iter, res.relative_gap,
                                res.primal_infeasibility, res.dual_infeasibility,
                                best_merit <= kReducedAccuracy ? fmt::format(": within {:g} times the tolerances",
                                                                             kReducedAccuracy) : std::string());
      return res;
    }
    // (D) infeasible: X, u, w >= 0 with A(X) + u - w ~ 0 and a negative
    // objective, so that pobj + sqrt(m) bound ||A(X) + u - w|| < 0 (a Farkas
    // certificate for every y in the box; the caller checks it again).
    if (pobj < 0.0 && std::sqrt(static_cast<double>(m)) * bound * (P.b - rp).norm() <= -0.5 * pobj) {
      res.outcome = IpmOutcome::kDualInfeasible;
      res.message = fmt::format("infeasibility certificate at iteration {}: <C, X> + box = {:.3e}, "
                                "||A(X) + u - w|| = {:.3e}", iter, pobj, (P.b - rp).norm());
      break;
    }
    if (iter >= options.max_iterations) break;

    // Scaling and the Schur complement (lower triangle).
    bool ok = true;
    for (int l = 0; l < nb && ok; ++l) ok = nt_scaling(Lx[l], Lz[l], &sc[l]);
    if (!ok) {
      res.outcome = IpmOutcome::kNumericalFailure;
      res.message = fmt::format("an iterate lost positive definiteness at iteration {}", iter);
      break;
    }
    const VectorXd du = u.cwiseQuotient(zu), dw = w.cwiseQuotient(zw);
    // M_ij = sum_l <A_jl, W_l A_il W_l> plus the box terms, and the part of
    // the right-hand side that the complementarity target does not change.
    // Fast: from each coefficient's nonzeros. Scaled: from the scaled
    // coefficients (schur_complement_scaled), with every term of the
    // direction formed in the scaled space; taken, for the rest of the run,
    // once a step misses the primal residual it should have removed (above).
    if (scaled) {
      for (int l = 0; l < nb; ++l) {
        scaled_terms(P.blocks[l], sc[l].G, &cols[l]);
        RdS[l].noalias() = sc[l].G.transpose().lazyProduct(Rd[l]).lazyProduct(sc[l].G);
        symmetrize(&RdS[l]);
      }
      schur_complement_scaled(P, cols, &gram, &M);
    } else {
      std::vector<const MatrixXd*> Ws(nb);
      for (int l = 0; l < nb; ++l) {
        Ws[l] = &sc[l].W;
        WRdW[l].noalias() = sc[l].W * Rd[l] * sc[l].W;
      }
      schur_complement(P, flat, Ws, &M);
    }
    M.diagonal() += du + dw;
    llt.compute(M.selfadjointView<Eigen::Lower>());
    // Cholesky; near the optimum M can lose definiteness to rounding: then
    // a diagonal shift of 1e-14, 1e-12, 1e-10 times its largest diagonal.
    const double dmax = std::max(M.diagonal().maxCoeff(), 1e-300);
    for (double shift = 1e-14; llt.info() != Eigen::Success && shift <= 1e-10; shift *= 100.0) {
      MatrixXd Ms = M;
      Ms.diagonal().array() += shift * dmax;
      llt.compute(Ms.selfadjointView<Eigen::Lower>());
    }
    if (llt.info() != Eigen::Success) {
      res.outcome = IpmOutcome::kNumericalFailure;
      res.message = fmt::format("the Schur complement could not be factored at iteration {}", iter);
      break;
    }
    VectorXd base = rp + du.cwiseProduct(rdu) - dw.cwiseProduct(rdw);
    if (scaled) {
      add_scaled_At(P, cols, RdS, &base);
    } else {
      base += apply_A(WRdW);
    }

    // One Newton direction for the complementarity right-hand side Rc
    // (dX + W dZ W = Rc per block; u + du dzu = Rcu, w + dw dzw = Rcw),
    // given also scaled, Rcs = G^-1 Rc G^-T. The primal step is formed in
    // the scaled space, dXs = Rcs - G' dZ G: the unscaled Rc - W dZ W is a
    // difference of terms of the size of ||W||^2 ||dZ||, whose rounding
    // (W is ill-conditioned near the optimum) would stall the primal
    // residual near 1e-8.
    VectorXd dy, dzu, dzw, ddu, ddw;
    const auto direction = [&](const VectorXd& Rcu, const VectorXd& Rcw) {
      VectorXd rhs = base - Rcu + Rcw;
      if (scaled) {
        VectorXd at = VectorXd::Zero(m);
        add_scaled_At(P, cols, Rcs, &at);
        rhs -= at;
      } else {
        rhs -= apply_A(Rc);
      }
      dy = llt.solve(rhs);
      // Iterative refinement: M is ill-conditioned near the optimum (and
      // its factor may be of a shifted M).
      double rn_prev = kInf;
      for (int k = 0; k < 10; ++k) {
        const VectorXd r = rhs - M.selfadjointView<Eigen::Lower>() * dy;
        const double rn = r.norm();
        if (!(rn < 0.5 * rn_prev)) break;
        rn_prev = rn;
        dy += llt.solve(r);
      }
      for (int l = 0; l < nb; ++l) {
        if (scaled) {
          // G' dZ G = G' Rd G - sum_i dy_i At_i.
          const auto& terms = P.blocks[l].terms;
          VectorXd dyl(terms.size());
          for (size_t ti = 0; ti < terms.size(); ++ti) dyl(ti) = dy(terms[ti].var);
          dZs[l] = RdS[l];
          subtract_unpacked(VectorXd(cols[l] * dyl).data(), &dZs[l]);
        } else {
          dZ[l] = Rd[l];
          minus_At(dy, l, &dZ[l]);
          dZs[l].noalias() = sc[l].G.transpose().lazyProduct(dZ[l]).lazyProduct(sc[l].G);
        }
        symmetrize(&dZs[l]);
        dXs[l] = Rcs[l] - dZs[l];
      }
      dzu = rdu - dy;
      dzw = rdw + dy;
      ddu = Rcu - du.cwiseProduct(dzu);
      ddw = Rcw - dw.cwiseProduct(dzw);
    };
    const auto steps = [&](double* ap, double* ad) {
      *ap = std::min(max_step_lp(u, ddu), max_step_lp(w, ddw));
      *ad = std::min(max_step_lp(zu, dzu), max_step_lp(zw, dzw));
      for (int l = 0; l < nb; ++l) {
        *ap = std::min(*ap, max_step(sc[l].lambda, dXs[l]));
        *ad = std::min(*ad, max_step(sc[l].lambda, dZs[l]));
      }
    };

    // Predictor (affine scaling): Rc = -X. (The unscaled Rc enters only the
    // fast mode's right-hand side.)
    for (int l = 0; l < nb; ++l) {
      if (!scaled) Rc[l] = -X[l];
      Rcs[l] = -sc[l].lambda.asDiagonal().toDenseMatrix();
    }
    direction(-u, -w);
    double ap = 0.0, ad = 0.0;
    steps(&ap, &ad);
    ap = std::min(1.0, ap);
    ad = std::min(1.0, ad);
    double comp_aff = (u + ap * ddu).dot(zu + ad * dzu) + (w + ap * ddw).dot(zw + ad * dzw);
    for (int l = 0; l < nb; ++l) {
      // <X + ap dX, Z + ad dZ>, in the scaled space (G^-1 X G^-T = G' Z G = diag(lambda)).
      MatrixXd xs = ap * dXs[l], zs = ad * dZs[l];
      xs.diagonal() += sc[l].lambda;
      zs.diagonal() += sc[l].lambda;
      comp_aff += inner(xs, zs);
      dXa[l] = dXs[l];  // scaled, for the corrector
      dZa[l] = dZs[l];
    }
    const VectorXd ddua = ddu, ddwa = ddw, dzua = dzu, dzwa = dzw;
    const double sigma = std::clamp(std::pow(std::max(comp_aff, 0.0) / std::max(comp, 1e-300), 3.0), 0.0, 1.0);
    // The target is not taken below half the gap tolerance: a smaller mu
    // only worsens the conditioning of W while the residuals still fall.
    const double smu = std::max(sigma * mu, 0.5 * options.gap_tolerance * denom / dim);

    // Corrector (Mehrotra): in the scaled space
    // lambda o (dx + dz) = sigma mu I - lambda o lambda - dxa o dza.
    for (int l = 0; l < nb; ++l) {
      const Scaling& s = sc[l];
      const MatrixXd& dxs = dXa[l];
      const MatrixXd& dzs = dZa[l];
      MatrixXd R = -0.5 * (dxs * dzs + dzs * dxs);
      const int k = static_cast<int>(s.lambda.size());
      for (int i = 0; i < k; ++i) R(i, i) += smu - s.lambda(i) * s.lambda(i);
      for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) R(i, j) *= 2.0 / (s.lambda(i) + s.lambda(j));
      symmetrize(&R);
      if (!scaled) {
        Rc[l] = s.G * R * s.G.transpose();
        symmetrize(&Rc[l]);
      }
      Rcs[l] = std::move(R);
    }
    const VectorXd Rcu = (VectorXd::Constant(m, smu) - u.cwiseProduct(zu) - ddua.cwiseProduct(dzua)).cwiseQuotient(zu);
    const VectorXd Rcw = (VectorXd::Constant(m, smu) - w.cwiseProduct(zw) - ddwa.cwiseProduct(dzwa)).cwiseQuotient(zw);
    direction(Rcu, Rcw);
    steps(&ap, &ad);
    const double tau = 0.9 + 0.09 * std::min(std::min(1.0, ap), std::min(1.0, ad));
    ap = std::min(1.0, tau * ap);
    ad = std::min(1.0, tau * ad);
    // The factors, updated in the scaled space; a step that rounding makes
    // leave the cone is shortened.
    bool moved = false;
    for (int tries = 0; tries < 8 && !moved; ++tries, ap *= 0.8, ad *= 0.8) {
      std::vector<MatrixXd> Fx(nb), Fz(nb);
      moved = true;
      for (int l = 0; l < nb && moved; ++l) {
        moved = scaled_factor(sc[l].lambda, dXs[l], ap, &Fx[l]) && scaled_factor(sc[l].lambda, dZs[l], ad, &Fz[l]);
      }
      if (!moved) continue;
      for (int l = 0; l < nb; ++l) {
        Lx[l] = sc[l].G * Fx[l];
        Lz[l] = sc[l].Ginv.transpose() * Fz[l];
        X[l] = Lx[l] * Lx[l].transpose();
        Z[l] = Lz[l] * Lz[l].transpose();
        symmetrize(&X[l]);
        symmetrize(&Z[l]);
      }
    }
    if (!moved) {
      res.outcome = IpmOutcome::kNumericalFailure;
      res.message = fmt::format("no step keeps the iterate positive definite (iteration {})", iter);
      break;
    }
    ap /= 0.8;
    ad /= 0.8;
    ap_before = ap;
    u += ap * ddu;
    w += ap * ddw;
    y += ad * dy;
    zu += ad * dzu;
    zw += ad * dzw;
    small_steps = (ap < 1e-8 && ad < 1e-8) ? small_steps + 1 : 0;
    if (small_steps >= 3) {
      res.outcome = IpmOutcome::kStalled;
      res.message = fmt::format("steps below 1e-8 for 3 iterations (iteration {})", iter);
      res.iterations = iter + 1;
      res.y = y;
      break;
    }
  }
  res.X = X;
  res.u = u;
  res.w = w;
  return res;
}

}  // namespace aerolpv::sdp::internal
