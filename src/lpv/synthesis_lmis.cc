// SPDX-License-Identifier: Apache-2.0
#include "synthesis_lmis.h"

#include <Eigen/Core>

namespace aerolpv::lpv::internal {

sdp::AffineMatrix StageTerms::gamma_identity(int size) const {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(size, size);
  if (gamma_var >= 0) {
    sdp::AffineMatrix g(size, size);
    g.add_term(gamma_var, I);
    return g;
  }
  return sdp::AffineMatrix(Eigen::MatrixXd(gamma_value * I));
}

void StageTerms::add(sdp::LmiProblem& problem, std::string name, sdp::AffineMatrix F,
                     double strictness) const {
  if (margin_var >= 0) F.add_term(margin_var, Eigen::MatrixXd::Identity(F.rows(), F.cols()));
  problem.add_lmi(std::move(name), F, strictness);
}

StageTerms stage_one(sdp::LmiProblem& problem) {
  StageTerms s;
  s.gamma_var = problem.add_scalar("gamma");
  problem.set_objective_coefficient(s.gamma_var, 1.0);
  return s;
}

StageTerms stage_two(sdp::LmiProblem& problem, double gamma) {
  StageTerms s;
  s.gamma_value = gamma;
  s.margin_var = problem.add_scalar("s");
  problem.set_objective_coefficient(s.margin_var, -1.0);
  sdp::AffineMatrix cap(Eigen::MatrixXd::Constant(1, 1, -1.0));  // s - 1 <= 0
  cap.add_term(s.margin_var, Eigen::MatrixXd::Constant(1, 1, 1.0));
  problem.add_lmi("back-off margin s <= 1", cap);
  return s;
}

}  // namespace aerolpv::lpv::internal
