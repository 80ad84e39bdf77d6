#pragma once
/// \file
/// Refusing inputs whose declared size cannot fit in this machine's memory, before anything
/// is allocated for them: a header that promises more than the machine holds is either
/// broken or hostile, and reading on would end in std::bad_alloc or the OOM killer.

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

}  // namespace texgen::core
