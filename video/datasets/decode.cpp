#include "video/datasets/decode.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "video/io/image.h"

namespace bidacl::datasets {
namespace {

cv::Mat readGrey16(const std::string& path, const char* what) {
  cv::Mat m = io::readImage(path);
  if (m.depth() != CV_16U || m.channels() != 1)
    throw std::runtime_error(path + ": " + what + " must be a 16-bit single-channel PNG");
  return m;
}

}  // namespace

ref::HostTensor readSintelDisparity(const std::string& path) {
  const cv::Mat m = io::readImage(path);
  if (m.depth() != CV_8U || (m.channels() != 3 && m.channels() != 4))
    throw std::runtime_error(path + ": a Sintel disparity must be an 8-bit RGB PNG (d = 4R + G/64 + B/16384)");
  const int c = m.channels();
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y) {
    const uchar* row = m.ptr<uchar>(y);
    for (int x = 0; x < m.cols; ++x) {
      // OpenCV holds BGR(A).
      const double r = row[c * x + 2], g = row[c * x + 1], b = row[c * x];
      out.data[static_cast<size_t>(y) * m.cols + x] = static_cast<float>(r * 4 + g / 64 + b / 16384);
    }
  }
  return out;
}

ref::HostTensor readMaskPng(const std::string& path) {
  const cv::Mat m = io::readImage(path);
  if (m.depth() != CV_8U) throw std::runtime_error(path + ": a mask must be an 8-bit PNG");
  const int c = m.channels();
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y) {
    const uchar* row = m.ptr<uchar>(y);
    for (int x = 0; x < m.cols; ++x) {
      bool set = false;
      for (int k = 0; k < c; ++k) set = set || row[c * x + k] != 0;
      out.data[static_cast<size_t>(y) * m.cols + x] = set ? 1.f : 0.f;
    }
  }
  return out;
}

SintelCamera readSintelCamera(const std::string& path) {
  constexpr size_t kSize = 4 + 9 * 8 + 12 * 8;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error(path + ": no such file");
  const auto size = static_cast<size_t>(in.tellg());
  if (size != kSize)
    throw std::runtime_error(path + ": a Sintel .cam file has " + std::to_string(kSize) + " bytes, this one " +
                             std::to_string(size));
  char bytes[kSize];
  in.seekg(0);
  if (!in.read(bytes, kSize)) throw std::runtime_error(path + ": read error");
  float tag = 0;
  std::memcpy(&tag, bytes, 4);
  if (tag != 202021.25f)
    throw std::runtime_error(path + ": wrong tag " + std::to_string(tag) + " (a Sintel .cam file starts with 202021.25)");
  SintelCamera cam;
  std::memcpy(cam.intrinsics.data(), bytes + 4, 9 * 8);
  std::memcpy(cam.extrinsics.data(), bytes + 4 + 9 * 8, 12 * 8);
  for (double v : cam.intrinsics)
    if (!std::isfinite(v)) throw std::runtime_error(path + ": non-finite intrinsics");
  if (!(cam.fx() > 0)) throw std::runtime_error(path + ": focal length " + std::to_string(cam.fx()) + " is not positive");
  return cam;
}

float halfToFloat(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
  const uint32_t exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
  float magnitude;
  if (exponent == 0) magnitude = std::ldexp(static_cast<float>(mantissa), -24);
  else if (exponent == 31) magnitude = mantissa ? std::numeric_limits<float>::quiet_NaN() : std::numeric_limits<float>::infinity();
  else magnitude = std::ldexp(static_cast<float>(mantissa | 0x400u), static_cast<int>(exponent) - 25);
  uint32_t bits = 0;
  std::memcpy(&bits, &magnitude, 4);
  bits |= sign;
  float out = 0;
  std::memcpy(&out, &bits, 4);
  return out;
}

ref::HostTensor readFloat16Png(const std::string& path) {
  const cv::Mat m = readGrey16(path, "a float16 map");
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) out.data[static_cast<size_t>(y) * m.cols + x] = halfToFloat(m.at<uint16_t>(y, x));
  return out;
}

ref::HostTensor readKittiDepth(const std::string& path) {
  const cv::Mat m = readGrey16(path, "a KITTI depth map");
  ref::HostTensor out({1, m.rows, m.cols});
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const uint16_t v = m.at<uint16_t>(y, x);
      out.data[static_cast<size_t>(y) * m.cols + x] = v == 0 ? -1.f : static_cast<float>(v) / 256.f;
    }
  return out;
}

DisparityTruth disparityFromDepth(const ref::HostTensor& depth, double focalBaseline, DepthValidity rule) {
  constexpr float kEps = 1e-5f;
  const auto scale = static_cast<float>(focalBaseline);
  DisparityTruth t{ref::HostTensor(depth.shape), ref::HostTensor(depth.shape)};
  for (size_t i = 0; i < depth.data.size(); ++i) {
    const float z = depth.data[i];
    const bool missing = z < kEps;
    const float d = missing ? 0.f : scale / z;
    t.disparity.data[i] = d;
    const bool valid = rule == DepthValidity::Sparse ? d < 512.f && !missing : std::fabs(d) < 512.f && d != 0.f;
    t.valid.data[i] = valid ? 1.f : 0.f;
  }
  return t;
}

ref::HostTensor readDynamicReplicaFlow(const std::string& path, const std::string& maskPath) {
  const ref::HostTensor packed = readFloat16Png(path);
  const int h = static_cast<int>(packed.shape[1]), w2 = static_cast<int>(packed.shape[2]);
  if (w2 % 2 != 0)
    throw std::runtime_error(path + ": a Dynamic Replica flow map is twice the image width (u | v), got odd width " +
                             std::to_string(w2));
  const int w = w2 / 2;
  ref::HostTensor mask;
  if (!maskPath.empty()) {
    mask = readMaskPng(maskPath);
    if (mask.shape[1] != h || mask.shape[2] != w)
      throw std::runtime_error(maskPath + ": size " + std::to_string(mask.shape[2]) + "x" + std::to_string(mask.shape[1]) +
                               " does not match its flow's " + std::to_string(w) + "x" + std::to_string(h));
  }
  ref::HostTensor flow({2, h, w});
  const size_t plane = static_cast<size_t>(h) * w;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      const bool valid = mask.data.empty() || mask.data[p] != 0;
      flow.data[p] = valid ? packed.data[static_cast<size_t>(y) * w2 + x] : 1000.f;
      flow.data[plane + p] = valid ? packed.data[static_cast<size_t>(y) * w2 + w + x] : 1000.f;
    }
  return flow;
}

}  // namespace bidacl::datasets
