#pragma once
// One error model for the whole product.
//
// Fatal conditions (a missing file, a bad config value, SUMO gone) are thrown as
// coopsim::Error, which carries *where* it happened (a file, a key, a command) next to
// *what* went wrong; the CLI prints it as one line and exits 1. Recoverable
// conditions (a malformed DDS sample, a dropped message) are never thrown: the
// component that meets them drops, counts and logs once.
#include <stdexcept>
#include <string>

namespace coopsim {

class Error : public std::runtime_error {
 public:
  Error(std::string where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// Bad command-line usage: the CLI exits 2 instead of 1.
class UsageError : public Error {
 public:
  using Error::Error;
};

}  // namespace coopsim
