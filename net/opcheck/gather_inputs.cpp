#include "net/opcheck/gather_inputs.h"

#include <cmath>

namespace bidacl::opcheck {

ref::HostTensor awkwardFlow(std::mt19937& rng, ocl::Shape shape) {
  ref::HostTensor f(shape);
  const int64_t n = shape[0], c = shape[1], h = shape[2], w = shape[3];
  std::uniform_int_distribution<int> kind(0, 3), border(0, 5);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t ch = 0; ch < c; ++ch)
      for (int64_t y = 0; y < h; ++y)
        for (int64_t x = 0; x < w; ++x) {
          const float size = static_cast<float>(ch == 1 ? h : w), p = static_cast<float>(ch == 1 ? y : x);
          const float targets[] = {-1.f, -0.5f, 0.f, size - 1.f, size - 0.5f, size};
          float v = u(rng) * size;
          switch (kind(rng)) {
            case 0:
              v = std::round(v);
              break;
            case 1:
              v = targets[border(rng)] - p;
              break;
            default:
              break;
          }
          f(i, ch, y, x) = v;
        }
  return f;
}

ref::HostTensor smoothField(std::mt19937& rng, ocl::Shape shape, float offset, float slope, float noise, float centre) {
  ref::HostTensor f(shape);
  std::uniform_real_distribution<float> uo(centre - offset, centre + offset), us(-slope, slope), un(-noise, noise);
  for (int64_t n = 0; n < shape[0]; ++n)
    for (int64_t c = 0; c < shape[1]; ++c) {
      const float o = uo(rng), sx = us(rng), sy = us(rng);
      for (int64_t y = 0; y < shape[2]; ++y)
        for (int64_t x = 0; x < shape[3]; ++x) f(n, c, y, x) = o + sx * x + sy * y + (noise > 0 ? un(rng) : 0.f);
    }
  return f;
}

}  // namespace bidacl::opcheck
