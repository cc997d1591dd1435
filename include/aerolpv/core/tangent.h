// SPDX-License-Identifier: Apache-2.0
/// @file
/// A one-direction forward-mode dual number over any base scalar T (double
/// or an Eigen AutoDiffScalar), used to take the exact derivative dCD/dq of
/// the drag build-up inside a templated right-hand side (the quasi-LPV form,
/// qlpv/qlpv_form_model.h). One of the scalars every aerodynamic model is
/// evaluated with (aero/aero_model.h). Nesting it over an AD scalar gives the derivative of
// dCD/dq itself, so the eq. (31) model stays differentiable by AD.
//
// Only the operations the aerodynamic models (aero/aero_model.h) and the
// table lookups (tables/table.h) use are defined. value_of() returns the
// double value (segment selection by value, as for every scalar).
#pragma once

#include "aerolpv/core/scalar.h"

namespace aerolpv::ad {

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

// Elementary functions (used by expression-graph aerodynamics and the ISA
// on this scalar): f(v + d e) = f(v) + f'(v) d e, with f'(v) on the base
// scalar, so a nested AD base keeps every derivative.
template <class T>
Tangent<T> sin(const Tangent<T>& a) {
  using std::cos;
  using std::sin;
  return {sin(a.v), cos(a.v) * a.d};
}
template <class T>
Tangent<T> cos(const Tangent<T>& a) {
  using std::cos;
  using std::sin;
  return {cos(a.v), -sin(a.v) * a.d};
}
template <class T>
Tangent<T> tan(const Tangent<T>& a) {
  using std::cos;
  using std::tan;
  const T c = cos(a.v);
  return {tan(a.v), a.d / (c * c)};
}
template <class T>
Tangent<T> asin(const Tangent<T>& a) {
  using std::asin;
  using std::sqrt;
  return {asin(a.v), a.d / sqrt(1.0 - a.v * a.v)};
}
template <class T>
Tangent<T> acos(const Tangent<T>& a) {
  using std::acos;
  using std::sqrt;
  return {acos(a.v), -a.d / sqrt(1.0 - a.v * a.v)};
}
template <class T>
Tangent<T> atan(const Tangent<T>& a) {
  using std::atan;
  return {atan(a.v), a.d / (1.0 + a.v * a.v)};
}
template <class T>
Tangent<T> atan2(const Tangent<T>& y, const Tangent<T>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  return {atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2};
}
template <class T>
Tangent<T> exp(const Tangent<T>& a) {
  using std::exp;
  const T e = exp(a.v);
  return {e, e * a.d};
}
template <class T>
Tangent<T> log(const Tangent<T>& a) {
  using std::log;
  return {log(a.v), a.d / a.v};
}
template <class T>
Tangent<T> sqrt(const Tangent<T>& a) {
  using std::sqrt;
  const T s = sqrt(a.v);
  return {s, a.d / (2.0 * s)};
}
template <class T>
Tangent<T> pow(const Tangent<T>& a, double p) {
  using std::pow;
  return {pow(a.v, p), p * pow(a.v, p - 1.0) * a.d};
}

}  // namespace aerolpv::ad
