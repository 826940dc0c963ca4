#include "net/reference/cost_volume.h"

#include <vector>

#include "net/reference/warp.h"

namespace bidacl::ref {

HostTensor groupwiseCorrelation(const HostTensor& left, const HostTensor& right, int groups, int64_t D) {
  const int64_t N = left.dim(0), C = left.dim(1), H = left.dim(2), W = left.dim(3), cpg = C / groups;
  HostTensor out({N, groups, D, H, W});
  for (int64_t n = 0; n < N; ++n)
    for (int64_t g = 0; g < groups; ++g)
      for (int64_t d = 0; d < D; ++d)
        for (int64_t y = 0; y < H; ++y)
          for (int64_t x = d; x < W; ++x) {
            double s = 0;
            for (int64_t c = g * cpg; c < (g + 1) * cpg; ++c) s += double(left(n, c, y, x)) * right(n, c, y, x - d);
            out.at((((n * groups + g) * D + d) * H + y) * W + x) = static_cast<float>(s / double(cpg));
          }
  return out;
}

HostTensor scaleFrames(const HostTensor& volume, const HostTensor& scale) {
  HostTensor out(volume.shape);
  const int64_t D = volume.dim(2), plane = volume.dim(3) * volume.dim(4);
  for (int64_t i = 0; i < volume.count(); ++i)
    out.at(i) = volume.at(i) * scale.at((i / (D * plane)) * plane + i % plane);
  return out;
}

HostTensor geoEncoding(const HostTensor& geoVolume, const HostTensor& left, const HostTensor& right,
                       const HostTensor& disp, int levels) {
  constexpr int kRadius = 4, kTaps = 9;
  const int64_t N = geoVolume.dim(0), C = geoVolume.dim(1), D = geoVolume.dim(2), h = geoVolume.dim(3),
                w = geoVolume.dim(4), F = left.dim(1);
  // Per pixel: the geo signal of each channel along D, and the correlation row along x2.
  std::vector<std::vector<double>> geo(static_cast<size_t>(N * h * w * C)), corr(static_cast<size_t>(N * h * w));
  for (int64_t n = 0; n < N; ++n)
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x) {
        const int64_t p = (n * h + y) * w + x;
        for (int64_t c = 0; c < C; ++c)
          for (int64_t d = 0; d < D; ++d)
            geo[p * C + c].push_back(geoVolume.at((((n * C + c) * D + d) * h + y) * w + x));
        for (int64_t x2 = 0; x2 < w; ++x2) {
          double s = 0;
          for (int64_t f = 0; f < F; ++f) s += double(left(n, f, y, x)) * right(n, f, y, x2);
          corr[p].push_back(static_cast<float>(s));
        }
      }
  const auto halve = [](std::vector<double>& v) {
    std::vector<double> u(v.size() / 2);
    for (size_t i = 0; i < u.size(); ++i) u[i] = static_cast<float>((v[2 * i] + v[2 * i + 1]) / 2);
    v = u;
  };
  const auto sample = [](const std::vector<double>& v, float s) {
    std::vector<float> row(v.begin(), v.end());
    const int64_t size = static_cast<int64_t>(row.size());
    return bilinearZeros(row.data(), 1, size, gridCoordinate(s, size), 0.0);
  };
  HostTensor out({N, levels * kTaps * (C + 1), h, w});
  for (int l = 0; l < levels; ++l) {
    const float scale = static_cast<float>(1 << l);
    for (int64_t n = 0; n < N; ++n)
      for (int64_t y = 0; y < h; ++y)
        for (int64_t x = 0; x < w; ++x) {
          const int64_t p = (n * h + y) * w + x;
          const float d = disp(n, 0, y, x) / scale, q0 = static_cast<float>(x) / scale - d;
          const int64_t base = l * kTaps * (C + 1);
          for (int k = 0; k < kTaps; ++k) {
            const float off = static_cast<float>(k - kRadius);
            for (int64_t c = 0; c < C; ++c)
              out(n, base + c * kTaps + k, y, x) = static_cast<float>(sample(geo[p * C + c], off + d));
            out(n, base + C * kTaps + k, y, x) = static_cast<float>(sample(corr[p], q0 + off));
          }
        }
    for (auto& v : geo) halve(v);
    for (auto& v : corr) halve(v);
  }
  return out;
}

}  // namespace bidacl::ref
