#include "net/reference/conv.h"

#include <cmath>
#include <stdexcept>

#include "net/reference/elementwise.h"

namespace bidacl::ref {
namespace {
// The shape as N,C,T,H,W (a 4-D shape gets T = 1).
ocl::Shape as5d(const ocl::Shape& s) {
  if (s.size() == 5) return s;
  if (s.size() == 4) return {s[0], s[1], 1, s[2], s[3]};
  throw std::invalid_argument("ref conv: rank " + std::to_string(s.size()) + " tensor " + ocl::shapeString(s));
}
}  // namespace

HostTensor conv3d(const HostTensor& x, const HostTensor& w, const HostTensor& bias, std::array<int, 3> stride,
                  std::array<int, 3> pad, int groups, ops::Act act, const HostTensor* residual) {
  const ocl::Shape xs = as5d(x.shape), ws = as5d(w.shape);
  const int64_t N = xs[0], C = xs[1], T = xs[2], H = xs[3], W = xs[4];
  const int64_t O = ws[0], cg = ws[1], KT = ws[2], KH = ws[3], KW = ws[4];
  if (cg * groups != C || O % groups != 0)
    throw std::invalid_argument("ref conv: weight " + ocl::shapeString(w.shape) + " for input " +
                                ocl::shapeString(x.shape) + " with groups " + std::to_string(groups));
  const int64_t To = (T + 2 * pad[0] - KT) / stride[0] + 1, Ho = (H + 2 * pad[1] - KH) / stride[1] + 1,
                Wo = (W + 2 * pad[2] - KW) / stride[2] + 1;
  ocl::Shape os = {N, O, To, Ho, Wo};
  if (x.shape.size() == 4) os = {N, O, Ho, Wo};
  HostTensor out(os);
  if (residual && residual->shape != os)
    throw std::invalid_argument("ref conv: residual " + ocl::shapeString(residual->shape) + " for output " +
                                ocl::shapeString(os));
  const int64_t og = O / groups;
  int64_t i = 0;
  for (int64_t n = 0; n < N; ++n)
    for (int64_t o = 0; o < O; ++o)
      for (int64_t t = 0; t < To; ++t)
        for (int64_t y = 0; y < Ho; ++y)
          for (int64_t xo = 0; xo < Wo; ++xo, ++i) {
            double acc = bias.data.empty() ? 0.0 : bias.data[o];
            const int64_t c0 = (o / og) * cg;
            for (int64_t c = 0; c < cg; ++c)
              for (int64_t a = 0; a < KT; ++a) {
                const int64_t ti = t * stride[0] + a - pad[0];
                if (ti < 0 || ti >= T) continue;
                for (int64_t b = 0; b < KH; ++b) {
                  const int64_t yi = y * stride[1] + b - pad[1];
                  if (yi < 0 || yi >= H) continue;
                  for (int64_t d = 0; d < KW; ++d) {
                    const int64_t xi = xo * stride[2] + d - pad[2];
                    if (xi < 0 || xi >= W) continue;
                    acc += static_cast<double>(x.data[(((n * C + c0 + c) * T + ti) * H + yi) * W + xi]) *
                           w.data[(((o * cg + c) * KT + a) * KH + b) * KW + d];
                  }
                }
              }
            if (residual) acc += residual->data[i];
            out.data[i] = activate(static_cast<float>(acc), act);
          }
  return out;
}

HostTensor conv2d(const HostTensor& x, const HostTensor& w, const HostTensor& bias, std::array<int, 2> stride,
                  std::array<int, 2> pad, int groups, ops::Act act, const HostTensor* residual) {
  if (x.shape.size() != 4 || w.shape.size() != 4)
    throw std::invalid_argument("ref conv2d: input " + ocl::shapeString(x.shape) + ", weight " +
                                ocl::shapeString(w.shape) + " must be 4-D");
  return conv3d(x, w, bias, {1, stride[0], stride[1]}, {0, pad[0], pad[1]}, groups, act, residual);
}

HostTensor convTranspose(const HostTensor& x, const HostTensor& w, const HostTensor& bias, int stride, int pad,
                         ops::Act act) {
  const ocl::Shape xs = as5d(x.shape), ws = as5d(w.shape);
  const int64_t N = xs[0], C = xs[1], T = xs[2], H = xs[3], W = xs[4];
  const int64_t O = ws[1], KT = ws[2], KH = ws[3], KW = ws[4];
  if (ws[0] != C || x.shape.size() != w.shape.size())
    throw std::invalid_argument("ref convTranspose: weight " + ocl::shapeString(w.shape) + " for input " +
                                ocl::shapeString(x.shape));
  // A 2-D transposed conv has no frame dimension: neither stride nor padding applies to it.
  const int64_t st = x.shape.size() == 5 ? stride : 1, pt = x.shape.size() == 5 ? pad : 0;
  const int64_t To = (T - 1) * st - 2 * pt + KT, Ho = (H - 1) * stride - 2 * pad + KH,
                Wo = (W - 1) * stride - 2 * pad + KW;
  std::vector<double> acc(static_cast<size_t>(N * O * To * Ho * Wo), 0.0);
  for (int64_t n = 0; n < N; ++n)
    for (int64_t c = 0; c < C; ++c)
      for (int64_t t = 0; t < T; ++t)
        for (int64_t y = 0; y < H; ++y)
          for (int64_t xx = 0; xx < W; ++xx) {
            const double v = x.at((((n * C + c) * T + t) * H + y) * W + xx);
            for (int64_t o = 0; o < O; ++o)
              for (int64_t a = 0; a < KT; ++a) {
                const int64_t to = t * st - pt + a;
                if (to < 0 || to >= To) continue;
                for (int64_t b = 0; b < KH; ++b) {
                  const int64_t yo = y * stride - pad + b;
                  if (yo < 0 || yo >= Ho) continue;
                  for (int64_t d = 0; d < KW; ++d) {
                    const int64_t xo = xx * stride - pad + d;
                    if (xo < 0 || xo >= Wo) continue;
                    acc[static_cast<size_t>((((n * O + o) * To + to) * Ho + yo) * Wo + xo)] +=
                        v * w.at((((c * O + o) * KT + a) * KH + b) * KW + d);
                  }
                }
              }
          }
  ocl::Shape os = {N, O, To, Ho, Wo};
  if (x.shape.size() == 4) os = {N, O, Ho, Wo};
  HostTensor out(os);
  const int64_t plane = To * Ho * Wo;
  for (int64_t i = 0; i < out.count(); ++i) {
    const double b = bias.data.empty() ? 0.0 : bias.at((i / plane) % O);
    out.at(i) = activate(static_cast<float>(acc[static_cast<size_t>(i)] + b), act);
  }
  return out;
}

HostTensor batchNorm(const HostTensor& x, const HostTensor& gamma, const HostTensor& beta, const HostTensor& mean,
                     const HostTensor& var, double eps) {
  HostTensor out(x.shape);
  const int64_t C = x.dim(1), inner = x.count() / (x.dim(0) * C);
  for (int64_t i = 0; i < x.count(); ++i) {
    const int64_t c = (i / inner) % C;
    out.at(i) = static_cast<float>((x.at(i) - mean.at(c)) / std::sqrt(var.at(c) + eps) * gamma.at(c) + beta.at(c));
  }
  return out;
}

}  // namespace bidacl::ref
