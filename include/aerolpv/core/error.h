// SPDX-License-Identifier: Apache-2.0
/// @file
/// The exception types aerolpv throws for bad input or bad data.
///
/// Three tiers of error: a programmer bug is an assert; bad input or data
/// throws an `aerolpv::Error` subtype whose message says what value, where, and
/// what is allowed; a solver that does not converge is an outcome reported in
/// its Summary, never an exception.
#pragma once

#include <stdexcept>
#include <string>

namespace aerolpv {

/// Base class of every error aerolpv throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A data file (aircraft table, description, input time series) is missing or
/// malformed. The message names the file and, where it applies, the line.
class DataError : public Error {
 public:
  using Error::Error;
};

/// An argument is outside its allowed range or of the wrong shape. The message
/// names the argument, its value and the allowed range.
class InputError : public Error {
 public:
  using Error::Error;
};

/// An output could not be written (unwritable path, full disk).
class OutputError : public Error {
 public:
  using Error::Error;
};

}  // namespace aerolpv
