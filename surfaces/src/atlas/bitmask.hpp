#pragma once
// A small 2D bit mask (row-major, 64-bit words) for chart footprints and the packer's map.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace texgen::surfaces::detail {

class BitMask {
 public:
  BitMask() = default;
  BitMask(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int words_per_row() const { return words_; }

  bool test(int x, int y) const { return (row(y)[x >> 6] >> (x & 63)) & 1u; }
  void set(int x, int y) { row(y)[x >> 6] |= std::uint64_t{1} << (x & 63); }
  /// Sets columns [begin, end) of row y (0 <= begin <= end <= width).
  void set_span(int y, int begin, int end);

  const std::uint64_t* row(int y) const {
    return bits_.data() + static_cast<std::size_t>(y) * words_;
  }
  std::uint64_t* row(int y) { return bits_.data() + static_cast<std::size_t>(y) * words_; }

  /// The 64 bits of row y starting at column x >= 0 (bits past the last word read as 0).
  std::uint64_t bits_at(int x, int y) const {
    const std::uint64_t* r = row(y);
    const int word = x >> 6;
    const int shift = x & 63;
    if (word >= words_) return 0;
    std::uint64_t bits = r[word] >> shift;
    if (shift != 0 && word + 1 < words_) bits |= r[word + 1] << (64 - shift);
    return bits;
  }

  /// ORs `other` into this mask with its (0, 0) at (x, y); parts outside are dropped.
  void add(const BitMask& other, int x, int y);

  /// This mask turned by `turn` quarter turns counter-clockwise: texel (c, r) goes to
  /// (H-1-r, c), (W-1-c, H-1-r) or (r, W-1-c) for turns 1, 2, 3.
  BitMask turned(int turn) const;

  /// Texel (c, r) goes to (r, c): an H x W mask (64 x 64 blocks at a time).
  BitMask transposed() const;
  /// Texel (c, r) goes to (W-1-c, r).
  BitMask mirrored_columns() const;
  /// Texel (c, r) goes to (c, H-1-r).
  BitMask mirrored_rows() const;

  /// This mask grown by `radius` texels in every direction (square neighbourhood); the
  /// result is (W + 2 radius) x (H + 2 radius) with this mask's (0, 0) at (radius, radius).
  BitMask dilated(int radius) const;

  /// Number of set bits in row y.
  int count_row(int y) const;

  /// The first column c >= from such that columns [c, c + length) of row y are clear and
  /// inside the mask; width() when there is none.
  int find_clear_run(int y, int from, int length) const;

  /// The first x' >= x whose bit in row y equals `value`, or a value >= width() when there is
  /// none (bits past the row read as clear).
  int next_bit(int x, int y, bool value) const {
    while (x < width_) {
      const std::uint64_t word = value ? bits_at(x, y) : ~bits_at(x, y);
      if (word != 0) return x + std::countr_zero(word);
      x += 64;
    }
    return x;
  }

  /// Calls f(begin, end) for every maximal run of set bits [begin, end) in row y.
  template <typename F>
  void for_each_set_run(int y, F&& f) const {
    for (int x = next_bit(0, y, true); x < width_; x = next_bit(x, y, true)) {
      const int begin = x;
      x = next_bit(x, y, false);
      f(begin, std::min(x, width_));
    }
  }

  /// Calls f(begin, end) for every maximal run of clear bits [begin, end) in row y.
  template <typename F>
  void for_each_clear_run(int y, F&& f) const {
    for (int x = next_bit(0, y, false); x < width_; x = next_bit(x, y, false)) {
      const int begin = x;
      x = next_bit(x, y, true);
      f(begin, std::min(x, width_));
    }
  }

 private:
  int width_ = 0;
  int height_ = 0;
  int words_ = 0;
  std::vector<std::uint64_t> bits_;
};

}  // namespace texgen::surfaces::detail
