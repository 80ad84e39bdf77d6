// `--region x,y,w,h` parsing and checking.

#include "region_option.hpp"

#include <charconv>
#include <cstdint>
#include <vector>

#include "texgen/core/error.hpp"

namespace texgen::cli {

namespace {

core::Error bad_region(const std::string& text) {
  return core::Error("--region " + text,
                     "expected x,y,width,height: four integers in pixels, origin top-left, "
                     "e.g. --region 0,0,512,512");
}

std::string region_text(const core::PixelRegion& r) {
  return std::to_string(r.x) + "," + std::to_string(r.y) + "," + std::to_string(r.width) + "," +
         std::to_string(r.height);
}

}  // namespace

core::PixelRegion parse_region(const std::string& text) {
  std::vector<int> values;
  const char* cursor = text.data();
  const char* const end = text.data() + text.size();
  while (true) {
    int value = 0;
    const auto [next, error] = std::from_chars(cursor, end, value);
    if (error != std::errc() || next == cursor) {
      throw bad_region(text);
    }
    values.push_back(value);
    cursor = next;
    if (cursor == end) {
      break;
    }
    if (*cursor != ',' || values.size() == 4) {
      throw bad_region(text);
    }
    ++cursor;
  }
  if (values.size() != 4) {
    throw bad_region(text);
  }
  return core::PixelRegion{values[0], values[1], values[2], values[3]};
}

void check_region_inside(const core::PixelRegion& region, int size) {
  const std::int64_t limit = size;
  if (region.x < 0 || region.y < 0 || region.width < 1 || region.height < 1 ||
      region.x + static_cast<std::int64_t>(region.width) > limit ||
      region.y + static_cast<std::int64_t>(region.height) > limit) {
    throw core::Error("--region " + region_text(region),
                      "must lie inside the " + std::to_string(size) + "x" + std::to_string(size) +
                          " image: x, y >= 0, width, height >= 1, x + width <= " +
                          std::to_string(size) + " and y + height <= " + std::to_string(size));
  }
}

}  // namespace texgen::cli
