#include "quality/duplicate_patches.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace texgen::synthesis::detail {
namespace {

std::uint64_t patch_hash(const PatchImage& image, int index) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  const Float4* p = image.patch(index);
  for (int r = 0; r < image.k; ++r) {
    const Float4* row = p + static_cast<size_t>(r) * static_cast<size_t>(image.width);
    for (int x = 0; x < image.k; ++x) {
      for (int c = 0; c < 3; ++c) {
        const float v = row[x][c] + 0.0f;  // -0 and +0 alike
        std::uint32_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        h = (h ^ bits) * 0x100000001b3ull;
      }
    }
  }
  return h;
}

bool same_patch(const PatchImage& image, int a, int b) {
  const Float4* pa = image.patch(a);
  const Float4* pb = image.patch(b);
  for (int r = 0; r < image.k; ++r) {
    const size_t offset = static_cast<size_t>(r) * static_cast<size_t>(image.width);
    for (int x = 0; x < image.k; ++x) {
      const Float4 va = pa[offset + static_cast<size_t>(x)];
      const Float4 vb = pb[offset + static_cast<size_t>(x)];
      if (va[0] != vb[0] || va[1] != vb[1] || va[2] != vb[2]) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<int> lowest_duplicates(const PatchImage& image) {
  const int count = image.count();
  std::vector<std::uint64_t> hash(static_cast<size_t>(count));
  tbb::parallel_for(tbb::blocked_range<int>(0, count), [&](const tbb::blocked_range<int>& range) {
    for (int i = range.begin(); i != range.end(); ++i) {
      hash[static_cast<size_t>(i)] = patch_hash(image, i);
    }
  });
  std::vector<int> order(static_cast<size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const std::uint64_t ha = hash[static_cast<size_t>(a)], hb = hash[static_cast<size_t>(b)];
    return ha != hb ? ha < hb : a < b;
  });
  std::vector<int> lowest(static_cast<size_t>(count));
  std::vector<int> groups;  // lowest index of each group of values within one hash run
  for (size_t begin = 0; begin < order.size();) {
    size_t end = begin + 1;
    const std::uint64_t h = hash[static_cast<size_t>(order[begin])];
    while (end < order.size() && hash[static_cast<size_t>(order[end])] == h) ++end;
    groups.clear();
    for (size_t i = begin; i < end; ++i) {  // ascending index within the run
      const int patch = order[i];
      int found = patch;
      for (const int g : groups) {
        if (same_patch(image, g, patch)) {
          found = g;
          break;
        }
      }
      if (found == patch) groups.push_back(patch);
      lowest[static_cast<size_t>(patch)] = found;
    }
    begin = end;
  }
  return lowest;
}

}  // namespace texgen::synthesis::detail
