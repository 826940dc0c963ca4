// Convolution layers beyond the opcheck cases: argument errors, the planner's choices,
// in-place residuals, layers reused across input sizes, Linear as 1×1, BN folding.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "net/opcheck/harness.h"
#include "net/ops/conv.h"
#include "net/ops/conv_batchnorm.h"
#include "net/reference/conv.h"
#include "tests/support.h"

using namespace bidacl;
using ops::Act;
using ref::HostTensor;

namespace {
HostTensor weights(std::mt19937& rng, ocl::Shape s) {
  int64_t fan = 1;
  for (size_t i = 1; i < s.size(); ++i) fan *= s[i];
  const float b = 1.f / std::sqrt(static_cast<float>(fan));
  return opcheck::randomHost(rng, std::move(s), -b, b);
}

ops::ConvShape layer(int o, int c, int k, int groups = 1, int stride = 1) {
  ops::ConvShape s;
  s.outChannels = o;
  s.inChannels = c;
  s.groups = groups;
  s.kh = s.kw = k;
  s.sh = s.sw = stride;
  return s;
}
}  // namespace

TEST_CASE("conv layers reject bad weights and shapes with the op's name") {
  auto& rt = test::runtime();
  std::mt19937 rng(7);
  const HostTensor w = weights(rng, {8, 4, 3, 3});
  CHECK_THROWS_WITH_AS(ops::Conv2d(rt, HostTensor({8, 4, 3})), doctest::Contains("Conv2d"), std::invalid_argument);
  CHECK_THROWS_AS(ops::Conv2d(rt, w, HostTensor({7})), std::invalid_argument);
  CHECK_THROWS_AS(ops::Conv2d(rt, w, {}, ops::Conv2dOptions{}.grouped(3)), std::invalid_argument);
  CHECK_THROWS_AS(ops::Conv2d(rt, w, {}, ops::Conv2dOptions{}.stride(0)), std::invalid_argument);
  CHECK_THROWS_AS(ops::Conv3d(rt, w), std::invalid_argument);
  ops::ConvPlan generic;
  generic.path = ops::ConvPlan::Path::Generic;
  // The vectorised paths cannot run grouped convs; asking for them must fail, not compute garbage.
  CHECK_THROWS_AS(ops::Conv2d(rt, weights(rng, {8, 2, 3, 3}), {}, ops::Conv2dOptions{}.grouped(2).forcePlan({})),
                  std::invalid_argument);
  CHECK_NOTHROW(ops::Conv2d(rt, weights(rng, {8, 2, 3, 3}), {}, ops::Conv2dOptions{}.grouped(2).forcePlan(generic)));

  const ops::Conv2d conv(rt, w);
  auto& q = rt.queue(0);
  ocl::Tensor x(rt, {1, 4, 6, 9}), out(rt, {1, 8, 6, 9});
  CHECK_NOTHROW(conv.forward(q, x, out));
  CHECK_THROWS_WITH_AS(conv.forward(q, ocl::Tensor(rt, {1, 5, 6, 9}), out), doctest::Contains("channels"),
                       std::invalid_argument);
  CHECK_THROWS_AS(conv.forward(q, x, ocl::Tensor(rt, {1, 8, 6, 8})), std::invalid_argument);
  CHECK_THROWS_AS(conv.forward(q, x, ocl::Tensor(rt, {2, 8, 6, 9})), std::invalid_argument);
  CHECK_THROWS_AS(conv.forward(q, ocl::Tensor(), out), std::invalid_argument);
  CHECK_THROWS_AS(conv.forward(q, x, ocl::Tensor()), std::invalid_argument);
  CHECK_THROWS_AS(conv.forward(q, ocl::Tensor(rt, {1, 4, 6, 9, 1}), out), std::invalid_argument);
  const ocl::Tensor badRes(rt, {1, 8, 6, 8});
  CHECK_THROWS_AS(conv.forward(q, x, out, Act::None, &badRes), std::invalid_argument);
  // Writing over the input (or part of it) cannot be done by a convolution in place.
  ocl::Tensor both(rt, {1, 12, 6, 9});
  CHECK_THROWS_WITH_AS(conv.forward(q, both.channels(0, 4), both.channels(3, 8)), doctest::Contains("overlaps"),
                       std::invalid_argument);
  CHECK_NOTHROW(conv.forward(q, both.channels(0, 4), both.channels(4, 8)));
  const ocl::Tensor shifted = both.channels(3, 8);
  CHECK_THROWS_AS(conv.forward(q, x, both.channels(4, 8), Act::None, &shifted), std::invalid_argument);
  // A 7×7 kernel without padding does not fit a 5×5 input.
  const ops::Conv2d big(rt, weights(rng, {2, 1, 7, 7}), {}, ops::Conv2dOptions{}.padding(0, 0));
  CHECK_THROWS_WITH_AS(big.outputShape({1, 1, 5, 5}), doctest::Contains("smaller than the kernel"),
                       std::invalid_argument);
  q.finish();
}

