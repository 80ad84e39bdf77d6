// The texture set compression options shared by solid, rd, synth and mesh.

#include "write_options.hpp"

namespace texgen::cli {

void add_write_options(CLI::App& command, core::TextureSetWriteOptions& options) {
  command
      .add_option("--png-compression", options.png_compression,
                  "PNG deflate level: 0 stores, 1-3 fast (ISA-L), 4-9 zlib (a few % smaller, "
                  "several times slower); lossless at every level")
      ->type_name("0..9")
      ->capture_default_str();
  command
      .add_option("--exr-compression", options.exr_compression,
                  "Displacement EXR compression: none, rle, zips, zip, piz (all lossless; float "
                  "noise shrinks 0-10% for 1-5x the write time)")
      ->type_name("NAME")
      ->capture_default_str();
}

}  // namespace texgen::cli
