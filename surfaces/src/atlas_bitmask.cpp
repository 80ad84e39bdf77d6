#include "atlas_bitmask.hpp"

#include <algorithm>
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

BitMask BitMask::turned(int turn) const {
  if (turn == 0) return *this;
  const bool swap = turn == 1 || turn == 3;
  BitMask out(swap ? height_ : width_, swap ? width_ : height_);
  for (int r = 0; r < height_; ++r) {
    const std::uint64_t* bits = row(r);
    for (int k = 0; k < words_; ++k) {
      for (std::uint64_t word = bits[k]; word != 0; word &= word - 1) {
        const int c = 64 * k + std::countr_zero(word);
        if (turn == 1) {
          out.set(height_ - 1 - r, c);
        } else if (turn == 2) {
          out.set(width_ - 1 - c, height_ - 1 - r);
        } else {
          out.set(r, width_ - 1 - c);
        }
      }
    }
  }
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
