#include "video/output/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "video/io/atomic_file.h"

namespace bidacl::output {

size_t writePointCloud(const std::string& path, const ref::HostTensor& left, const ref::HostTensor& d,
                       const Camera& cam, double edgeThreshold) {
  if (!cam.valid()) throw std::invalid_argument(path + ": point clouds need --focal and --baseline (or --calibration)");
  const int h = static_cast<int>(d.shape[1]), w = static_cast<int>(d.shape[2]);
  if (left.shape != ocl::Shape{3, h, w})
    throw std::invalid_argument(path + ": image " + ocl::shapeString(left.shape) + " and disparity " +
                                ocl::shapeString(d.shape) + " differ");
  const double cx = cam.cx >= 0 ? cam.cx : (w - 1) / 2.0, cy = cam.cy >= 0 ? cam.cy : (h - 1) / 2.0;
  auto disp = [&](int y, int x) { return d.data[static_cast<size_t>(y) * w + x]; };
  std::vector<char> body;
  size_t points = 0;
  const size_t plane = static_cast<size_t>(h) * w;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = disp(y, x);
      if (!(v > 0) || !std::isfinite(v)) continue;
      bool edge = false;
      const int nb[4][2] = {{y - 1, x}, {y + 1, x}, {y, x - 1}, {y, x + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[0] >= h || n[1] < 0 || n[1] >= w) continue;
        const float u = disp(n[0], n[1]);
        if (std::abs(u - v) > edgeThreshold * std::max(u, v)) edge = true;
      }
      if (edge) continue;
      const float z = static_cast<float>(cam.focalBaseline() / v);
      const float xyz[3] = {static_cast<float>((x - cx) * z / cam.focal), static_cast<float>((y - cy) * z / cam.focal), z};
      uint8_t rgb[3];
      for (int c = 0; c < 3; ++c)
        rgb[c] = static_cast<uint8_t>(std::lround(std::clamp(left.data[c * plane + static_cast<size_t>(y) * w + x], 0.f, 255.f)));
      const size_t at = body.size();
      body.resize(at + sizeof xyz + sizeof rgb);
      std::memcpy(&body[at], xyz, sizeof xyz);
      std::memcpy(&body[at + sizeof xyz], rgb, sizeof rgb);
      ++points;
    }
  io::AtomicFile out(path);
  out.stream() << "ply\nformat binary_little_endian 1.0\nelement vertex " << points
               << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                  "property uchar blue\nend_header\n";
  out.stream().write(body.data(), static_cast<std::streamsize>(body.size()));
  out.commit();
  return points;
}

}  // namespace bidacl::output
