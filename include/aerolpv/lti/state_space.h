// SPDX-License-Identifier: Apache-2.0
/// @file
/// Continuous-time LTI state-space systems with named states, inputs and
/// outputs, and the interconnections used to build a weighted generalized
/// plant: series, parallel, feedback, append, connect-by-signal-name, and
/// proper transfer functions (weights) realised in state space.
///
/// \f[ \dot x = A x + B u, \qquad y = C x + D u. \f]
///
/// Every function validates its arguments and throws `InputError` naming the
/// system (`context`), the field and the offending size, name or value.
/// Nothing here is tied to the aircraft: the gridded LPV layer
/// (lpv/gridded_lpv_system.h) applies the same operations node by node.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace aerolpv::lti {

/// A continuous-time LTI system `(A, B, C, D)` with one name per state, input
/// and output. Names are unique within each list.
struct StateSpace {
  Eigen::MatrixXd A;  ///< n x n
  Eigen::MatrixXd B;  ///< n x m
  Eigen::MatrixXd C;  ///< p x n
  Eigen::MatrixXd D;  ///< p x m
  std::vector<std::string> state_names;   ///< n names
  std::vector<std::string> input_names;   ///< m names
  std::vector<std::string> output_names;  ///< p names

  int num_states() const { return static_cast<int>(A.rows()); }
  int num_inputs() const { return static_cast<int>(B.cols()); }
  int num_outputs() const { return static_cast<int>(C.rows()); }

  /// Throws InputError (prefixed by `context`) unless the dimensions agree,
  /// every entry is finite, and the name lists have the right lengths with
  /// no duplicates or empty names.
  void validate(std::string_view context) const;

  /// Index of a named input / output / state; throws InputError listing the
  /// known names when absent.
  int input_index(std::string_view name) const;
  int output_index(std::string_view name) const;
  int state_index(std::string_view name) const;
};

/// Builds and validates a system. Empty name lists get default names
/// `x1..xn`, `u1..um`, `y1..yp`.
StateSpace make_state_space(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
                            Eigen::MatrixXd D, std::vector<std::string> state_names = {},
                            std::vector<std::string> input_names = {},
                            std::vector<std::string> output_names = {});

/// A static gain `y = D u` (no states).
StateSpace static_gain(Eigen::MatrixXd D, std::vector<std::string> input_names = {},
                       std::vector<std::string> output_names = {});

/// A single-input single-output proper transfer function
/// `num(s)/den(s)`, coefficients in descending powers of s (MATLAB's `tf`
/// order), realised in controllable canonical form. `den` must have a
/// non-zero leading coefficient and `deg(num) <= deg(den)` (leading zeros of
/// `num` do not count); both are normalised by `den[0]`. State names are
/// `<prefix>1..`, where prefix defaults to the output name + "_x".
StateSpace transfer_function(const std::vector<double>& num, const std::vector<double>& den,
                             std::string input_name, std::string output_name,
                             std::string state_prefix = "");

/// First-order weight `k (s + z)/(s + p)` written as
/// `(b1 s + b0)/(s + a0)`: `transfer_function({b1, b0}, {1, a0}, ...)`.
StateSpace first_order(double b1, double b0, double a0, std::string input_name,
                       std::string output_name);
/// Second-order weight `(b2 s^2 + b1 s + b0)/(s^2 + a1 s + a0)`.
StateSpace second_order(double b2, double b1, double b0, double a1, double a0,
                        std::string input_name, std::string output_name);

/// `second(first(u))`: outputs of `first` feed the inputs of `second` in
/// order (sizes must agree). Names: inputs of `first`, outputs of `second`,
/// states of `first` then `second`.
StateSpace series(const StateSpace& first, const StateSpace& second);
/// `a(u) + b(u)`: same input and output counts; names of `a`.
StateSpace parallel(const StateSpace& a, const StateSpace& b);
/// Block-diagonal stacking: inputs `[a; b]`, outputs `[a; b]`, states `[a; b]`.
/// Duplicate names across `a` and `b` are an error.
StateSpace append(const StateSpace& a, const StateSpace& b);
/// Closed loop of `plant` with `controller` in the feedback path,
/// `u = r + sign * controller(y)` (sign = -1: negative feedback, MATLAB's
/// `feedback(G, K)`; +1: positive). All plant outputs feed the controller,
/// whose outputs add to all plant inputs. Throws InputError if
/// `I - sign D_plant D_controller` is singular (algebraic loop not well posed).
StateSpace feedback(const StateSpace& plant, const StateSpace& controller, double sign = -1.0);

/// A summing junction for `connect`: `output = sum_k gain_k * signal_k`.
struct Summation {
  std::string output;
  std::vector<std::pair<std::string, double>> terms;  ///< (signal name, gain)
};

/// MATLAB-`connect`-style interconnection by signal name. Every block input
/// is driven by the signal of the same name, which must be exactly one of:
/// an external input (listed in `inputs`), a block output, or a summation
/// output. `outputs` lists the signals (block outputs, summation outputs or
/// external inputs) that become the outputs of the result, in order. State
/// names are the blocks' (they must be unique across blocks). Algebraic
/// loops are solved; an ill-posed one is an InputError. Unknown or
/// ambiguous signal names are InputErrors that name the signal.
StateSpace connect(const std::vector<StateSpace>& blocks, const std::vector<Summation>& sums,
                   const std::vector<std::string>& inputs, const std::vector<std::string>& outputs);

/// Sub-system with the named inputs and outputs, in the order given.
StateSpace select(const StateSpace& sys, const std::vector<std::string>& inputs,
                  const std::vector<std::string>& outputs);

/// Renames (prefix + old name) every state; used to keep state names unique
/// when a block is used twice.
StateSpace with_state_prefix(StateSpace sys, std::string_view prefix);

}  // namespace aerolpv::lti
