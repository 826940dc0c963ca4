#include "net/raftstereo/raft_stereo.h"

#include <stdexcept>

#include "net/ops/convex_upsample.h"
#include "net/ops/correlation.h"
#include "net/ops/elementwise.h"
#include "net/raft_family/input_pair.h"

namespace bidacl::net {
namespace {

constexpr int kLevels = 4, kCorrChannels = 4 * 9, kHidden = BasicMultiUpdateBlock::kHidden;

BasicEncoderConfig featureEncoder() {
  BasicEncoderConfig c;
  c.norm = NormKind::Instance;
  c.stemStride = 1;
  c.layer3Stride = 2;
  c.outputDim = 256;
  return c;
}

std::vector<ops::Conv2d> contextConvs(ocl::Runtime& rt, const ParamScope& scope) {
  std::vector<ops::Conv2d> convs;
  for (int l = 0; l < 3; ++l) {
    const ParamScope s = scope.sub(std::to_string(l));
    convs.emplace_back(rt, s.get("weight", {3 * kHidden, kHidden, 3, 3}), s.get("bias", {3 * kHidden}));
  }
  return convs;
}

}  // namespace

RaftStereo::RaftStereo(ocl::Runtime& rt, const ParamScope& scope)
    : fnet_(rt, scope.sub("fnet"), featureEncoder()),
      cnet_(rt, scope.sub("cnet"), MultiEncoderLayout::RaftStereo, NormKind::BatchEval),
      contextZqrConvs_(contextConvs(rt, scope.sub("context_zqr_convs"))),
      updateBlock_(rt, scope.sub("update_block"), kCorrChannels) {}

ocl::Tensor RaftStereo::forward(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters,
                                Tap tap) const {
  const InputPair in = inputPair(q, "RaftStereo", left, right, iters,
                                 [](int64_t h, int64_t w) { return ops::inputPadderPadding(h, w, kDivisor); });
  const ocl::Tensor& images = in.images;
  ocl::Runtime& rt = *q.runtime;

  const auto cnet = cnet_.forward(q, images.items(0, 1));
  // One image at a time (instance norm is per item, so the result is the release's
  // batched one): the full-resolution stem maps of only one image are alive at once.
  const ocl::Tensor f1 = fnet_.forward(q, images.items(0, 1)), f2 = fnet_.forward(q, images.items(1, 1));
  tap(q, "fnet_left", f1);
  tap(q, "fnet_right", f2);
  for (int l = 0; l < 3; ++l)
    for (int k = 0; k < 2; ++k) tap(q, "cnet_l" + std::to_string(l) + "_" + std::to_string(k), cnet[l][k]);

  std::array<ocl::Tensor, 3> hidden, context;
  for (int l = 0; l < 3; ++l) {
    const ocl::Tensor& init = cnet[l][0];
    hidden[l] = ocl::Tensor(rt, init.shape());
    ops::activation(q, init, hidden[l], ops::Act::Tanh);
    ocl::Tensor inp(rt, cnet[l][1].shape());
    ops::activation(q, cnet[l][1], inp, ops::Act::ReLU);
    context[l] = ocl::Tensor(rt, contextZqrConvs_[l].outputShape(inp.shape()));
    contextZqrConvs_[l].forward(q, inp, context[l]);
  }

  const ops::RowCorrPyramid pyramid = ops::rowPyramid(q, f1, f2, kLevels);
  const int64_t h4 = f1.dim(2), w4 = f1.dim(3);
  ocl::Tensor flow(rt, {1, 2, h4, w4}), corr(rt, {1, kCorrChannels, h4, w4});
  ops::fill(q, flow, 0.f);
  const auto buffers = BasicMultiUpdateBlock::Buffers::make(rt, hidden);
  for (int i = 0; i < iters; ++i) {
    ops::rowLookup(q, pyramid, flow, corr);
    updateBlock_.forward(q, hidden, buffers, context, corr, flow);
  }
  const ocl::Tensor mask = updateBlock_.upsampleMask(q, hidden[0]);
  tap(q, "flow_low", flow);
  ocl::Tensor up(rt, {1, 1, images.dim(2), images.dim(3)});
  ops::convexUpsample(q, flow.channels(0, 1), mask, up, 4, 4.f);
  return in.cropped(q, up);
}

}  // namespace bidacl::net
