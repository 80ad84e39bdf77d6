#pragma once
/// \file
/// Refusing work that cannot fit in memory before anything is allocated for it: inputs whose
/// declared size exceeds this machine's memory (a header that promises more than the machine
/// holds is either broken or hostile, and reading on would end in std::bad_alloc or the OOM
/// killer), and jobs whose estimated peak exceeds a user's limit (--max-memory). The
/// estimates are conservative; docs/reliability.md compares them with measured peaks.

#include <cstdint>
#include <string>

namespace texgen::core {

/// Bytes of physical memory on this machine (sysconf pages x page size); 0 when unknown.
std::uint64_t machine_memory_bytes();

/// `bytes` as a short human figure: "512 B", "3.2 MiB", "149.0 GiB".
std::string memory_text(long double bytes);

/// Throws core::Error(subject, "<what> would need <figure> of memory, but this machine has
/// <figure>") when `bytes` exceed machine_memory_bytes(); does nothing when that is unknown.
/// `what` says what was declared, e.g. "its header declares 100000x100000 pixels".
void require_memory(const std::string& subject, const std::string& what, long double bytes);

/// require_memory for an image header of width x height (x depth) pixels and `channels`
/// channels, decoded as 4-byte floats (how every reader here holds pixels). Non-positive
/// sizes need nothing: the reader refuses those itself.
void require_image_memory(const std::string& subject, int width, int height, int depth,
                          int channels);

/// "2G", "512M", "1.5GiB", "64k", "800000000": bytes, with K, M, G, T as powers of 1024 (an
/// optional "B" or "iB" after them). Throws core::Error naming the text and the valid form.
std::uint64_t parse_memory_size(const std::string& text);

/// Throws core::Error(job, "would need about <bytes>, over --max-memory <limit>; <hint>")
/// when `bytes` exceed `limit`; a limit of 0 is no limit.
void require_within_memory_limit(const std::string& job, long double bytes, std::uint64_t limit,
                                 const std::string& hint);

/// Peak bytes of baking a width x height tile into a texture set (float colour, height and
/// normal) and writing it (the encoded maps, written in parallel), plus a fixed allowance
/// for the program itself.
long double texture_set_peak_bytes(long double width, long double height);

/// Peak bytes of baking a width x height tile straight into its files band by band
/// (core::bake_tile_into) on `threads` workers: about 2 x threads + 2 bands in flight, each
/// max(8 rows, 65536 texels) of float maps, encoded rows and compressed bands (56 bytes a
/// texel), plus the fixed allowance. Grows with the width only.
long double streamed_texture_set_peak_bytes(long double width, long double height, int threads);

/// The fixed allowance in every estimate: the program, its libraries and thread stacks.
inline constexpr long double kProgramBaseBytes = 160.0L * 1024.0L * 1024.0L;

}  // namespace texgen::core
