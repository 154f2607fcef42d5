// The project's exception types: Error, bad input (scene, data file, packing) that names where it is,
// and InternalError, a bug.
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

// A broken invariant or a misuse of the library's interface (a bug, not bad input): never an Error,
// so that the CLI reports it as an internal error (exit code 4) and a caller cannot mistake it for
// a problem in the input.
class InternalError : public std::logic_error {
 public:
  InternalError(const std::string& where, const std::string& what) : std::logic_error(where + ": " + what) {}
};

}  // namespace tpdnet
