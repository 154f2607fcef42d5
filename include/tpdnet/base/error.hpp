// The project's exception types: Error, bad input (scene, data file, packing) that names where it is;
// SolverFailure, an Error that is a numerical failure of a solver on valid input; and InternalError, a bug.
#pragma once

#include <stdexcept>
#include <string>

namespace tpdnet {

// Thrown for invalid input. `where` names the place (a file and line, a scene key, a particle),
// and the message reads "where: what".
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
  Error(const std::string& where, const std::string& what) : std::runtime_error(where + ": " + what) {}
};

// A solver that did not reach its tolerance or balance on input that was valid (the CLI's exit code 3,
// Python's tpdnet.SolverError): an Error, so that a caller that catches Error sees it too.
class SolverFailure : public Error {
 public:
  using Error::Error;
};

// A broken invariant or a misuse of the library's interface (a bug, not bad input): never an Error,
// so that the CLI reports it as an internal error (exit code 4) and a caller cannot mistake it for
// a problem in the input.
class InternalError : public std::logic_error {
 public:
  InternalError(const std::string& where, const std::string& what) : std::logic_error(where + ": " + what) {}
};

}  // namespace tpdnet
