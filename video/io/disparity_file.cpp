#include "video/io/disparity_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "video/io/image.h"
#include "video/io/pfm.h"

namespace bidacl::io {
namespace {

template <class Bad>
void requireNone(const ref::HostTensor& t, const std::string& what, const char* kind, Bad bad) {
  const auto first = std::find_if(t.data.begin(), t.data.end(), bad);
  if (first == t.data.end()) return;
  const auto index = static_cast<int64_t>(first - t.data.begin());
  const int64_t w = t.shape.size() >= 1 ? t.shape.back() : 1, h = t.shape.size() >= 2 ? t.shape[t.shape.size() - 2] : 1;
  const int64_t x = index % w, y = index / w % h, plane = index / (w * h);
  const auto count = std::count_if(first, t.data.end(), bad);
  throw std::runtime_error(what + ": holds " + kind + " values (first " + std::to_string(*first) + " at x=" +
                           std::to_string(x) + ", y=" + std::to_string(y) +
                           (plane > 0 ? ", channel " + std::to_string(plane) : std::string()) + "; " +
                           std::to_string(count) + " in all)");
}

}  // namespace

void requireNoNaN(const ref::HostTensor& t, const std::string& what) {
  requireNone(t, what, "NaN", [](float v) { return std::isnan(v); });
}

void requireFinite(const ref::HostTensor& t, const std::string& what) {
  requireNone(t, what, "non-finite", [](float v) { return !std::isfinite(v); });
}

ref::HostTensor readDisparityMap(const std::string& path, int frame) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".pfm") return readDisparityPng16(path);
  ref::HostTensor d = readPfm(path);
  requireNoNaN(d, path + (frame >= 0 ? " (frame " + std::to_string(frame) + ")" : std::string()));
  for (auto& v : d.data)
    if (std::isinf(v)) v = 0;
  return d;
}

}  // namespace bidacl::io
