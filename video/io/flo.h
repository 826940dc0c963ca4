#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "net/reference/host_tensor.h"

namespace bidacl::io {

// Middlebury optical flow (.flo): magic 202021.25, width, height, then (u, v) float
// pairs row by row. Returned and taken as (2, H, W), channel 0 = u (x).
// Throws naming the file when the magic is wrong or the header's size does not match the
// file's size (checked before allocating).
ref::HostTensor readFlo(const std::string& path);
// The same from bytes in memory; errors name `path`.
ref::HostTensor parseFlo(const uint8_t* data, size_t size, const std::string& path);
void writeFlo(const std::string& path, const ref::HostTensor& flow);

}  // namespace bidacl::io
