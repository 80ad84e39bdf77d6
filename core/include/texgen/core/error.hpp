#pragma once
/// \file
/// The one error type the libraries throw for bad input or failed I/O. The CLI prints it as
/// `texgen: <what> (<why>)` and exits non-zero.

#include <stdexcept>
#include <string>

namespace texgen::core {

/// A failure with context: `what` names the thing that failed (a file, a parameter),
/// `why` says what is wrong and, where possible, what would be right.
class Error : public std::runtime_error {
 public:
  Error(std::string what, std::string why)
      : std::runtime_error(what + " (" + why + ")"), what_(std::move(what)), why_(std::move(why)) {}
  const std::string& subject() const noexcept { return what_; }
  const std::string& reason() const noexcept { return why_; }

 private:
  std::string what_;
  std::string why_;
};

}  // namespace texgen::core
