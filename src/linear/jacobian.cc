#include "aerolpv/linear/jacobian.h"

#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

ModelJacobians model_jacobians(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                               const InputVectord& u, LookupCounter* counter) {
  constexpr int kN = kNumStates + kNumInputs;
  using Ad = AutoDiffN<kN>;
  StateVector<Ad> xa;
  InputVector<Ad> ua;
  for (int i = 0; i < kNumStates; ++i) xa(i) = make_variable<Ad>(x(i), kN, i);
  for (int j = 0; j < kNumInputs; ++j) ua(j) = make_variable<Ad>(u(j), kN, kNumStates + j);
  const StateVector<Ad> f = longitudinal_derivatives<Ad>(ac, opt, xa, ua, counter);
  ModelJacobians out;
  for (int i = 0; i < kNumStates; ++i) {
    out.xdot(i) = f(i).value();
    out.a.row(i) = f(i).derivatives().head<kNumStates>().transpose();
    out.b.row(i) = f(i).derivatives().tail<kNumInputs>().transpose();
  }
  return out;
}

}  // namespace aerolpv
