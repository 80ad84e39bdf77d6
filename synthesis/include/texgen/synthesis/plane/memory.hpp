#pragma once
/// \file
/// Peak memory of synthesising in the plane and writing the set, estimated before anything
/// big is allocated (for --max-memory); docs/reliability.md compares it with measured peaks.

namespace texgen::synthesis {

/// Conservative peak bytes of synthesize_plane() at `size`² (coordinate maps of every
/// level, search and vote buffers, the quality measures), transfer_maps() and baking and
/// writing the `size`² set, for an exemplar of `exemplar_texels`; program included.
long double plane_run_peak_bytes(int size, long double exemplar_texels);

}  // namespace texgen::synthesis
