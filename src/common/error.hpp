#pragma once
/// \file
/// The exception types of bendlab. Every error that a user can cause (a bad file, a bad parameter, a bad mesh)
/// is reported by throwing one of these, with a message that says what is wrong, where, and what would be valid.
/// Nothing in the library aborts the process.

#include <sstream>
#include <stdexcept>
#include <string>

namespace bendlab {

/// Base class of every bendlab error.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A mesh that violates a precondition (bad index, degenerate or non-manifold element, NaN coordinate, ...).
class MeshError : public Error {
 public:
  using Error::Error;
};

/// A file that cannot be read or parsed; the message carries the path and, where known, the line.
class FileError : public Error {
 public:
  using Error::Error;
};

/// A parameter outside its valid range; the message names the parameter and the valid range.
class ParameterError : public Error {
 public:
  using Error::Error;
};

/// A non-finite (NaN) energy or derivative met during evaluation; the message names the term and the element.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// A programmer precondition violated inside the library (a bug, or a misuse of the C++ API).
class PreconditionError : public Error {
 public:
  using Error::Error;
};

namespace detail {
template <class... Args>
std::string concat(const Args&... args) {
  std::ostringstream s;
  s.precision(17);
  (s << ... << args);
  return s.str();
}
}  // namespace detail

}  // namespace bendlab

/// Checks a programmer precondition; throws PreconditionError with the expression, the message and file:line.
#define BENDLAB_REQUIRE(cond, ...)                                                                     \
  do {                                                                                               \
    if (!(cond))                                                                                     \
      throw ::bendlab::PreconditionError(::bendlab::detail::concat(                                  \
          __FILE__, ":", __LINE__, ": precondition `", #cond, "` failed: ", __VA_ARGS__));          \
  } while (0)
