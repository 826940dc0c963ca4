#include "video/pipeline/stabilizer_stages.h"

#include "net/ops/copy.h"
#include "net/ops/pad.h"

namespace bidacl::pipeline {

void addStabilizer(NetworkStages& stages, ocl::Runtime& rt, const net::BiDAStabilizer& stabilizer, int height,
                   int width) {
  const ops::Padding padding = ops::inputPadderPadding(height, width, net::BiDAStabilizer::kPadDivisor);
  const int hp = height + padding.top + padding.bottom, wp = width + padding.left + padding.right;
  stages.pairKind = "searaft";
  stages.windowKind = "stabilizer";
  stages.pair = [&rt, &stabilizer, padding, hp, wp](ocl::Queue& q, const FrameTensors& a, const FrameTensors& b) {
    ocl::Tensor video(rt, {2, 3, hp, wp});
    ops::pad(q, a.left, video.items(0, 1), padding);
    ops::pad(q, b.left, video.items(1, 1), padding);
    const auto flows = stabilizer.flows(q, video);
    return PairTensors{flows.forward, flows.backward};
  };
  stages.window = [&rt, &stabilizer, padding, hp, wp, height, width](ocl::Queue& q, const WindowTensors& w) {
    const int L = static_cast<int>(w.frames.size());
    ocl::Tensor disp(rt, {L, 1, hp, wp});
    for (int l = 0; l < L; ++l) ops::pad(q, w.frames[l].disparity, disp.items(l, 1), padding);
    net::BiDAStabilizer::Flows flows{ocl::Tensor(rt, {L - 1, 2, hp, wp}), ocl::Tensor(rt, {L - 1, 2, hp, wp})};
    for (int l = 0; l + 1 < L; ++l) {
      ops::copyItems(q, w.pairs[l].forward, flows.forward.items(l, 1));
      ops::copyItems(q, w.pairs[l].backward, flows.backward.items(l, 1));
    }
    const ocl::Tensor out = stabilizer.stabilize(q, disp, flows);
    ocl::Tensor cropped(rt, {L, 1, height, width});
    ops::unpad(q, out, cropped, padding);
    return cropped;
  };
}

}  // namespace bidacl::pipeline
