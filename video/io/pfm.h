#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "net/reference/host_tensor.h"

namespace bidacl::io {

// Portable float map: 1 channel ("Pf") or 3 ("PF"), rows stored bottom to top, the
// scale's sign giving the byte order. Returned and taken as (C, H, W).
// Values come back as stored: ±inf and NaN included (callers apply their rule, see
// README "Invalid values"). Throws naming the file when the header is malformed, its
// scale is 0 or not finite, or its size does not match the file's size.
ref::HostTensor readPfm(const std::string& path);
// The same from bytes in memory; errors name `path`.
ref::HostTensor parsePfm(const uint8_t* data, size_t size, const std::string& path);
void writePfm(const std::string& path, const ref::HostTensor& image);

}  // namespace bidacl::io
