#pragma once
// The local index of each face of one chart, looked up by mesh face index in O(1), at a cost
// that grows with the chart's size rather than the mesh's.

#include <cstdint>
#include <vector>

#include "atlas/faces.hpp"

namespace texgen::surfaces::detail {

/// Maps the faces of a chart (a list of mesh face indices, which must outlive the index
/// unchanged) to their positions in the list; other faces map to -1. Uses a table-sized array
/// kept per thread (4 bytes per mesh face; only the chart's entries are written, and cleared
/// again on destruction); an index made while another is alive on the same thread gets an
/// array of its own.
class LocalIndex {
 public:
  LocalIndex(const AtlasFaces& table, const std::vector<std::uint32_t>& faces);
  ~LocalIndex();
  LocalIndex(const LocalIndex&) = delete;
  LocalIndex& operator=(const LocalIndex&) = delete;

  /// Position of face f in the list, -1 when it is not there.
  std::int32_t operator[](std::uint32_t f) const { return (*slots_)[f]; }

 private:
  const std::vector<std::uint32_t>& faces_;
  std::vector<std::int32_t> own_;  // used when the thread's array is taken
  std::vector<std::int32_t>* slots_;
  bool shared_;
};

}  // namespace texgen::surfaces::detail
