// SPDX-License-Identifier: Apache-2.0
/// @file
/// The scalar types aerolpv is templated on, and the math shim that lets model
/// code call `sin`, `atan`, `pow`, ... unqualified for every one of them.
///
/// This is the only file that names `Eigen::AutoDiffScalar`. Model code is
/// written once as a template on `T` and instantiated for `double` (values)
/// and for the AD types below (exact Jacobians).
///
/// Eigen's AutoDiffScalar compares by value only: a branch (a table segment, a
/// saturation) is picked from the value and the derivative is that branch's.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <type_traits>

namespace aerolpv {

/// Forward-mode AD scalar with a dynamically sized derivative vector.
using AutoDiffXd = Eigen::AutoDiffScalar<Eigen::VectorXd>;

/// Forward-mode AD scalar with a fixed number of derivative directions
/// (no heap allocation; the fast choice for Jacobians of known size).
template <int N>
using AutoDiffN = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

namespace detail {
template <class T>
struct is_autodiff : std::false_type {};
template <class D>
struct is_autodiff<Eigen::AutoDiffScalar<D>> : std::true_type {};
}  // namespace detail

/// True for Eigen::AutoDiffScalar instantiations.
template <class T>
inline constexpr bool is_autodiff_v = detail::is_autodiff<std::remove_cv_t<T>>::value;

/// The plain value of a scalar (the value part of an AD scalar).
inline double value_of(double x) { return x; }
template <class D>
double value_of(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}

/// Sets the plain value of a scalar and leaves its derivatives alone (used
/// where the value is computed more exactly than the derivative's formula
/// gives it, e.g. the table interpolation).
inline void set_value(double& x, double v) { x = v; }
template <class D>
void set_value(Eigen::AutoDiffScalar<D>& x, double v) {
  x.value() = v;
}

/// Converts a double to the scalar type `T` (a constant: zero derivatives).
template <class T>
T make_constant(double v) {
  if constexpr (is_autodiff_v<T>) {
    T out(v);
    return out;
  } else {
    return static_cast<T>(v);
  }
}

/// Seeds AD variable `index` of `n` directions with value `v`.
template <class T>
T make_variable(double v, int n, int index) {
  static_assert(is_autodiff_v<T>, "make_variable needs an AD scalar");
  T out;
  out.value() = v;
  out.derivatives().setZero(n);
  out.derivatives()(index) = 1.0;
  return out;
}

}  // namespace aerolpv

// Math functions Eigen's AutoDiffScalar lacks (unary atan, pow(AD, AD)).
// Defined in Eigen's namespace so that ADL finds them like Eigen's own.
namespace Eigen {
template <class D>
AutoDiffScalar<typename internal::remove_all<D>::type::PlainObject> atan(
    const AutoDiffScalar<D>& x) {
  using Plain = typename internal::remove_all<D>::type::PlainObject;
  using std::atan;
  const double v = x.value();
  return AutoDiffScalar<Plain>(atan(v), x.derivatives() * (1.0 / (1.0 + v * v)));
}
}  // namespace Eigen
