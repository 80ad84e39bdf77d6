#include "io/gltf_nesting.hpp"

#include <algorithm>
#include <string>

#include "io/gltf_uris.hpp"
#include "io/import_text.hpp"

namespace texgen::surfaces::detail {

std::size_t json_nesting_depth(std::string_view text) {
  std::size_t depth = 0;
  std::size_t deepest = 0;
  bool in_string = false;
  bool escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

void check_gltf_nesting(const std::filesystem::path& path, std::string_view bytes, bool binary) {
  const std::size_t depth = json_nesting_depth(gltf_json_text(bytes, binary));
  if (depth > kMaxGltfNesting) {
    fail(path, "the JSON nests " + std::to_string(depth) + " levels deep; at most " +
                   std::to_string(kMaxGltfNesting) + " are read");
  }
}

}  // namespace texgen::surfaces::detail
