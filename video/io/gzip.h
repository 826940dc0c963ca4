#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace bidacl::io {

// The decompressed content of a gzip file (e.g. Dynamic Replica's .jgz annotations;
// concatenated gzip members are joined). Throws std::runtime_error naming the file when
// it is missing, not gzip, truncated or corrupt.
std::string readGzip(const std::string& path);
// The same from bytes in memory; errors name `path`.
std::string inflateGzip(const uint8_t* data, size_t size, const std::string& path);

}  // namespace bidacl::io
