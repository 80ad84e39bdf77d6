#include "atlas/bitmask.hpp"

#include <algorithm>
#include <array>
#include <bit>

namespace texgen::surfaces::detail {

BitMask::BitMask(int width, int height)
    : width_(width),
      height_(height),
      words_((width + 63) / 64),
      bits_(static_cast<std::size_t>(words_) * static_cast<std::size_t>(height), 0) {}

void BitMask::add(const BitMask& other, int x, int y) {
  for (int r = 0; r < other.height_; ++r) {
    const int ty = y + r;
    if (ty < 0 || ty >= height_) continue;
    std::uint64_t* dst = row(ty);
    const std::uint64_t* src = other.row(r);
    for (int k = 0; k < other.words_; ++k) {
      std::uint64_t bits = src[k];
      int tx = x + 64 * k;  // column of src bit 0
      if (bits == 0) continue;
      if (tx < 0) {  // drop the columns left of the mask
        if (tx <= -64) continue;
        bits >>= -tx;
        tx = 0;
      }
      const int word = tx >> 6;
      const int shift = tx & 63;
      if (word < words_) dst[word] |= bits << shift;
      if (shift != 0 && word + 1 < words_) dst[word + 1] |= bits >> (64 - shift);
    }
  }
}

namespace {

// Bit i goes to bit 63 - i.
std::uint64_t reversed_bits(std::uint64_t x) {
  x = ((x >> 1) & 0x5555555555555555ull) | ((x & 0x5555555555555555ull) << 1);
  x = ((x >> 2) & 0x3333333333333333ull) | ((x & 0x3333333333333333ull) << 2);
  x = ((x >> 4) & 0x0F0F0F0F0F0F0F0Full) | ((x & 0x0F0F0F0F0F0F0F0Full) << 4);
  return __builtin_bswap64(x);
}

// Transposes the 64 x 64 bit block a (bit c of a[r] is element (r, c)) in place.
void transpose_block(std::array<std::uint64_t, 64>& a) {
  std::uint64_t m = 0x00000000FFFFFFFFull;
  for (int j = 32; j != 0; j >>= 1, m ^= m << j) {
    for (int k = 0; k < 64; k = ((k | j) + 1) & ~j) {
      const auto lo = static_cast<std::size_t>(k);
      const auto hi = static_cast<std::size_t>(k | j);
      const std::uint64_t t = ((a[lo] >> j) ^ a[hi]) & m;
      a[lo] ^= t << j;
      a[hi] ^= t;
    }
  }
}

}  // namespace

void BitMask::set_span(int y, int begin, int end) {
  if (begin >= end) return;
  std::uint64_t* r = row(y);
  const int first = begin >> 6;
  const int last = (end - 1) >> 6;
  const std::uint64_t low = ~std::uint64_t{0} << (begin & 63);
  const std::uint64_t high = ~std::uint64_t{0} >> (63 - ((end - 1) & 63));
  if (first == last) {
    r[first] |= low & high;
    return;
  }
  r[first] |= low;
  for (int k = first + 1; k < last; ++k) r[k] = ~std::uint64_t{0};
  r[last] |= high;
}

int BitMask::find_clear_run(int y, int from, int length) const {
  int x = std::max(from, 0);
  while (x < width_) {
    const int ones = std::countr_one(bits_at(x, y));  // skip set bits
    x += ones;
    if (ones == 64) continue;
    if (x >= width_) break;
    const int begin = x;
    while (x < width_ && x - begin < length) {  // to the next set bit, or far enough
      const std::uint64_t set = bits_at(x, y);
      if (set == 0) {
        x += 64;
        continue;
      }
      x += std::countr_zero(set);
      break;
    }
    if (std::min(x, width_) - begin >= length) return begin;
  }
  return width_;
}

BitMask BitMask::turned(int turn) const {
  switch (turn) {
    case 1:
      return transposed().mirrored_columns();
    case 2:
      return mirrored_columns().mirrored_rows();
    case 3:
      return transposed().mirrored_rows();
    default:
      return *this;
  }
}

BitMask BitMask::transposed() const {
  BitMask out(height_, width_);
  std::array<std::uint64_t, 64> block{};
  for (int by = 0; by < height_; by += 64) {
    const int rows = std::min(64, height_ - by);
    for (int bx = 0; bx < words_; ++bx) {
      for (int i = 0; i < 64; ++i)
        block[static_cast<std::size_t>(i)] = i < rows ? row(by + i)[bx] : 0;
      transpose_block(block);
      const int columns = std::min(64, width_ - 64 * bx);
      for (int i = 0; i < columns; ++i) {
        out.row(64 * bx + i)[by >> 6] = block[static_cast<std::size_t>(i)];
      }
    }
  }
  return out;
}

BitMask BitMask::mirrored_columns() const {
  BitMask out(width_, height_);
  const int shift = 64 * words_ - width_;  // reversed rows start `shift` bits too far left
  for (int y = 0; y < height_; ++y) {
    const std::uint64_t* src = row(y);
    std::uint64_t* dst = out.row(y);
    for (int k = 0; k < words_; ++k) {
      const std::uint64_t here = reversed_bits(src[words_ - 1 - k]);
      if (shift == 0) {
        dst[k] = here;
        continue;
      }
      const std::uint64_t next = k + 1 < words_ ? reversed_bits(src[words_ - 2 - k]) : 0;
      dst[k] = (here >> shift) | (next << (64 - shift));
    }
  }
  return out;
}

BitMask BitMask::mirrored_rows() const {
  BitMask out(width_, height_);
  for (int y = 0; y < height_; ++y) std::copy(row(y), row(y) + words_, out.row(height_ - 1 - y));
  return out;
}

BitMask BitMask::dilated(int radius) const {
  BitMask wide(width_ + 2 * radius, height_);
  wide.add(*this, radius, 0);
  // Horizontal: OR of the row shifted by -radius..radius, one bit at a time.
  std::vector<std::uint64_t> grown(static_cast<std::size_t>(wide.words_));
  for (int r = 0; r < wide.height_; ++r) {
    std::uint64_t* bits = wide.row(r);
    for (int step = 0; step < radius; ++step) {
      for (int k = 0; k < wide.words_; ++k) {
        const std::uint64_t left = (bits[k] << 1) | (k > 0 ? bits[k - 1] >> 63 : 0);
        const std::uint64_t right = (bits[k] >> 1) | (k + 1 < wide.words_ ? bits[k + 1] << 63 : 0);
        grown[static_cast<std::size_t>(k)] = bits[k] | left | right;
      }
      std::copy(grown.begin(), grown.end(), bits);
    }
  }
  BitMask out(wide.width_, height_ + 2 * radius);
  for (int r = 0; r < out.height_; ++r) {
    std::uint64_t* dst = out.row(r);
    for (int s = std::max(0, r - 2 * radius); s <= std::min(height_ - 1, r); ++s) {
      const std::uint64_t* src = wide.row(s);
      for (int k = 0; k < out.words_; ++k) dst[k] |= src[k];
    }
  }
  return out;
}

int BitMask::count_row(int y) const {
  int count = 0;
  const std::uint64_t* r = row(y);
  for (int k = 0; k < words_; ++k) count += std::popcount(r[k]);
  return count;
}

}  // namespace texgen::surfaces::detail
