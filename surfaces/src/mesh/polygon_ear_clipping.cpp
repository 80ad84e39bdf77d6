#include "mesh/polygon_ear_clipping.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace texgen::surfaces::detail {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

// Inside or on the boundary of the counter-clockwise triangle abc.
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                 const glm::dvec2& c) {
  return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

// The bits of v spread to the even bits of a 64-bit word (half a z-order key).
std::uint64_t spread_bits(std::uint32_t v) {
  std::uint64_t x = v;
  x = (x | (x << 16)) & 0x0000FFFF0000FFFFull;
  x = (x | (x << 8)) & 0x00FF00FF00FF00FFull;
  x = (x | (x << 4)) & 0x0F0F0F0F0F0F0F0Full;
  x = (x | (x << 2)) & 0x3333333333333333ull;
  x = (x | (x << 1)) & 0x5555555555555555ull;
  return x;
}

constexpr std::uint64_t kEvenBits = 0x5555555555555555ull;  // x's bits in a key; y's are odd

// Whether key's x and y cells lie within those of the keys `first` and `last`.
bool in_key_box(std::uint64_t key, std::uint64_t first, std::uint64_t last) {
  for (const std::uint64_t axis : {kEvenBits, kEvenBits << 1}) {
    if ((key & axis) < (first & axis) || (key & axis) > (last & axis)) return false;
  }
  return true;
}

// The smallest key above `key` (which lies outside the box) whose cells lie within those of
// `first` and `last` (BIGMIN of Tropf and Herzog's range search); 0 when there is none, which
// never happens for a key below `last`.
std::uint64_t next_in_key_box(std::uint64_t key, std::uint64_t first, std::uint64_t last) {
  std::uint64_t best = 0;
  for (int bit = 63; bit >= 0; --bit) {
    const std::uint64_t at = std::uint64_t{1} << bit;
    // The bits of the same axis below this one.
    const std::uint64_t below = (at - 1) & (bit % 2 == 0 ? kEvenBits : kEvenBits << 1);
    const auto one_then_zeros = [&](std::uint64_t v) { return (v & ~below) | at; };
    const auto zero_then_ones = [&](std::uint64_t v) { return (v & ~at) | below; };
    const int case_bits = ((key & at) ? 4 : 0) | ((first & at) ? 2 : 0) | ((last & at) ? 1 : 0);
    switch (case_bits) {
      case 0b001:
        best = one_then_zeros(first);
        last = zero_then_ones(last);
        break;
      case 0b011:
        return first;
      case 0b100:
        return best;
      case 0b101:
        first = one_then_zeros(first);
        break;
      default:  // 000 and 111: go on; 010 and 110 cannot happen (first <= last)
        break;
    }
  }
  return best;
}

// Corners sorted by the z-order key of their position, quantised to 32 bits an axis over the
// bounding box. The key grows with each coordinate, so every point of a box has a key between
// those of the box's lowest and highest corners: a box query scans that range only.
// Entries are dropped lazily (the caller says which are gone) and compacted in bulk.
class ZOrderIndex {
 public:
  ZOrderIndex(std::span<const glm::dvec2> points, std::span<const std::uint32_t> indexed) {
    glm::dvec2 lo = points[0];
    glm::dvec2 hi = points[0];
    for (const glm::dvec2& p : points) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    lo_ = lo;
    for (int axis = 0; axis < 2; ++axis) {
      const double extent = hi[axis] - lo[axis];
      // An infinite or NaN extent maps everything to key 0: correct, only slower.
      scale_[axis] = extent > 0.0 && extent < kInfinity ? kMaxCell / extent : 0.0;
    }
    entries_.reserve(indexed.size());
    for (const std::uint32_t corner : indexed) entries_.push_back({key(points[corner]), corner});
    std::sort(entries_.begin(), entries_.end(),
              [](const Entry& a, const Entry& b) { return a.key < b.key; });
  }

  /// Calls `visit(corner)` for the indexed corners in the box [lo, hi] (and some just
  /// outside it, in the same quantisation cells) until it returns true; true if one did.
  /// Entries in the key range but outside the box are skipped by jumping to the next key
  /// inside it (BIGMIN, Tropf and Herzog 1981), so a query costs about the corners in the box
  /// and a logarithm, not the length of the key range.
  template <class Visit>
  bool any_in_box(const glm::dvec2& lo, const glm::dvec2& hi, Visit&& visit) const {
    const std::uint64_t first = key(lo);
    const std::uint64_t last = key(hi);
    const auto by_key = [](const Entry& e, std::uint64_t k) { return e.key < k; };
    auto it = std::lower_bound(entries_.begin(), entries_.end(), first, by_key);
    while (it != entries_.end() && it->key <= last) {
      if (in_key_box(it->key, first, last)) {
        if (visit(it->corner)) return true;
        ++it;
      } else {
        const std::uint64_t next = next_in_key_box(it->key, first, last);
        it = next > it->key ? std::lower_bound(it, entries_.end(), next, by_key) : it + 1;
      }
    }
    return false;
  }

  /// Notes that one more entry is gone; when half are, removes those `gone(corner)` says.
  template <class Gone>
  void drop_one(Gone&& gone) {
    if (++dropped_ * 2 <= entries_.size()) return;
    std::erase_if(entries_, [&](const Entry& e) { return gone(e.corner); });
    dropped_ = 0;
  }

 private:
  struct Entry {
    std::uint64_t key;
    std::uint32_t corner;
  };

  static constexpr double kMaxCell = 4294967295.0;
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  std::uint32_t cell(double value, int axis) const {
    const double q = (value - lo_[axis]) * scale_[axis];
    if (!(q > 0.0)) return 0;  // also NaN
    if (q >= kMaxCell) return 0xFFFFFFFFu;
    return static_cast<std::uint32_t>(q);
  }

  std::uint64_t key(const glm::dvec2& p) const {
    return spread_bits(cell(p.x, 0)) | (spread_bits(cell(p.y, 1)) << 1);
  }

  glm::dvec2 lo_{0.0};
  glm::dvec2 scale_{0.0};
  std::vector<Entry> entries_;
  std::size_t dropped_ = 0;
};

}  // namespace

