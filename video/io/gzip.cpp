#include "video/io/gzip.h"

#include <zlib.h>

#include <stdexcept>
#include <string>

#include "net/checkpoint/bytes.h"

namespace bidacl::io {

std::string readGzip(const std::string& path) {
  const checkpoint::Bytes in = checkpoint::readFile(path);
  return inflateGzip(in.data, in.size, path);
}

std::string inflateGzip(const uint8_t* data, size_t size, const std::string& path) {
  if (size < 2 || data[0] != 0x1f || data[1] != 0x8b) throw std::runtime_error(path + ": not a gzip file");
  if (size > 0xFFFFFFFFu) throw std::runtime_error(path + ": larger than 4 GB, not an annotation file");
  z_stream zs{};
  // 16 + MAX_WBITS: expect the gzip wrapper (header and CRC trailer), not a raw stream.
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw std::runtime_error(path + ": zlib initialisation failed");
  zs.next_in = const_cast<Bytef*>(data);
  zs.avail_in = static_cast<uInt>(size);
  std::string out;
  char buffer[1 << 16];
  int rc = Z_OK;
  for (;;) {
    zs.next_out = reinterpret_cast<Bytef*>(buffer);
    zs.avail_out = sizeof buffer;
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      inflateReset(&zs);  // another gzip member follows
      continue;
    }
    if (rc != Z_OK) break;
    if (zs.avail_in == 0 && zs.avail_out != 0) {
      rc = Z_BUF_ERROR;
      break;
    }
  }
  inflateEnd(&zs);
  if (rc == Z_BUF_ERROR) throw std::runtime_error(path + ": truncated gzip data");
  if (rc != Z_STREAM_END) throw std::runtime_error(path + ": corrupt gzip data");
  return out;
}

}  // namespace bidacl::io
