#pragma once
// OpenMesh's readers and add_face() print to omerr/omlog/std::cerr on bad input. While one
// of these objects lives, that output is captured instead (so the CLI prints exactly one
// line) and can be quoted in our own error messages. Re-entrant; concurrent users serialise.

#include <mutex>
#include <sstream>
#include <streambuf>
#include <string>

namespace texgen::surfaces::detail {

class LibraryMessageCapture {
 public:
  LibraryMessageCapture();
  ~LibraryMessageCapture();
  LibraryMessageCapture(const LibraryMessageCapture&) = delete;
  LibraryMessageCapture& operator=(const LibraryMessageCapture&) = delete;

  /// The first non-empty captured line, trimmed (empty when nothing was printed).
  std::string first_line();

 private:
  std::unique_lock<std::recursive_mutex> lock_;
  bool outermost_ = false;
  std::streambuf* saved_cerr_ = nullptr;
  std::streambuf* saved_clog_ = nullptr;
  bool log_was_enabled_ = true;
  bool out_was_enabled_ = true;
};

}  // namespace texgen::surfaces::detail