std::vector<Triangle> clip_ears(std::span<const glm::dvec2> p) {
  const std::size_t n = p.size();
  std::vector<std::uint32_t> prev(n);
  std::vector<std::uint32_t> next(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    prev[i] = static_cast<std::uint32_t>((i + n - 1) % n);
    next[i] = static_cast<std::uint32_t>((i + 1) % n);
  }
  const auto convex = [&](std::uint32_t v) { return cross2(p[prev[v]], p[v], p[next[v]]) > 0.0; };

  // A corner that can block an ear: a reflex one, a spike (its sides fold back onto each
  // other) or a repeated point. In a simple polygon any corner inside an ear's triangle comes
  // with such a one inside it, except a straight-through corner on the ear's new diagonal,
  // which lies on a side running along that diagonal from one of its ends: that is checked
  // at the ends. Clipping only ever makes corners more convex, so a corner that stops
  // blocking never blocks again.
  const auto blocks = [&](std::uint32_t v) {
    const glm::dvec2 in = p[v] - p[prev[v]];
    const glm::dvec2 out = p[next[v]] - p[v];
    const double turn = in.x * out.y - in.y * out.x;
    return turn < 0.0 || (!(turn > 0.0) && !(glm::dot(in, out) > 0.0));  // NaN blocks
  };
  std::vector<char> blocker(n);
  std::vector<std::uint32_t> blockers;
  for (std::uint32_t v = 0; v < n; ++v) {
    blocker[v] = blocks(v);
    if (blocker[v]) blockers.push_back(v);
  }
  ZOrderIndex index(p, blockers);
  const auto gone = [&](std::uint32_t v) { return !blocker[v]; };
  const auto refresh = [&](std::uint32_t v) {
    if (blocker[v] && !blocks(v)) {
      blocker[v] = 0;
      index.drop_one(gone);
    }
  };
  // Whether the side from `end` to `side` runs along the diagonal from `end` to `other`.
  const auto along = [&](std::uint32_t end, std::uint32_t side, std::uint32_t other) {
    return cross2(p[end], p[other], p[side]) == 0.0 &&
           glm::dot(p[other] - p[end], p[side] - p[end]) > 0.0;
  };

  const auto is_ear = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (!convex(b) || along(a, prev[a], c) || along(c, next[c], a)) return false;
    const glm::dvec2 &pa = p[a], &pb = p[b], &pc = p[c];
    const glm::dvec2 lo = glm::min(pa, glm::min(pb, pc));
    const glm::dvec2 hi = glm::max(pa, glm::max(pb, pc));
    return !index.any_in_box(lo, hi, [&](std::uint32_t other) {
      if (!blocker[other] || other == a || other == b || other == c) return false;
      const glm::dvec2& q = p[other];
      if (q == pa || q == pb || q == pc) return false;
      return in_triangle(q, pa, pb, pc);
    });
  };

  std::vector<Triangle> out;
  out.reserve(n - 2);
  std::uint32_t ear = 1;
  std::uint32_t stop = ear;  // a whole lap back here without an ear: no ear is left
  for (std::size_t left = n; left > 3;) {
    const std::uint32_t a = prev[ear];
    const std::uint32_t c = next[ear];
    if (is_ear(a, ear, c)) {
      out.push_back({a, ear, c});
      next[a] = c;
      prev[c] = a;
      --left;
      refresh(a);
      refresh(c);
      ear = stop = c;
      continue;
    }
    ear = c;
    if (ear == stop) {
      // Self-intersecting or degenerate rest: fan it so every corner is still covered.
      for (std::uint32_t v = next[ear]; next[v] != ear; v = next[v])
        out.push_back({ear, v, next[v]});
      return out;
    }
  }
  out.push_back({prev[ear], ear, next[ear]});
  return out;
}

}  // namespace texgen::surfaces::detail
