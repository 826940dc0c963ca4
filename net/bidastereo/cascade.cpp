#include "net/bidastereo/cascade.h"

#include <algorithm>
#include <stdexcept>

#include "net/bidastereo/frame_chunk.h"
#include "net/bidastereo/tfcl.h"
#include "net/ops/convex_upsample.h"
#include "net/ops/copy.h"
#include "net/ops/pool.h"
#include "net/ops/resize.h"

namespace bidacl::net {
namespace {

constexpr int kFactors[] = {4, 2, 1};  // 1/16, 1/8, 1/4

ocl::Tensor perFrame(ocl::Queue& q, const ocl::Tensor& bcthw) {
  const ocl::Shape& s = bcthw.shape();
  ocl::Tensor out(*q.runtime, {s[2], s[1], s[3], s[4]});
  ops::transposeNC(q, bcthw.reshaped({s[1], s[2], s[3], s[4]}), out);
  return out;
}

// A (T,1,4h,4w) prediction at the (T,1,H,W) of the output (itself at 1/4).
ocl::Tensor fullResolution(ocl::Queue& q, const ocl::Tensor& up, int64_t H, int64_t W) {
  if (up.dim(2) == H) return up;
  ocl::Tensor full(*q.runtime, {up.dim(0), 1, H, W});
  ops::resizeBilinear(q, up, full, true, static_cast<float>(H) / up.dim(2));
  return full;
}

ocl::Tensor resizedFlows(ocl::Queue& q, const ocl::Tensor& flows, int h, int w, int factor) {
  if (flows.empty() || factor == 1) return flows;
  ocl::Tensor out(*q.runtime, {flows.dim(0), 2, h, w});
  ops::resizeBilinear(q, flows, out, true, 1.f / factor);
  return out;
}

}  // namespace

Cascade::Cascade(ocl::Runtime& rt, const ParamScope& scope, int frameChunk)
    : update_(rt, scope.sub("update_block")), chunk_(frameChunk) {
  if (frameChunk < 1) throw std::invalid_argument("Cascade: frameChunk must be at least 1");
}

void Cascade::initContext(ocl::Queue& q, ScaleState& s, const FrameFeatures& left, int factor) const {
  ocl::Runtime& rt = *q.runtime;
  const ops::PoolParams pool = ops::PoolParams::square(factor, factor);
  const int chunk = frameChunk(chunk_, int64_t(s.h) * s.w);
  for (int t0 = 0; t0 < s.frames; t0 += chunk) {
    const int n = std::min(chunk, s.frames - t0);
    for (const auto& [c0, act, dst] : {std::tuple{0, ops::Act::Tanh, s.net()},
                                       std::tuple{kHidden, ops::Act::ReLU, s.inp()}}) {
      ocl::Tensor a(rt, {n, kHidden, left.height(), left.width()});
      ops::activation(q, left.range(q, t0, n).channels(c0, kHidden), a, act);
      if (factor > 1) {
        ocl::Tensor p(rt, ops::avgPoolShape(a.shape(), pool));
        ops::avgPool(q, a, p, pool);
        a = p;
      }
      ops::transposeNC(q, a, frameRange(dst, t0, n));
    }
  }
}

ocl::Tensor Cascade::upsampled(ocl::Queue& q, const ScaleState& s) const {
  ocl::Tensor up(*q.runtime, {s.frames, 1, 4 * s.h, 4 * s.w});
  const int chunk = frameChunk(chunk_, int64_t(s.h) * s.w);
  for (int t0 = 0; t0 < s.frames; t0 += chunk) {
    const int n = std::min(chunk, s.frames - t0);
    const ocl::Tensor mask = update_.mask(q, s, t0, n);
    ops::convexUpsample(q, s.disp.items(t0, n).channels(0, 1), mask, up.items(t0, n), 4, 4.f);
  }
  return up;
}

ocl::Tensor Cascade::forward(ocl::Queue& q, const FrameFeatures& left, const FrameFeatures& right,
                             const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward, int iters,
                             Tap tap) const {
  ocl::Runtime& rt = *q.runtime;
  if (left.channels() != 256 || left.height() % 8 || left.width() % 8)
    throw std::invalid_argument("BiDAStereo cascade: features must be (256,h,w) per frame with h, w divisible by 8, got " +
                                ocl::shapeString({left.channels(), left.height(), left.width()}));
  if (iters < 2) throw std::invalid_argument("BiDAStereo cascade: needs at least 2 iterations, got " +
                                             std::to_string(iters));
  const int frames = left.frames(), h4 = static_cast<int>(left.height()), w4 = static_cast<int>(left.width());
  TFCL tfcl(left, right, flowsForward, flowsBackward);

  // What one scale hands the next: its last upsampled disparity and its M. The rest of
  // a scale's state is gone before the next one is allocated.
  ocl::Tensor previousUp, previousM, output;
  for (const int factor : kFactors) {
    const int h = h4 / factor, w = w4 / factor;
    tfcl.setScale(q, factor);
    // Every buffer size of a scale is its own, so what the last scale freed is of no more
    // use in this window; on host-memory devices (PoCL) the pool's free list is process
    // memory.
    if (!previousM.empty()) rt.pool().trim();
    ScaleState s(rt, frames, h, w);
    s.flowsForward = resizedFlows(q, flowsForward, h, w, factor);
    s.flowsBackward = resizedFlows(q, flowsBackward, h, w, factor);
    initContext(q, s, left, factor);
    ops::fill(q, s.disp, 0.f);
    if (!previousM.empty()) {
      ops::resizeBilinear(q, previousUp, s.disp.channels(0, 1), true, static_cast<float>(h) / previousUp.dim(2));
      ops::resizeBilinear(q, previousM, s.mhs, true, 1.f);
    } else {
      const std::vector<float>& init = update_.encoder().initialHiddenState();
      for (int c = 0; c < kHiddenState; ++c) ops::fill(q, s.mhs.channels(c, 1), init[c]);
    }
    previousUp = previousM = ocl::Tensor();

    const int count = factor > 1 ? iters / 2 : iters;
    for (int itr = 0; itr < count; ++itr) {
      const ops::CorrWindow window = itr % 2 == 0 ? ops::CorrWindow::Row1x9 : ops::CorrWindow::Box3x3;
      // The golden keeps the first update_block call of each scale.
      const Tap call = itr == 0 ? tap.prefixed("update_s" + std::to_string(4 * factor) + "_") : Tap();
      call("net", [&] { return perFrame(q, s.net()); });
      call("inp", [&] { return perFrame(q, s.inp()); });
      call(q, "flow", s.disp);
      call(q, "mhs", s.hiddenState());
      const int chunk = frameChunk(chunk_, int64_t(h) * w);
      for (int t0 = 0; t0 < frames; t0 += chunk) {
        const int n = std::min(chunk, frames - t0);
        ocl::Tensor corr(rt, {n, kCorr, h, w});
        tfcl.forward(q, s.disp.items(t0, n), t0, corr, window);
        call(q, "corr", t0, corr);
        update_.motion(q, s, corr, t0);
      }
      update_.update(q, s);
      call("out_net", [&] { return perFrame(q, s.net()); });
      call("out_delta", [&] { return perFrame(q, s.delta); });
      call(q, "out_mhs", s.hiddenState());
      call("out_mask", [&] { return update_.mask(q, s, 0, frames); });
      tap("predictions", [&] { return fullResolution(q, upsampled(q, s), 4 * h4, 4 * w4); });
      if (itr == count - 1) (factor == 1 ? output : previousUp) = upsampled(q, s);
    }
    previousM = s.hiddenState();
  }
  return output;
}

}  // namespace bidacl::net
