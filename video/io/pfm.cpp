#include "video/io/pfm.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "net/checkpoint/bytes.h"
#include "video/io/atomic_file.h"

namespace bidacl::io {
namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": not a valid PFM file: " + what);
}

// The header's whitespace-separated fields, read from the bytes with bounds checks.
class HeaderReader {
 public:
  HeaderReader(const uint8_t* data, size_t size, const std::string& path) : data_(data), size_(size), path_(path) {}
  std::string token() {
    while (pos_ < size_ && std::isspace(data_[pos_])) ++pos_;
    std::string t;
    while (pos_ < size_ && !std::isspace(data_[pos_]) && t.size() < 32) t += static_cast<char>(data_[pos_++]);
    if (t.empty()) bad(path_, "header ends early");
    return t;
  }
  // Past the single whitespace byte that ends the header.
  size_t dataStart() {
    if (pos_ >= size_ || !std::isspace(data_[pos_])) bad(path_, "header ends early");
    return pos_ + 1;
  }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
  const std::string& path_;
};

long dimension(const std::string& t, const std::string& path) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (*end != 0 || errno != 0 || v <= 0) bad(path, "width or height '" + t + "' is not a positive integer");
  return v;
}

bool hostIsLittleEndian() {
  const uint16_t one = 1;
  uint8_t b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

}  // namespace

ref::HostTensor readPfm(const std::string& path) {
  const checkpoint::Bytes bytes = checkpoint::readFile(path);
  return parsePfm(bytes.data, bytes.size, path);
}

ref::HostTensor parsePfm(const uint8_t* data, size_t size, const std::string& path) {
  HeaderReader header(data, size, path);
  const std::string magic = header.token();
  if (magic != "Pf" && magic != "PF") bad(path, "magic '" + magic.substr(0, 8) + "' is neither Pf nor PF");
  const int c = magic == "PF" ? 3 : 1;
  const long w = dimension(header.token(), path), h = dimension(header.token(), path);
  const std::string scaleText = header.token();
  char* end = nullptr;
  const double scale = std::strtod(scaleText.c_str(), &end);
  if (*end != 0) bad(path, "scale '" + scaleText + "' is not a number");
  // The scale's sign is the byte order: 0, NaN or ±inf leaves it undefined.
  if (scale == 0 || !std::isfinite(scale)) bad(path, "scale '" + scaleText + "' is not a finite non-zero number");
  const size_t first = header.dataStart();
  // Checked against the file before anything is allocated: a header may claim any size.
  const size_t available = size - first;
  uint64_t pixels = 0, bytes = 0;
  const bool overflows = checkpoint::mulOverflows(w, h, pixels) || checkpoint::mulOverflows(pixels, 4 * c, bytes);
  if (overflows || bytes != available)
    bad(path, "the header says " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(c) + " (" +
                  (overflows ? std::string("more than 2^64") : std::to_string(bytes)) + " bytes of data), the file holds " +
                  std::to_string(available) + " bytes after the header");
  const size_t n = static_cast<size_t>(pixels) * c;
  std::vector<float> raw(n);
  std::memcpy(raw.data(), data + first, n * sizeof(float));
  const bool fileLittle = scale < 0;
  if (fileLittle != hostIsLittleEndian())
    for (auto& v : raw) {
      uint32_t u;
      std::memcpy(&u, &v, 4);
      u = __builtin_bswap32(u);
      std::memcpy(&v, &u, 4);
    }
  ref::HostTensor out({c, h, w});
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x)
      for (int ch = 0; ch < c; ++ch)
        out.data[(static_cast<size_t>(ch) * h + y) * w + x] = raw[((static_cast<size_t>(h - 1 - y) * w) + x) * c + ch];
  return out;
}

void writePfm(const std::string& path, const ref::HostTensor& image) {
  if (image.shape.size() != 3 || (image.shape[0] != 1 && image.shape[0] != 3))
    throw std::invalid_argument(path + ": PFM holds (1 or 3, H, W) images, got " + ocl::shapeString(image.shape));
  const int64_t c = image.shape[0], h = image.shape[1], w = image.shape[2];
  std::ostringstream header;
  header << (c == 3 ? "PF" : "Pf") << "\n" << w << " " << h << "\n" << (hostIsLittleEndian() ? "-1" : "1") << "\n";
  std::vector<float> raw(static_cast<size_t>(image.count()));
  for (int64_t y = 0; y < h; ++y)
    for (int64_t x = 0; x < w; ++x)
      for (int64_t ch = 0; ch < c; ++ch)
        raw[((static_cast<size_t>(h - 1 - y) * w) + x) * c + ch] = image.data[(static_cast<size_t>(ch) * h + y) * w + x];
  AtomicFile out(path);
  out.stream() << header.str();
  out.stream().write(reinterpret_cast<const char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(float)));
  out.commit();
}

}  // namespace bidacl::io
