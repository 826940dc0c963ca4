#include "net/bidastabilizer/bida_stabilizer.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "net/conv_params.h"
#include "net/ops/elementwise.h"
#include "net/ops/pad.h"
#include "net/ops/warp.h"
#include "net/windows.h"

namespace bidacl::net {
namespace {

// Input channels [c0, c0 + n) of a 1×1 conv's weight (out, in, 1, 1).
ref::HostTensor inputChannels(const ref::HostTensor& weight, int64_t c0, int64_t n) {
  const int64_t out = weight.dim(0), in = weight.dim(1);
  ref::HostTensor part({out, n, 1, 1});
  for (int64_t o = 0; o < out; ++o)
    for (int64_t c = 0; c < n; ++c) part.at(o * n + c) = weight.at(o * in + c0 + c);
  return part;
}

ops::Conv2d negatedConv(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int kernel) {
  ConvParams p = convParams(scope, in, out, kernel, kernel);
  p.scaleOutputs(-1.f);
  return ops::Conv2d(rt, p.weight, p.bias);
}

void requireFrames(const ocl::Tensor& t, int channels, const char* what) {
  if (t.rank() != 4 || t.dim(1) != channels || t.dim(0) < 1)
    throw std::invalid_argument(std::string("BiDAStabilizer: ") + what + " must be (T," + std::to_string(channels) +
                                ",H,W), got " + ocl::shapeString(t.shape()));
}

void requireSamePlanes(const ocl::Tensor& a, const ocl::Tensor& b, const char* what) {
  if (a.dim(0) != b.dim(0) || a.dim(2) != b.dim(2) || a.dim(3) != b.dim(3))
    throw std::invalid_argument(std::string("BiDAStabilizer: ") + what + " do not match: " +
                                ocl::shapeString(a.shape()) + " and " + ocl::shapeString(b.shape()));
}

}  // namespace

BiDAStabilizer::FusionHalves BiDAStabilizer::splitFusion(ocl::Runtime& rt, const ParamScope& scope, int channels) {
  const ConvParams p = convParams(scope, 2 * channels, channels, 1, 1);
  return {ops::Conv2d(rt, inputChannels(p.weight, 0, channels), p.bias),
          ops::Conv2d(rt, inputChannels(p.weight, channels, channels))};
}

BiDAStabilizer::BiDAStabilizer(ocl::Runtime& rt, const ParamScope& scope, CorrPath corr)
    : raft_(rt, scope.sub("raft.model"), NormKind::BatchStatistics, corr),
      featExtract_(rt, scope.sub("feat_extract"), 3, kChannels),
      backwardResblocks_(rt, scope.sub("backward_resblocks"), 2 * kChannels, kChannels),
      forwardResblocks_(rt, scope.sub("forward_resblocks"), 2 * kChannels, kChannels),
      fusion_(splitFusion(rt, scope.sub("fusion"), kChannels)),
      convHr_(loadConv2d(rt, scope.sub("conv_hr"), kChannels, 64, 3)),
      convLastNegated_(negatedConv(rt, scope.sub("conv_last"), 64, 1, 3)) {}

BiDAStabilizer::Flows BiDAStabilizer::flows(ocl::Queue& q, const ocl::Tensor& video) const {
  requireFrames(video, 3, "video");
  const int64_t T = video.dim(0), H = video.dim(2), W = video.dim(3);
  Flows f;
  if (T < 2) return f;
  ocl::Runtime& rt = video.runtime();
  f.forward = ocl::Tensor(rt, {T - 1, 2, H, W});
  f.backward = ocl::Tensor(rt, {T - 1, 2, H, W});
  // fnet normalises each image with its own statistics, so frame i's features serve both
  // pairs it is in; only two frames' features are alive at a time.
  ocl::Tensor pair = raft_.normalizedPair(q, video.items(0, 1), video.items(1, 1));
  ocl::Tensor features = raft_.features(q, pair.channels(0, 3));
  for (int64_t i = 0; i + 1 < T; ++i) {
    if (i > 0) pair = raft_.normalizedPair(q, video.items(i, 1), video.items(i + 1, 1));
    ocl::Tensor next = raft_.features(q, pair.channels(3, 3));
    raft_.flow(q, pair, features, next, kFlowIters, f.backward.items(i, 1));
    const ocl::Tensor reversed = raft_.normalizedPair(q, video.items(i + 1, 1), video.items(i, 1));
    raft_.flow(q, reversed, next, features, kFlowIters, f.forward.items(i, 1));
    features = std::move(next);
  }
  return f;
}

void BiDAStabilizer::featureInput(ocl::Queue& q, const ocl::Tensor& disp, const Flows& flows, int64_t i,
                                  const ocl::Tensor& x3) const {
  const int64_t T = disp.dim(0);
  if (i == 0) ops::copy(q, disp.items(0, 1), x3.channels(0, 1));
  else ops::warp(q, disp.items(i - 1, 1), flows.forward.items(i - 1, 1), x3.channels(0, 1));
  ops::copy(q, disp.items(i, 1), x3.channels(1, 1));
  if (i == T - 1) ops::copy(q, disp.items(i, 1), x3.channels(2, 1));
  else ops::warp(q, disp.items(i + 1, 1), flows.backward.items(i, 1), x3.channels(2, 1));
  ops::affine(q, x3, x3, -1.f);  // D = −disp; the alignment is linear, so A(−d) = −A(d)
}

void BiDAStabilizer::head(ocl::Queue& q, const ocl::Tensor& hb, const ocl::Tensor& g, const ocl::Tensor& disp,
                          const ocl::Tensor& fused, const ocl::Tensor& out) const {
  ocl::Tensor hr(hb.runtime(), {1, convHr_.outChannels(), hb.dim(2), hb.dim(3)});
  fusion_.backward.forward(q, hb, fused);
  fusion_.forward.forward(q, g, fused, ops::Act::LeakyReLU01, &fused);
  convHr_.forward(q, fused, hr, ops::Act::LeakyReLU01);
  convLastNegated_.forward(q, hr, out, ops::Act::None, &disp);
}

ocl::Tensor BiDAStabilizer::stabilize(ocl::Queue& q, const ocl::Tensor& disp, const Flows& flows, Tap tap) const {
  requireFrames(disp, 1, "disp");
  const int64_t T = disp.dim(0), H = disp.dim(2), W = disp.dim(3);
  if (T > 1) {
    requireFrames(flows.forward, 2, "flows.forward");
    requireFrames(flows.backward, 2, "flows.backward");
    if (flows.forward.dim(0) != T - 1 || flows.backward.shape() != flows.forward.shape() ||
        flows.forward.dim(2) != H || flows.forward.dim(3) != W)
      throw std::invalid_argument("BiDAStabilizer: flows " + ocl::shapeString(flows.forward.shape()) + " and " +
                                  ocl::shapeString(flows.backward.shape()) + " do not fit disp " +
                                  ocl::shapeString(disp.shape()) + " (T-1 flows of its size each way)");
  }
  ocl::Runtime& rt = disp.runtime();
  // One frame's [F[i] | aligned state]: the recurrences' 96-channel input, written in place.
  ocl::Tensor x3(rt, {1, 3, H, W}), x96(rt, {1, 2 * kChannels, H, W});
  const ocl::Tensor features = x96.channels(0, kChannels), aligned = x96.channels(kChannels, kChannels);
  auto extract = [&](int64_t i) {
    featureInput(q, disp, flows, i, x3);
    featExtract_.forward(q, x3, features);
  };

  std::vector<ocl::Tensor> hb(T);
  for (int64_t i = T - 1; i >= 0; --i) {
    extract(i);
    if (i == T - 1) ops::fill(q, aligned, 0.f);
    else ops::warp(q, hb[i + 1], flows.backward.items(i, 1), aligned);
    hb[i] = ocl::Tensor(rt, {1, kChannels, H, W});
    backwardResblocks_.forward(q, x96, hb[i]);
    tap(q, "feat_extract_input", i, x3);
    tap(q, "feat_extract_output", i, features);
    tap(q, "backward_states", i, hb[i]);
  }

  // F[0], the backward pass's last, is still in features.
  ocl::Tensor out(rt, {T, 1, H, W}), g;
  for (int64_t i = 0; i < T; ++i) {
    if (i > 0) extract(i);
    if (i == 0) ops::fill(q, aligned, 0.f);
    else ops::warp(q, g, flows.forward.items(i - 1, 1), aligned);
    g = ocl::Tensor(rt, {1, kChannels, H, W});
    forwardResblocks_.forward(q, x96, g);
    tap(q, "forward_states", i, g);
    head(q, hb[i], g, disp.items(i, 1), features, out.items(i, 1));  // x96 is free until the next frame
    hb[i] = ocl::Tensor();
  }
  return out;
}

ocl::Tensor BiDAStabilizer::forward(ocl::Queue& q, const ocl::Tensor& video, const ocl::Tensor& disp) const {
  requireFrames(video, 3, "video");
  requireFrames(disp, 1, "disp");
  requireSamePlanes(video, disp, "video and disp");
  ocl::Runtime& rt = video.runtime();
  const ops::Padding pad = ops::inputPadderPadding(video.dim(2), video.dim(3), kPadDivisor);
  if (pad.none()) return stabilize(q, disp, flows(q, video));
  auto padded = [&](const ocl::Tensor& x) {
    ocl::Tensor p(rt, ops::paddedShape(x.shape(), pad));
    ops::pad(q, x, p, pad);
    return p;
  };
  const ocl::Tensor result = stabilize(q, padded(disp), flows(q, padded(video)));
  ocl::Tensor out(rt, disp.shape());
  ops::unpad(q, result, out, pad);
  return out;
}

ocl::Tensor BiDAStabilizer::forwardBatch(ocl::Queue& q, const ocl::Tensor& video, const ocl::Tensor& disp,
                                         int kernelSize) const {
  requireFrames(video, 3, "video");
  requireFrames(disp, 1, "disp");
  requireSamePlanes(video, disp, "video and disp");
  const WindowPlan plan = stabilizerWindows(static_cast<int>(video.dim(0)), kernelSize);
  ocl::Tensor out(video.runtime(), disp.shape());
  for (const Window& w : plan.windows) {
    // A window of fewer than 3 frames passes its disparities through, as in the release.
    const ocl::Tensor result =
        w.run ? forward(q, video.items(w.start, w.length), disp.items(w.start, w.length)) : disp.items(w.start, w.length);
    for (size_t k = 0; k < w.emit.size(); ++k) ops::copy(q, result.items(w.local[k], 1), out.items(w.emit[k], 1));
  }
  return out;
}

}  // namespace bidacl::net