TEST_CASE("the CPU planner picks the vectorised paths for the networks' layers") {
  using P = ops::ConvPlan::Path;
  const auto cpu = [](ops::ConvShape s) { return ops::choosePlan("CPU", s); };
  // 3×3 stride 1 with ≥ 16 channels: Winograd, its products blocked by the vector width.
  CHECK(cpu(layer(48, 96, 3)).path == P::Winograd);
  CHECK(cpu(layer(48, 96, 3)).ob == 16);
  CHECK(ops::choosePlan("CPU", layer(48, 96, 3), {true, true, 8}).ob == 6);
  CHECK(cpu(layer(48, 8, 3)).path == P::Direct);
  CHECK(ops::choosePlan("CPU", layer(48, 96, 3), {false, false}).path == P::Direct);
  CHECK(ops::choosePlan("CPU", layer(48, 96, 3), {false, false}).vw == 16);
  // One kernel row or column (1×1, 1×5, 5×1), stride 1, ≥ 16 channels: im2col and the
  // panel products where that was measured (AVX2), the direct kernel elsewhere.
  const auto avx2 = [](ops::ConvShape s) { return ops::choosePlan("CPU", s, {true, true, 8}); };
  ops::ConvShape row = layer(128, 384, 1);
  row.kw = 5;
  CHECK(avx2(row).path == P::Gemm);
  CHECK(avx2(row).ob == 6);
  CHECK(avx2(layer(256, 324, 1)).path == P::Gemm);
  CHECK(cpu(row).path == P::Direct);
  CHECK(ops::choosePlan("CPU", row, {true, false, 8}).path == P::Direct);
  // Stride 2 from 64 input channels (the encoders' downsampling), not IGEV's 32→48 stem.
  CHECK(avx2(layer(128, 384, 1, 1, 2)).path == P::Gemm);
  CHECK(avx2(layer(96, 64, 3, 1, 2)).path == P::Gemm);
  CHECK(avx2(layer(48, 32, 3, 1, 2)).path == P::Direct);
  CHECK(cpu(layer(96, 64, 3, 1, 2)).path == P::Direct);
  CHECK(avx2(layer(8, 384, 1)).path == P::Direct);
  CHECK(avx2(layer(48, 96, 3)).path == P::Winograd);
  CHECK(cpu(layer(64, 3, 7, 1, 2)).path == P::Direct);
  CHECK(cpu(layer(384, 1, 7, 384)).path == P::Depthwise);
  CHECK(cpu(layer(6, 2, 3, 2)).path == P::Generic);
  CHECK(cpu(layer(4, 3, 3, 1, 3)).path == P::Generic);
  // Few output channels: the block goes to rows instead, keeping ~16 accumulators.
  const ops::ConvPlan one = cpu(layer(1, 64, 3));
  CHECK(one.ob == 1);
  CHECK(one.rb > 1);
  CHECK(ops::fitRows(one, 3).rb == 2);
  CHECK(ops::fitRows(one, 1).rb == 1);
  CHECK(ops::choosePlan("GPU", layer(48, 96, 3)).vw == 1);
}

TEST_CASE("a residual may be the output itself: out = act(conv(x) + out)") {
  auto& rt = test::runtime();
  std::mt19937 rng(11);
  const HostTensor w = weights(rng, {6, 5, 3, 3}), b = opcheck::randomHost(rng, {6});
  const HostTensor x = opcheck::randomHost(rng, {2, 5, 7, 20}), prior = opcheck::randomHost(rng, {2, 6, 7, 20});
  const ops::Conv2d conv(rt, w, b);
  ocl::Tensor dx = opcheck::toDevice(rt, x), out = opcheck::toDevice(rt, prior);
  conv.forward(rt.queue(0), dx, out, Act::ReLU, &out);
  const HostTensor expect = ref::conv2d(x, w, b, {1, 1}, {1, 1}, 1, Act::ReLU, &prior);
  const auto r = opcheck::compare(opcheck::toHost(rt.queue(0), out), expect);
  INFO(r.detail);
  CHECK(r.maxError <= r.tolerance);
}

