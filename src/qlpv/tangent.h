// SPDX-License-Identifier: Apache-2.0
// Internal to src/qlpv: a one-direction forward-mode dual number over any
// base scalar T (double or an Eigen AutoDiffScalar), used to take the exact
// derivative dCD/dq of the drag build-up inside a templated right-hand side
// (qlpv_form_model.cc). Nesting it over an AD scalar gives the derivative of
// dCD/dq itself, so the eq. (31) model stays differentiable by AD.
//
// Only the operations the aero build-up (aero/aero_coefficients.h) and the
// table lookups (tables/table.h) use are defined. value_of() returns the
// double value (segment selection by value, as for every scalar).
#pragma once

#include "aerolpv/core/scalar.h"

namespace aerolpv::qlpv_internal {

template <class T>
struct Tangent {
  T v;  ///< value
  T d;  ///< derivative along the one direction

  Tangent() : v(make_constant<T>(0.0)), d(make_constant<T>(0.0)) {}
  explicit Tangent(double c) : v(make_constant<T>(c)), d(make_constant<T>(0.0)) {}
  Tangent(T value, T derivative) : v(std::move(value)), d(std::move(derivative)) {}

  Tangent& operator+=(const Tangent& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Tangent& operator-=(const Tangent& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
};

/// A constant (zero derivative) of value `x`.
template <class T>
Tangent<T> constant(const T& x) {
  return {x, make_constant<T>(0.0)};
}

template <class T>
double value_of(const Tangent<T>& x) {
  return aerolpv::value_of(x.v);
}

template <class T>
void set_value(Tangent<T>& x, double v) {
  aerolpv::set_value(x.v, v);
}

template <class T>
Tangent<T> operator-(const Tangent<T>& a) {
  return {-a.v, -a.d};
}
template <class T>
Tangent<T> operator+(const Tangent<T>& a, const Tangent<T>& b) {
  return {a.v + b.v, a.d + b.d};
}
template <class T>
Tangent<T> operator-(const Tangent<T>& a, const Tangent<T>& b) {
  return {a.v - b.v, a.d - b.d};
}
template <class T>
Tangent<T> operator*(const Tangent<T>& a, const Tangent<T>& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d};
}
template <class T>
Tangent<T> operator/(const Tangent<T>& a, const Tangent<T>& b) {
  const T inv = 1.0 / b.v;
  return {a.v * inv, (a.d - a.v * inv * b.d) * inv};
}
template <class T>
Tangent<T> operator+(const Tangent<T>& a, double c) {
  return {a.v + c, a.d};
}
template <class T>
Tangent<T> operator+(double c, const Tangent<T>& a) {
  return {c + a.v, a.d};
}
template <class T>
Tangent<T> operator-(const Tangent<T>& a, double c) {
  return {a.v - c, a.d};
}
template <class T>
Tangent<T> operator-(double c, const Tangent<T>& a) {
  return {c - a.v, -a.d};
}
template <class T>
Tangent<T> operator*(const Tangent<T>& a, double c) {
  return {a.v * c, a.d * c};
}
template <class T>
Tangent<T> operator*(double c, const Tangent<T>& a) {
  return {c * a.v, c * a.d};
}
template <class T>
Tangent<T> operator/(const Tangent<T>& a, double c) {
  return {a.v / c, a.d / c};
}
template <class T>
Tangent<T> operator/(double c, const Tangent<T>& a) {
  const T inv = 1.0 / a.v;
  return {c * inv, -c * inv * inv * a.d};
}

}  // namespace aerolpv::qlpv_internal
