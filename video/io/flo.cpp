#include "video/io/flo.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "net/checkpoint/bytes.h"
#include "video/io/atomic_file.h"

namespace bidacl::io {

namespace {
constexpr float kMagic = 202021.25f;
}

ref::HostTensor readFlo(const std::string& path) {
  const checkpoint::Bytes bytes = checkpoint::readFile(path);
  return parseFlo(bytes.data, bytes.size, path);
}

ref::HostTensor parseFlo(const uint8_t* data, size_t size, const std::string& path) {
  float magic = 0;
  int32_t wh[2] = {0, 0};
  if (size >= 4) std::memcpy(&magic, data, 4);
  if (size < 12 || magic != kMagic) throw std::runtime_error(path + ": not a Middlebury .flo file (bad magic)");
  std::memcpy(wh, data + 4, 8);
  const int32_t w = wh[0], h = wh[1];
  if (w <= 0 || h <= 0)
    throw std::runtime_error(path + ": .flo size " + std::to_string(w) + "x" + std::to_string(h) + " is invalid");
  // Checked against the file before anything is allocated: a header may claim any size.
  const uint64_t n = static_cast<uint64_t>(w) * static_cast<uint64_t>(h), bytes = 8 * n, available = size - 12;
  if (bytes != available)
    throw std::runtime_error(path + ": the .flo header says " + std::to_string(w) + "x" + std::to_string(h) + " (" +
                             std::to_string(bytes) + " bytes of data), the file holds " + std::to_string(available) +
                             " bytes after the header");
  std::vector<float> raw(2 * n);
  std::memcpy(raw.data(), data + 12, bytes);
  ref::HostTensor out({2, h, w});
  for (size_t i = 0; i < n; ++i) {
    out.data[i] = raw[2 * i];
    out.data[n + i] = raw[2 * i + 1];
  }
  return out;
}

void writeFlo(const std::string& path, const ref::HostTensor& flow) {
  if (flow.shape.size() != 3 || flow.shape[0] != 2)
    throw std::invalid_argument(path + ": .flo holds (2, H, W) flows, got " + ocl::shapeString(flow.shape));
  const int32_t wh[2] = {static_cast<int32_t>(flow.shape[2]), static_cast<int32_t>(flow.shape[1])};
  const size_t n = static_cast<size_t>(wh[0]) * wh[1];
  std::vector<float> raw(2 * n);
  for (size_t i = 0; i < n; ++i) {
    raw[2 * i] = flow.data[i];
    raw[2 * i + 1] = flow.data[n + i];
  }
  AtomicFile out(path);
  out.stream().write(reinterpret_cast<const char*>(&kMagic), 4);
  out.stream().write(reinterpret_cast<const char*>(wh), 8);
  out.stream().write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size() * 4));
  out.commit();
}

}  // namespace bidacl::io
