#pragma once
// PNG row filters (PNG spec section 9) on encoded rows: each output row is the filter-type
// byte followed by the filtered bytes.

#include <cstddef>
#include <cstdint>

namespace texgen::core::detail {

/// PNG filter types; every reader undoes each.
enum class PngFilter : std::uint8_t { none = 0, sub = 1, up = 2, average = 3, paeth = 4 };

/// Writes filter byte + filtered `row` (`bytes` bytes, `bpp` bytes a pixel, 1..8) to `out`
/// (`bytes` + 1 bytes). `previous` is the row above, or nullptr for none (only sub and none
/// are allowed without it).
void filter_png_row(PngFilter filter, const std::uint8_t* row, const std::uint8_t* previous,
                    std::size_t bytes, std::size_t bpp, std::uint8_t* out);

}  // namespace texgen::core::detail
