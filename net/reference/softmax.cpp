#include "net/reference/softmax.h"

#include <algorithm>
#include <cmath>

namespace bidacl::ref {

HostTensor softmaxChannels(const HostTensor& x) {
  HostTensor out(x.shape);
  const int64_t N = x.dim(0), C = x.dim(1), H = x.dim(2), W = x.dim(3);
  for (int64_t n = 0; n < N; ++n)
    for (int64_t y = 0; y < H; ++y)
      for (int64_t i = 0; i < W; ++i) {
        double m = x(n, 0, y, i), s = 0;
        for (int64_t c = 1; c < C; ++c) m = std::max(m, static_cast<double>(x(n, c, y, i)));
        for (int64_t c = 0; c < C; ++c) s += std::exp(x(n, c, y, i) - m);
        for (int64_t c = 0; c < C; ++c) out(n, c, y, i) = static_cast<float>(std::exp(x(n, c, y, i) - m) / s);
      }
  return out;
}

HostTensor disparityRegression(const HostTensor& x) {
  const HostTensor p = softmaxChannels(x);
  const int64_t N = x.dim(0), D = x.dim(1), H = x.dim(2), W = x.dim(3);
  HostTensor out({N, 1, H, W});
  for (int64_t n = 0; n < N; ++n)
    for (int64_t y = 0; y < H; ++y)
      for (int64_t i = 0; i < W; ++i) {
        double s = 0;
        for (int64_t d = 0; d < D; ++d) s += static_cast<double>(d) * p(n, d, y, i);
        out(n, 0, y, i) = static_cast<float>(s);
      }
  return out;
}

}  // namespace bidacl::ref
