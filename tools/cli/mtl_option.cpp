#include "mtl_option.hpp"

namespace texgen::cli {

void add_mtl_option(CLI::App& command, std::string& flavour) {
  command
      .add_option("--mtl", flavour,
                  "OBJ only: which MTL keys name the maps. blender: map_Bump -bm 1 = the normal "
                  "map, where Blender's OBJ importers look (they ignore norm and disp); spec: "
                  "the MTL spec, map_Bump -bm = the height map, norm = normal, disp = "
                  "displacement, as three.js' MTLLoader and Assimp-based readers expect")
      ->type_name("FLAVOUR")
      ->capture_default_str();
}

}  // namespace texgen::cli
