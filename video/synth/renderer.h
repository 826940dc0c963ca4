#pragma once
#include "net/reference/host_tensor.h"
#include "video/synth/photometric.h"
#include "video/synth/scene.h"

namespace bidacl::synth {

// One frame of a synthetic stereo video with its exact ground truth (all on the left
// camera's pixel grid unless said otherwise). Occlusion maps hold 1 where the pixel has
// no correspondence in the other image (hidden by a nearer surface, or outside the
// image / behind the camera), else 0.
struct RenderedFrame {
  ref::HostTensor left, right;       // (3, H, W) RGB, 0..255, not quantised
  ref::HostTensor disparity;         // (1, H, W) x_left − x_right = fx·baseline / Z, pixels (0: no surface)
  ref::HostTensor occlusionStereo;   // (1, H, W) the left pixel is not visible in the right image
  // flow(t → t+1) and flow(t → t−1) of the left camera (docs/release-conventions.md#flow-directions:
  // pixel p of frame t is at p + flow in the other frame), (2, H, W), channel 0 = x. Empty at the last
  // and the first frame respectively, like their occlusion maps.
  ref::HostTensor flowForward, flowBackward;
  ref::HostTensor occlusionForward, occlusionBackward;  // (1, H, W)
};

// Renders frame t of a `frames`-long sequence by casting one ray per pixel (no
// anti-aliasing: exact ground truth matters more). Rows are shared among `threads`
// threads (≤ 0: one per core); the result does not depend on the thread count.
RenderedFrame renderFrame(const Scene& scene, const Effects& effects, int t, int frames, int threads = 0);

}  // namespace bidacl::synth
