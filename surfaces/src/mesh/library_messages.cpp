#include "mesh/library_messages.hpp"

#include <iostream>

#include <OpenMesh/Core/System/omstream.hh>

namespace texgen::surfaces::detail {

namespace {

std::recursive_mutex& capture_mutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

// Shared by nested captures; only the outermost one installs and restores it.
std::stringstream& captured() {
  static std::stringstream text;
  return text;
}

int& depth() {
  static int value = 0;
  return value;
}

}  // namespace

LibraryMessageCapture::LibraryMessageCapture() : lock_(capture_mutex()) {
  outermost_ = depth()++ == 0;
  if (!outermost_) return;
  captured().str({});
  captured().clear();
  // omerr/omlog/omout forward to std::cerr/std::cout objects, so redirecting those buffers
  // catches OpenMesh's own streams as well as its direct std::cerr writes.
  saved_cerr_ = std::cerr.rdbuf(captured().rdbuf());
  saved_clog_ = std::clog.rdbuf(captured().rdbuf());
  log_was_enabled_ = omlog().is_enabled();
  out_was_enabled_ = omout().is_enabled();
  omlog().disable();
  omout().disable();
}

LibraryMessageCapture::~LibraryMessageCapture() {
  --depth();
  if (!outermost_) return;
  omerr().flush();
  std::cerr.flush();
  std::cerr.rdbuf(saved_cerr_);
  std::clog.rdbuf(saved_clog_);
  if (log_was_enabled_) omlog().enable();
  if (out_was_enabled_) omout().enable();
}

std::string LibraryMessageCapture::first_line() {
  omerr().flush();
  std::cerr.flush();
  std::istringstream lines(captured().str());
  std::string line;
  while (std::getline(lines, line)) {
    const auto begin = line.find_first_not_of(" \t\r");
    if (begin == std::string::npos) continue;
    const auto end = line.find_last_not_of(" \t\r");
    return line.substr(begin, end - begin + 1);
  }
  return {};
}

}  // namespace texgen::surfaces::detail
