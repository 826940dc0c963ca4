#include "video/io/image.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "net/checkpoint/bytes.h"
#include "video/io/atomic_file.h"

namespace bidacl::io {

namespace {

uint32_t bigEndian32(const uint8_t* p) {
  return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3]);
}

// PNG: the 8-byte signature, then the IHDR chunk (length, "IHDR", width, height, bit
// depth, colour type).
bool isPng(const uint8_t* data, size_t size) {
  static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return size >= 8 && std::memcmp(data, kSignature, 8) == 0;
}

void checkPngHeader(const uint8_t* data, size_t size, const std::string& path) {
  if (!isPng(data, size)) return;
  if (size < 26 || std::memcmp(data + 12, "IHDR", 4) != 0) throw std::runtime_error(path + ": a PNG without its IHDR header");
  const uint64_t w = bigEndian32(data + 16), h = bigEndian32(data + 20);
  const int depth = data[24], colour = data[25];
  const int channels = colour == 0 ? 1 : colour == 2 ? 3 : colour == 3 ? 1 : colour == 4 ? 2 : colour == 6 ? 4 : 0;
  if (w == 0 || h == 0 || channels == 0 || (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16))
    throw std::runtime_error(path + ": a PNG header with size " + std::to_string(w) + "x" + std::to_string(h) +
                             ", bit depth " + std::to_string(depth) + ", colour type " + std::to_string(colour));
  // Raw rows: one filter byte each, then the packed samples.
  const uint64_t raw = h * (1 + (w * channels * depth + 7) / 8);
  constexpr uint64_t kDeflateMaxRatio = 1032;
  if (raw / kDeflateMaxRatio > size)
    throw std::runtime_error(path + ": the PNG header says " + std::to_string(w) + "x" + std::to_string(h) + " (" +
                             std::to_string(raw) + " bytes once inflated), more than the file's " + std::to_string(size) +
                             " bytes can hold");
}

}  // namespace

cv::Mat decodeImage(const uint8_t* data, size_t size, const std::string& path) {
  checkPngHeader(data, size, path);
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, static_cast<int>(std::min<size_t>(size, INT32_MAX)), CV_8UC1, const_cast<uint8_t*>(data)),
                     cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": not a readable image (" + e.what() + ")");
  }
  if (m.empty()) throw std::runtime_error(path + ": not a readable image");
  return m;
}

namespace {
checkpoint::Bytes readImageBytes(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such file");
  checkpoint::Bytes bytes = checkpoint::readFile(path);
  if (bytes.size > INT32_MAX) throw std::runtime_error(path + ": larger than 2 GB, not an image bidacl reads");
  return bytes;
}
}  // namespace

cv::Mat readImage(const std::string& path) {
  const checkpoint::Bytes bytes = readImageBytes(path);
  return decodeImage(bytes.data, bytes.size, path);
}

ref::HostTensor readRgb(const std::string& path) {
  cv::Mat m = readImage(path);
  double scale = 1.0;
  if (m.depth() == CV_16U) scale = 255.0 / 65535.0;
  else if (m.depth() != CV_8U) throw std::runtime_error(path + ": unsupported pixel depth (8- or 16-bit images only)");
  cv::Mat rgb;
  switch (m.channels()) {
    case 1: cv::cvtColor(m, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(m, rgb, cv::COLOR_BGRA2RGB); break;
    default: throw std::runtime_error(path + ": " + std::to_string(m.channels()) + "-channel images are not supported");
  }
  rgb.convertTo(rgb, CV_32FC3, scale);
  const int h = rgb.rows, w = rgb.cols;
  ref::HostTensor out({3, h, w});
  for (int y = 0; y < h; ++y) {
    const float* row = rgb.ptr<float>(y);
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) out.data[(static_cast<size_t>(c) * h + y) * w + x] = row[3 * x + c];
  }
  return out;
}

void writeEncoded(const std::string& path, const cv::Mat& m) {
  std::vector<uchar> bytes;
  const std::string ext = std::filesystem::path(path).extension().string();
  bool ok = false;
  try {
    ok = cv::imencode(ext, m, bytes);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot encode as '" + ext + "': " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot encode as '" + ext + "'");
  AtomicFile out(path);
  out.stream().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

void writeImage8(const std::string& path, const ref::HostTensor& image) {
  if (image.shape.size() != 3 || (image.shape[0] != 1 && image.shape[0] != 3))
    throw std::invalid_argument(path + ": images are (1 or 3, H, W), got " + ocl::shapeString(image.shape));
  const int c = static_cast<int>(image.shape[0]), h = static_cast<int>(image.shape[1]), w = static_cast<int>(image.shape[2]);
  cv::Mat m(h, w, c == 3 ? CV_8UC3 : CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int ch = 0; ch < c; ++ch) {
        const float v = image.data[(static_cast<size_t>(ch) * h + y) * w + x];
        // OpenCV stores BGR: channel ch of RGB goes to 2 − ch.
        m.ptr<uchar>(y)[x * c + (c == 3 ? 2 - ch : 0)] = cv::saturate_cast<uchar>(std::lround(v));
      }
  writeEncoded(path, m);
}

namespace {
ref::HostTensor disparityFromPng16(const cv::Mat& m, const std::string& path) {
  if (m.depth() != CV_16U || m.channels() != 1)
    throw std::runtime_error(path + ": a disparity PNG must be 16-bit single-channel (KITTI: disparity·256)");
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) out.data[static_cast<size_t>(y) * m.cols + x] = m.at<uint16_t>(y, x) / 256.f;
  return out;
}
}  // namespace

ref::HostTensor readDisparityPng16(const std::string& path) {
  const checkpoint::Bytes bytes = readImageBytes(path);
  return decodeDisparityPng16(bytes.data, bytes.size, path);
}

ref::HostTensor decodeDisparityPng16(const uint8_t* data, size_t size, const std::string& path) {
  if (!isPng(data, size)) throw std::runtime_error(path + ": not a PNG file (a disparity PNG is KITTI's 16-bit PNG)");
  return disparityFromPng16(decodeImage(data, size, path), path);
}

void writeDisparityPng16(const std::string& path, const ref::HostTensor& disparity) {
  if (disparity.shape.size() != 3 || disparity.shape[0] != 1)
    throw std::invalid_argument(path + ": a disparity map is (1, H, W), got " + ocl::shapeString(disparity.shape));
  const int h = static_cast<int>(disparity.shape[1]), w = static_cast<int>(disparity.shape[2]);
  cv::Mat m(h, w, CV_16UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float d = disparity.data[static_cast<size_t>(y) * w + x];
      // Non-finite or non-positive disparities are invalid (0); the top clamps at 255.99.
      m.at<uint16_t>(y, x) = std::isfinite(d) && d > 0 ? cv::saturate_cast<uint16_t>(std::lround(d * 256.0)) : 0;
    }
  writeEncoded(path, m);
}

}  // namespace bidacl::io
