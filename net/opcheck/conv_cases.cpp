// Conv2d / Conv3d against the double-accumulating reference. Inputs lie in [-1, 1] and
// weights in ±1/sqrt(fan_in) (as PyTorch initialises them), so outputs stay O(1) and the
// default 1e-5 bound holds even for the longest reductions here (3×3×160 = 1440 terms:
// float rounding grows like sqrt(K)·6e-8 ≈ 2e-6 on sums of magnitude ≤ 1).
#include <cmath>
#include <memory>

#include "net/opcheck/conv_case.h"
#include "net/ops/conv_batchnorm.h"
#include "net/ops/conv_transpose.h"
#include "net/reference/conv.h"

namespace bidacl::opcheck {
namespace {
using ops::Act;
using ops::ConvPlan;
using Spec = ConvSpec;

ConvPlan plan(ConvPlan::Path path, int vw, int ob, int rb, int local, bool obFast = true) {
  ConvPlan p;
  p.path = path;
  p.vw = vw;
  p.ob = ob;
  p.rb = rb;
  p.local = local;
  p.obFast = obFast;
  return p;
}

ConvPlan fusedWinograd(int ob) {
  ConvPlan p = plan(ConvPlan::Path::Winograd, 16, ob, 1, 1);
  p.fused = true;
  return p;
}

std::string describe(const Spec& s) {
  std::string d = "x" + ocl::shapeString(s.x) + " w" + ocl::shapeString(s.w);
  if (s.stride != 1) d += " s" + std::to_string(s.stride);
  if (s.groups != 1) d += " g" + std::to_string(s.groups);
  if (s.act != Act::None) d += " act" + std::to_string(static_cast<int>(s.act));
  if (s.residual) d += " +res";
  if (s.views) d += " views";
  if (s.plan) d += " [" + s.plan->describe() + "]";
  return d;
}

// conv→BN against the folded conv, both on the host reference.
OpCase foldCase() {
  return {"foldBatchNorm", "conv3x3 5->7 then BN",
          {input({2, 5, 9, 11}), input({7, 5, 3, 3}, -0.15f, 0.15f), input({7}, -0.5f, 0.5f), input({7}, 0.5f, 2.f),
           input({7}), input({7}), input({7}, 0.1f, 3.f)},
          {output({2, 7, 9, 11})},
          [](DeviceIo& io) {
            const auto& h = io.host;
            const ops::FoldedConv f = ops::foldBatchNorm(h[1], h[2], h[3], h[4], h[5], h[6]);
            ops::Conv2d(io.rt, f.weight, f.bias).forward(io.q, io.in[0], io.out[0]);
          },
          [](const Hosts& h) {
            return Hosts{ref::batchNorm(ref::conv2d(h[0], h[1], h[2], {1, 1}, {1, 1}, 1, Act::None, nullptr), h[3], h[4],
                                        h[5], h[6], 1e-5)};
          },
          true};
}

// ConvTranspose2x (kernel 4, stride 2, padding 1): x (N,C,…), O output channels; views put
// the input in channels [1, 1+C) and the output in [2, 2+O) of wider tensors.
struct TransposeSpec {
  ocl::Shape x;
  int64_t outChannels;
  Act act;
  bool bias, views;
};

OpCase transposeCase(std::string name, const TransposeSpec& s) {
  ocl::Shape ws = {s.x[1], s.outChannels}, os = s.x;
  os[1] = s.outChannels;
  for (size_t i = 2; i < s.x.size(); ++i) {
    ws.push_back(4);
    os[i] *= 2;
  }
  const float bound = 1.f / std::sqrt(static_cast<float>(ocl::shapeCount(ws) / ws[1]));
  std::vector<Arg> in = {input(s.x), input(ws, -bound, bound)};
  if (s.bias) in.push_back(input({s.outChannels}, -0.5f, 0.5f));
  Arg out = output(os);
  if (s.views) {
    in[0].view(1, 1);
    out.view(2, 1);
  }
  auto bias = [s](const Hosts& h) { return s.bias ? h[2] : HostTensor(); };
  return {"ConvTranspose2x", std::move(name), std::move(in), {std::move(out)},
          [s, bias](DeviceIo& io) {
            using Layer = std::shared_ptr<ops::ConvTranspose2x>;
            if (!io.cache.has_value()) io.cache = std::make_shared<ops::ConvTranspose2x>(io.rt, io.host[1], bias(io.host));
            std::any_cast<Layer&>(io.cache)->forward(io.q, io.in[0], io.out[0], s.act);
          },
          [s, bias](const Hosts& h) { return Hosts{ref::convTranspose(h[0], h[1], bias(h), 2, 1, s.act)}; },
          s.outChannels < 16};
}
}  // namespace

// Sizes are chosen so that each vectorised case has blocks in the interior, blocks
// with rows (or frames) in the padding and blocks with columns in it: conv_direct
// runs different code for each.
std::vector<OpCase> convCases() {
  using P = ConvPlan::Path;
  std::vector<Spec> specs = {
      // 2-D, the planner's own choices.
      Spec({2, 3, 7, 19}, {5, 3, 3, 3}, Act::ReLU).small(),
      Spec({1, 1, 5, 3}, {1, 1, 3, 3}),
      Spec({1, 2, 17, 33}, {20, 2, 3, 3}, Act::LeakyReLU01),
      Spec({1, 48, 9, 37}, {48, 48, 3, 3}).res(),
      Spec({1, 160, 6, 21}, {24, 160, 3, 3}, Act::ReLU),
      Spec({1, 3, 23, 75}, {16, 3, 7, 7}, Act::ReLU).s(2),
      Spec({2, 5, 18, 71}, {12, 5, 3, 3}, Act::ReLU).s(2).res(),
      Spec({1, 7, 9, 13}, {9, 7, 1, 1}).s(2).small(),
      Spec({3, 9, 5, 13}, {96, 9, 1, 1}, Act::GELU),
      Spec({1, 6, 11, 21}, {10, 6, 1, 5}, Act::Sigmoid),
      Spec({1, 6, 11, 21}, {10, 6, 5, 1}, Act::Tanh),
      Spec({1, 4, 5, 37}, {3, 4, 1, 15}, Act::ReLU6),
      Spec({2, 2, 13, 17}, {2, 2, 7, 7}),
      Spec({1, 10, 12, 20}, {10, 1, 7, 7}).g(10),
      Spec({2, 19, 13, 35}, {19, 1, 7, 7}, Act::GELU).g(19).res().view(),
      Spec({1, 6, 5, 9}, {6, 1, 3, 3}, Act::ReLU).s(2).g(6).small(),
      Spec({1, 4, 7, 9}, {6, 2, 3, 3}, Act::ReLU).g(2).small(),
      Spec({1, 3, 10, 11}, {4, 3, 3, 3}).s(3).small(),
      // Channel views in and out, with and without a residual.
      Spec({2, 5, 6, 21}, {17, 5, 3, 3}, Act::ReLU).res().view().small(),
      Spec({2, 4, 7, 18}, {6, 4, 3, 3}, Act::LeakyReLU01).s(2).view(),
      Spec({2, 8, 3, 7}, {5, 8, 1, 1}).res().view().small(),
      // Forced paths and blockings: the fallback, other CPU blockings, a GPU-style plan.
      Spec({2, 5, 6, 21}, {17, 5, 3, 3}, Act::ReLU).res().view().force(plan(P::Generic, 1, 1, 1, 8)),
      Spec({1, 6, 13, 29}, {21, 6, 3, 3}).res().force(plan(P::Direct, 16, 16, 2, 4)),
      Spec({1, 6, 13, 45}, {21, 6, 3, 3}, Act::ReLU).s(2).force(plan(P::Direct, 8, 4, 4, 2, false)),
      Spec({2, 3, 11, 15}, {9, 3, 7, 7}, Act::ReLU).s(2).res().view().force(plan(P::Direct, 1, 8, 1, 16, false)),
      Spec({1, 5, 9, 23}, {5, 1, 7, 7}).g(5).force(plan(P::Depthwise, 4, 1, 2, 8)),
      // Winograd F(4×4, 3×3): whole and partial tiles, output channels that do not fill a
      // block, views, batches, chunks of frames and of tile rows, (1,3,3) and 3×3×3
      // kernels (zero frames at both ends, chunks that share frames), forced plans. On a
      // CPU driver with PoCL's local memory the 2-D layers below 228 input channels run
      // fused, the rest and the forced unfused plans in three passes.
      Spec({1, 16, 8, 16}, {16, 16, 3, 3}).small(),
      Spec({2, 20, 9, 37}, {24, 20, 3, 3}, Act::ReLU).res().view().small(),
      Spec({1, 32, 5, 7}, {17, 32, 3, 3}, Act::Sigmoid),
      Spec({1, 18, 1, 3}, {16, 18, 3, 3}),
      Spec({2, 64, 60, 64}, {64, 64, 3, 3}, Act::ReLU).res(),
      Spec({1, 64, 120, 64}, {64, 64, 3, 3}),
      Spec({1, 16, 3, 6, 10}, {16, 16, 1, 3, 3}, Act::GELU).res().view(),
      Spec({1, 16, 5, 6, 10}, {16, 16, 3, 3, 3}, Act::ReLU).res().view().small(),
      Spec({1, 48, 6, 40, 40}, {32, 48, 3, 3, 3}, Act::LeakyReLU001),
      Spec({1, 3, 7, 9}, {5, 3, 3, 3}).force(plan(P::Winograd, 16, 8, 1, 1)).small(),
      Spec({2, 20, 9, 37}, {24, 20, 3, 3}, Act::ReLU).res().view().force(plan(P::Winograd, 16, 6, 1, 1)),
      Spec({2, 5, 6, 70}, {7, 5, 3, 3}, Act::LeakyReLU01).res().view().force(fusedWinograd(6)).small(),
      Spec({1, 3, 1, 9}, {17, 3, 3, 3}).force(fusedWinograd(8)).small(),
      Spec({1, 240, 9, 21}, {20, 240, 3, 3}, Act::ReLU).res(),
      // im2col and panel products (the CPU planner's choice for one kernel row or column
      // with ≥ 16 channels on AVX2; row segments for a row): partial blocks across rows,
      // views, a residual, output channels that do not fill a block, several chunks of
      // panels, several passes over channels with chunks of row segments, column strips
      // cut at the last rows and columns, in passes and chunks, and of one row (one
      // frame), 3-D kernels folded onto rows and onto frames, and a forced plan of few
      // channels.
      Spec({1, 16, 7, 37}, {16, 16, 1, 5}, Act::ReLU).res().view().small(),
      Spec({2, 24, 9, 20}, {17, 24, 5, 1}, Act::Sigmoid),
      Spec({1, 32, 37, 21}, {16, 32, 5, 1}, Act::ReLU).res().view(),
      Spec({1, 420, 20, 144}, {16, 420, 5, 1}),
      Spec({1, 16, 1, 40}, {16, 16, 5, 1}, Act::Tanh).small(),
      Spec({1, 16, 1, 4, 40}, {16, 16, 5, 1, 1}, Act::ReLU),
      Spec({1, 20, 6, 33}, {32, 20, 1, 1}, Act::GELU).res(),
      Spec({1, 64, 40, 64}, {16, 64, 1, 15}),
      Spec({1, 160, 180, 37}, {16, 160, 1, 15}, Act::ReLU),
      Spec({1, 16, 3, 6, 40}, {16, 16, 1, 1, 15}, Act::GELU).res().view(),
      Spec({2, 16, 6, 5, 7}, {20, 16, 5, 1, 1}, Act::Tanh).small(),
      Spec({1, 3, 5, 19}, {5, 3, 1, 5}).res().force(plan(P::Gemm, 16, 6, 1, 1)).small(),
      // Stride 2 (the encoders' downsampling): odd sizes and partial blocks at row ends,
      // the padding at every edge, views and a residual, two passes over 240 channels
      // of 3×3 taps, a 1×1 one, and a forced plan of few channels.
      Spec({1, 16, 13, 37}, {24, 16, 3, 3}, Act::ReLU).s(2).res().view().small(),
      Spec({2, 20, 18, 71}, {16, 20, 3, 3}, Act::GELU).s(2),
      Spec({1, 240, 9, 140}, {17, 240, 3, 3}).s(2),
      Spec({1, 32, 11, 66}, {48, 32, 1, 1}).s(2).res(),
      Spec({1, 5, 9, 21}, {7, 5, 3, 3}).s(2).force(plan(P::Gemm, 16, 6, 1, 1)).small(),
      // 3-D: the GRU's separable kernels, the flow head's 3×3×3, a pointwise one.
      Spec({1, 5, 3, 5, 45}, {7, 5, 1, 1, 15}, Act::GELU),
      Spec({2, 8, 4, 6, 13}, {4, 8, 1, 1, 5}, Act::Sigmoid),
      Spec({1, 8, 4, 9, 10}, {4, 8, 1, 5, 1}, Act::Tanh).small(),
      Spec({1, 8, 6, 5, 7}, {4, 8, 5, 1, 1}, Act::ReLU),
      Spec({2, 3, 4, 6, 40}, {5, 3, 3, 3, 3}, Act::ReLU).view(),
      Spec({1, 7, 3, 4, 9}, {3, 7, 1, 1, 1}).res().view().small(),
      Spec({2, 6, 5, 4, 11}, {9, 6, 5, 1, 1}, Act::Sigmoid).res().view(),
      Spec({1, 4, 3, 5, 6}, {2, 4, 3, 3, 3}).res().view().force(plan(P::Generic, 1, 1, 1, 8)).small(),
      // IGEV's hourglass: 3×3×3 stride 2 (even and odd extents, frames and rows at the edges).
      Spec({1, 8, 8, 8, 40}, {16, 8, 3, 3, 3}, Act::LeakyReLU001).s(2),
      Spec({2, 3, 7, 5, 37}, {5, 3, 3, 3, 3}, Act::ReLU).s(2).view().small(),
      Spec({1, 4, 5, 6, 9}, {3, 4, 3, 3, 3}).s(2).res().force(plan(P::Generic, 1, 1, 1, 8)),
  };
  std::vector<OpCase> cases;
  for (const Spec& s : specs) cases.push_back(convCase(s.x.size() == 5 ? "Conv3d" : "Conv2d", describe(s), s));
  cases.push_back(foldCase());
  // A second layer beside a staged Winograd one, from its transformed input (the GRUs'
  // convq beside convz and convr): forced plans over partial tiles, blocks and channel
  // blocks in two chunks, one that runs apart (a fused plan), the planner's choice at
  // the size of RAFT-Stereo's 1/16 GRU, and 3×3×3 (taps over frames).
  cases.push_back(besideCase("(2,20,9,37) O24 beside c0 7 O10", Spec({2, 20, 9, 37}, {24, 20, 3, 3}, Act::Sigmoid)
                                                                     .force(plan(P::Winograd, 16, 6, 1, 1)).small(),
                             7, 10, Act::Tanh));
  cases.push_back(besideCase("(1,9,5,70) O8 fused, beside c0 4 O5",
                             Spec({1, 9, 5, 70}, {8, 9, 3, 3}, Act::ReLU).force(fusedWinograd(6)).small(), 4, 5,
                             Act::None));
  cases.push_back(besideCase("(1,256,16,32) O256 beside c0 128 O128", Spec({1, 256, 16, 32}, {256, 256, 3, 3},
                                                                          Act::Sigmoid), 128, 128, Act::None));
  cases.push_back(besideCase("(2,24,5,9,37) 3x3x3 O20 beside c0 9 O7",
                             Spec({2, 24, 5, 9, 37}, {20, 24, 3, 3, 3}, Act::ReLU)
                                 .force(plan(P::Winograd, 16, 6, 1, 1))
                                 .small(),
                             9, 7, Act::Tanh));
  // IGEV's: spx heads 2-D 64→9 with bias, hourglass 3-D 48→32, 16→8 (and one width, odd
  // channel counts, views; rows of several 8-input blocks and a partial one).
  const std::vector<TransposeSpec> transposed = {
      {{1, 64, 5, 7}, 9, Act::None, true, false},       {{2, 6, 1, 1}, 3, Act::LeakyReLU001, false, true},
      {{1, 8, 3, 4, 5}, 16, Act::LeakyReLU001, false, false}, {{1, 5, 2, 3, 17}, 11, Act::None, true, true},
      {{2, 3, 1, 1, 1}, 2, Act::ReLU, true, false},      {{1, 16, 3, 41}, 5, Act::None, true, false}};
  for (const auto& t : transposed) {
    std::string name = "x" + ocl::shapeString(t.x) + " O" + std::to_string(t.outChannels);
    if (t.act != Act::None) name += " act" + std::to_string(static_cast<int>(t.act));
    if (t.bias) name += " +bias";
    if (t.views) name += " views";
    cases.push_back(transposeCase(name, t));
  }
  return cases;
}

}  // namespace bidacl::opcheck
