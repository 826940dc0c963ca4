#include "net/reference/convex_upsample.h"

#include <algorithm>
#include <cmath>

namespace bidacl::ref {

HostTensor convexUpsample(const HostTensor& flow, const HostTensor& mask, int rate, float valueScale) {
  const int64_t n = flow.dim(0), fc = flow.dim(1), h = flow.dim(2), w = flow.dim(3), r = rate;
  HostTensor out({n, fc, h * r, w * r});
  for (int64_t b = 0; b < n; ++b)
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x)
        for (int64_t i = 0; i < r; ++i)
          for (int64_t j = 0; j < r; ++j) {
            double e[9], top = -INFINITY, sum = 0;
            for (int k = 0; k < 9; ++k) top = std::max(top, double(mask(b, k * r * r + i * r + j, y, x)));
            for (int k = 0; k < 9; ++k) sum += e[k] = std::exp(mask(b, k * r * r + i * r + j, y, x) - top);
            for (int64_t c = 0; c < fc; ++c) {
              double acc = 0;
              for (int k = 0; k < 9; ++k) {
                const int64_t yy = y + k / 3 - 1, xx = x + k % 3 - 1;
                if (yy >= 0 && yy < h && xx >= 0 && xx < w) acc += e[k] / sum * valueScale * flow(b, c, yy, xx);
              }
              out(b, c, y * r + i, x * r + j) = static_cast<float>(acc);
            }
          }
  return out;
}

HostTensor contextUpsample(const HostTensor& disp, const HostTensor& logits, int rate, float valueScale) {
  const int64_t n = disp.dim(0), h = disp.dim(2), w = disp.dim(3), r = rate;
  HostTensor out({n, 1, h * r, w * r});
  for (int64_t b = 0; b < n; ++b)
    for (int64_t Y = 0; Y < h * r; ++Y)
      for (int64_t X = 0; X < w * r; ++X) {
        double e[9], top = -INFINITY, sum = 0, acc = 0;
        for (int k = 0; k < 9; ++k) top = std::max(top, double(logits(b, k, Y, X)));
        for (int k = 0; k < 9; ++k) sum += e[k] = std::exp(logits(b, k, Y, X) - top);
        for (int k = 0; k < 9; ++k) {
          const int64_t y = Y / r + k / 3 - 1, x = X / r + k % 3 - 1;
          if (y >= 0 && y < h && x >= 0 && x < w) acc += e[k] / sum * valueScale * disp(b, 0, y, x);
        }
        out(b, 0, Y, X) = static_cast<float>(acc);
      }
  return out;
}

}  // namespace bidacl::ref
