#include "net/opcheck/conv_case.h"

#include <cmath>
#include <memory>

#include "net/reference/conv.h"
#include "net/reference/copy.h"

namespace bidacl::opcheck {
namespace {
using Layer = std::shared_ptr<ops::ConvLayer>;

std::array<int, 3> strides(const ConvSpec& s) { return {s.x.size() == 5 ? s.stride : 1, s.stride, s.stride}; }

std::array<int, 3> pads(const ConvSpec& s) {
  std::array<int, 3> pad{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    if (const size_t d = s.w.size() - 3 + i; d >= 2) pad[i] = static_cast<int>(s.w[d] / 2);
  return pad;
}

ocl::Shape outputShape(const ConvSpec& s) {
  ocl::Shape out = s.x;
  out[1] = s.w[0];
  const auto stride = strides(s), pad = pads(s);
  for (size_t d = 2; d < s.x.size(); ++d) {
    const size_t i = d + 3 - s.x.size();
    out[d] = (s.x[d] + 2 * pad[i] - s.w[d]) / stride[i] + 1;
  }
  return out;
}

Layer makeLayer(const ConvSpec& s, ocl::Runtime& rt, const HostTensor& w, const HostTensor& b) {
  if (s.x.size() == 5) {
    ops::Conv3dOptions o = ops::Conv3dOptions{}.stride(s.stride);
    o.plan = s.plan;
    return std::make_shared<ops::Conv3d>(rt, w, b, o);
  }
  ops::Conv2dOptions o = ops::Conv2dOptions{}.stride(s.stride).grouped(s.groups);
  o.plan = s.plan;
  return std::make_shared<ops::Conv2d>(rt, w, b, o);
}
// Winograd's transforms (coefficients up to 5 in Bᵀ and 8 in Aᵀ) scale the products'
// rounding by about ten; 4e-5 still fails any wrong tap, tile or channel by far. The
// bound follows the CPU planner's path (a GPU runs these shapes direct or tiled).
bool winogradOnCpu(const ConvSpec& s) {
  if (s.plan) return s.plan->path == ops::ConvPlan::Path::Winograd;
  const bool is3d = s.x.size() == 5;
  const ops::ConvShape shape{static_cast<int>(s.w[0]), static_cast<int>(s.w[1]), s.groups, is3d ? static_cast<int>(s.w[2]) : 1,
                             static_cast<int>(s.w[s.w.size() - 2]), static_cast<int>(s.w.back()), is3d ? s.stride : 1,
                             s.stride, s.stride};
  return ops::choosePlan("CPU", shape).path == ops::ConvPlan::Path::Winograd;
}
}  // namespace

OpCase convCase(std::string op, std::string name, const ConvSpec& s) {
  int64_t fan = 1;
  for (size_t i = 1; i < s.w.size(); ++i) fan *= s.w[i];
  const float bound = 1.f / std::sqrt(static_cast<float>(fan));
  const ocl::Shape os = outputShape(s);
  std::vector<Arg> in = {input(s.x), input(s.w, -bound, bound), input({s.w[0]}, -0.5f, 0.5f)};
  if (s.residual) in.push_back(input(os));
  Arg out = output(os);
  if (s.views) {
    in[0].view(2, 1);
    if (s.residual) in[3].view(3, 1);
    out.view(1, 1);
  }
  return {std::move(op), std::move(name), std::move(in), {std::move(out)},
          [s](DeviceIo& io) {
            if (!io.cache.has_value()) io.cache = makeLayer(s, io.rt, io.host[1], io.host[2]);
            const ops::ConvLayer& layer = *std::any_cast<Layer&>(io.cache);
            layer.forward(io.q, io.in[0], io.out[0], s.act, s.residual ? &io.in[3] : nullptr);
            io.note = layer.plan(s.x).describe();
          },
          [s](const Hosts& h) {
            return Hosts{ref::conv3d(h[0], h[1], h[2], strides(s), pads(s), s.groups, s.act, s.residual ? &h[3] : nullptr)};
          },
          s.inSmall, winogradOnCpu(s) ? 4e-5 : 1e-5, {2.0 * fan * ocl::shapeCount(os)}};
}

OpCase besideCase(std::string name, const ConvSpec& s, int c0, int otherOut, ops::Act otherAct) {
  int64_t taps = 1;
  for (size_t i = 2; i < s.w.size(); ++i) taps *= s.w[i];
  const int64_t C = s.x[1];
  const auto bound = [&](int64_t fan) { return 1.f / std::sqrt(static_cast<float>(fan * taps)); };
  ConvSpec other = s;
  other.w[0] = otherOut;
  other.w[1] = C - c0;
  const ocl::Shape os = outputShape(s), os2 = outputShape(other);
  using Pair = std::shared_ptr<std::pair<Layer, Layer>>;
  return {s.x.size() == 5 ? "Conv3dBeside" : "Conv2dBeside", std::move(name),
          {input(s.x), input(s.w, -bound(C), bound(C)), input({s.w[0]}, -0.5f, 0.5f),
           input(other.w, -bound(C - c0), bound(C - c0)), input({otherOut}, -0.5f, 0.5f), input(os2)},
          {output(os), output(os2)},
          [s, other, c0, otherAct](DeviceIo& io) {
            if (!io.cache.has_value())
              io.cache = std::make_shared<std::pair<Layer, Layer>>(makeLayer(s, io.rt, io.host[1], io.host[2]),
                                                                   makeLayer(other, io.rt, io.host[3], io.host[4]));
            const auto& layers = *std::any_cast<Pair&>(io.cache);
            layers.first->forwardBeside(io.q, io.in[0], io.out[0], s.act, nullptr, *layers.second, c0, io.out[1],
                                        otherAct, &io.in[5]);
            io.note = layers.first->plan(s.x).describe();
          },
          [s, c0, otherAct](const Hosts& h) {
            const HostTensor rest = ref::channelSlice(h[0], c0, h[0].dim(1) - c0);
            return Hosts{ref::conv3d(h[0], h[1], h[2], strides(s), pads(s), 1, s.act, nullptr),
                         ref::conv3d(rest, h[3], h[4], strides(s), pads(s), 1, otherAct, &h[5])};
          },
          s.inSmall, winogradOnCpu(s) ? 4e-5 : 1e-5,
          {2.0 * taps * (C * ocl::shapeCount(os) + (C - c0) * ocl::shapeCount(os2))}};
}

}  // namespace bidacl::opcheck