TEST_CASE("one layer serves inputs of several sizes, and its plan follows the height") {
  auto& rt = test::runtime();
  std::mt19937 rng(12);
  const HostTensor w = weights(rng, {1, 4, 3, 3}), b = opcheck::randomHost(rng, {1});
  const ops::Conv2d conv(rt, w, b);
  for (const ocl::Shape s : {ocl::Shape{1, 4, 2, 9}, ocl::Shape{2, 4, 21, 40}}) {
    CAPTURE(ocl::shapeString(s));
    const HostTensor x = opcheck::randomHost(rng, s);
    ocl::Tensor dx = opcheck::toDevice(rt, x), out(rt, conv.outputShape(s));
    conv.forward(rt.queue(0), dx, out, Act::Tanh);
    const auto r = opcheck::compare(opcheck::toHost(rt.queue(0), out),
                                    ref::conv2d(x, w, b, {1, 1}, {1, 1}, 1, Act::Tanh, nullptr));
    INFO(r.detail);
    CHECK(r.maxError <= r.tolerance);
    CHECK(conv.plan(s).rb <= s[2]);
  }
}

TEST_CASE("a Linear layer over channels is a 1x1 conv with the (out, in) weight") {
  auto& rt = test::runtime();
  std::mt19937 rng(13);
  const HostTensor w = weights(rng, {20, 12}), b = opcheck::randomHost(rng, {20});
  const HostTensor x = opcheck::randomHost(rng, {1, 12, 3, 11});
  const ops::Conv2d lin = ops::Conv2d::fromLinear(rt, w, b);
  ocl::Tensor dx = opcheck::toDevice(rt, x), out(rt, {1, 20, 3, 11});
  lin.forward(rt.queue(0), dx, out, Act::GELU);
  // PyTorch's Linear on the NHWC permutation: y[p, o] = Σ_i w[o, i]·x[p, i] + b[o].
  HostTensor expect({1, 20, 3, 11});
  for (int o = 0; o < 20; ++o)
    for (int y = 0; y < 3; ++y)
      for (int xx = 0; xx < 11; ++xx) {
        double s = b.at(o);
        for (int i = 0; i < 12; ++i) s += static_cast<double>(w.at(o * 12 + i)) * x(0, i, y, xx);
        expect(0, o, y, xx) = static_cast<float>(0.5 * s * (1.0 + std::erf(s / std::sqrt(2.0))));
      }
  const auto r = opcheck::compare(opcheck::toHost(rt.queue(0), out), expect);
  INFO(r.detail);
  CHECK(r.maxError <= r.tolerance);
  CHECK_THROWS_AS(ops::Conv2d::fromLinear(rt, HostTensor({20, 12, 1})), std::invalid_argument);
}

TEST_CASE("foldBatchNorm without a conv bias, and its argument checks") {
  std::mt19937 rng(14);
  const HostTensor w = weights(rng, {3, 2, 1, 1}), x = opcheck::randomHost(rng, {1, 2, 4, 5});
  const HostTensor gamma({3}, {1.5f, -0.5f, 2.f}), beta({3}, {0.1f, 0.2f, -0.3f}), mean({3}, {0.3f, -0.2f, 0.f}),
      var({3}, {0.5f, 2.f, 1e-3f});
  const ops::FoldedConv f = ops::foldBatchNorm(w, {}, gamma, beta, mean, var);
  const HostTensor folded = ref::conv2d(x, f.weight, f.bias, {1, 1}, {0, 0}, 1, Act::None, nullptr);
  const HostTensor expect = ref::batchNorm(ref::conv2d(x, w, {}, {1, 1}, {0, 0}, 1, Act::None, nullptr), gamma, beta,
                                           mean, var, 1e-5);
  const auto r = opcheck::compare(folded, expect);
  INFO(r.detail);
  CHECK(r.maxError <= r.tolerance);
  CHECK_THROWS_AS(ops::foldBatchNorm(w, {}, HostTensor({2}), beta, mean, var), std::invalid_argument);
  CHECK_THROWS_AS(ops::foldBatchNorm(w, HostTensor({4}), gamma, beta, mean, var), std::invalid_argument);
}
