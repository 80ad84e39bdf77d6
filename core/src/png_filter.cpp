// PNG row filters written as plain loops over bytes that the compiler vectorises.

#include "png_filter.hpp"

#include <cstdlib>
#include <cstring>

#include "texgen/core/error.hpp"

namespace texgen::core::detail {

namespace {

void filter_sub(const std::uint8_t* row, std::size_t bytes, std::size_t bpp, std::uint8_t* out) {
  std::memcpy(out, row, bpp < bytes ? bpp : bytes);
  for (std::size_t i = bpp; i < bytes; ++i) {
    out[i] = static_cast<std::uint8_t>(row[i] - row[i - bpp]);
  }
}

void filter_up(const std::uint8_t* row, const std::uint8_t* previous, std::size_t bytes,
               std::uint8_t* out) {
  for (std::size_t i = 0; i < bytes; ++i) {
    out[i] = static_cast<std::uint8_t>(row[i] - previous[i]);
  }
}

void filter_paeth(const std::uint8_t* row, const std::uint8_t* previous, std::size_t bytes,
                  std::size_t bpp, std::uint8_t* out) {
  const std::size_t head = bpp < bytes ? bpp : bytes;
  for (std::size_t i = 0; i < head; ++i) {  // a = c = 0: the predictor is b
    out[i] = static_cast<std::uint8_t>(row[i] - previous[i]);
  }
  for (std::size_t i = bpp; i < bytes; ++i) {
    const int a = row[i - bpp];
    const int b = previous[i];
    const int c = previous[i - bpp];
    const int pa = std::abs(b - c);
    const int pb = std::abs(a - c);
    const int pc = std::abs(a + b - 2 * c);
    // The spec's order of ties (a, then b, then c), written without branches.
    const int b_or_c = pb <= pc ? b : c;
    const int predictor = ((pa <= pb) & (pa <= pc)) ? a : b_or_c;
    out[i] = static_cast<std::uint8_t>(row[i] - predictor);
  }
}

void filter_average(const std::uint8_t* row, const std::uint8_t* previous, std::size_t bytes,
                    std::size_t bpp, std::uint8_t* out) {
  for (std::size_t i = 0; i < bytes; ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0;
    out[i] = static_cast<std::uint8_t>(row[i] - ((a + previous[i]) >> 1));
  }
}

}  // namespace

void filter_png_row(PngFilter filter, const std::uint8_t* row, const std::uint8_t* previous,
                    std::size_t bytes, std::size_t bpp, std::uint8_t* out) {
  if (previous == nullptr && filter != PngFilter::none && filter != PngFilter::sub) {
    throw Error("PNG row filter", "needs the row above");
  }
  out[0] = static_cast<std::uint8_t>(filter);
  std::uint8_t* data = out + 1;
  switch (filter) {
    case PngFilter::none:
      std::memcpy(data, row, bytes);
      break;
    case PngFilter::sub:
      filter_sub(row, bytes, bpp, data);
      break;
    case PngFilter::up:
      filter_up(row, previous, bytes, data);
      break;
    case PngFilter::average:
      filter_average(row, previous, bytes, bpp, data);
      break;
    case PngFilter::paeth:
      filter_paeth(row, previous, bytes, bpp, data);
      break;
  }
}

}  // namespace texgen::core::detail
