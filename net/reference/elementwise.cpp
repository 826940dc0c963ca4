#include "net/reference/elementwise.h"

#include <cmath>

namespace bidacl::ref {

float activate(float x, ops::Act act) {
  switch (act) {
    case ops::Act::ReLU: return std::max(x, 0.f);
    case ops::Act::LeakyReLU01: return x > 0.f ? x : 0.1f * x;
    case ops::Act::GELU: return static_cast<float>(0.5 * x * (1.0 + std::erf(x / std::sqrt(2.0))));
    case ops::Act::Sigmoid: return static_cast<float>(1.0 / (1.0 + std::exp(-static_cast<double>(x))));
    case ops::Act::Tanh: return std::tanh(x);
    case ops::Act::ReLU6: return std::min(std::max(x, 0.f), 6.f);
    case ops::Act::LeakyReLU001: return x > 0.f ? x : 0.01f * x;
    case ops::Act::None: break;
  }
  return x;
}

HostTensor axpby(const HostTensor& a, const HostTensor& b, float alpha, float beta, ops::Act act) {
  HostTensor out(a.shape);
  for (int64_t i = 0; i < a.count(); ++i) out.at(i) = activate(alpha * a.at(i) + beta * b.at(i), act);
  return out;
}

HostTensor affine(const HostTensor& a, float alpha, float beta, ops::Act act) {
  HostTensor out(a.shape);
  for (int64_t i = 0; i < a.count(); ++i) out.at(i) = activate(alpha * a.at(i) + beta, act);
  return out;
}

HostTensor mul(const HostTensor& a, const HostTensor& b) {
  HostTensor out(a.shape);
  for (int64_t i = 0; i < a.count(); ++i) out.at(i) = a.at(i) * b.at(i);
  return out;
}

HostTensor gruCombine(const HostTensor& h, const HostTensor& z, const HostTensor& q) {
  HostTensor out(h.shape);
  for (int64_t i = 0; i < h.count(); ++i) out.at(i) = (1.f - z.at(i)) * h.at(i) + z.at(i) * q.at(i);
  return out;
}

}  // namespace bidacl::ref
