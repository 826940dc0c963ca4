#pragma once
#include "net/bidastereo/cascade.h"
#include "net/bidastereo/fnet.h"
#include "net/raft/raft.h"

namespace bidacl::net {

// BiDAStereo (models/core/bidastereo.py): `fnet` on the left and right frames at 1/4, RAFT (`raft.model`)
// for the flows between consecutive right frames, then the coarse-to-fine cascade with
// TFCL and the 3-D update block over the whole window.
class BiDAStereo {
 public:
  static constexpr int kDivisor = 32;    // InputPadder of the release's wrapper
  static constexpr int kRaftIters = 10;  // the flows the release computes

  // frameChunk: the most frames per pass of the per-frame parts (fnet, TFCL, motion
  // encoder, masks; fewer for large frames, frame_chunk.h); it bounds their
  // temporaries, not the result.
  BiDAStereo(ocl::Runtime& rt, const ParamScope& scope, int frameChunk = 4);

  // One window: left/right (T,3,H,W) RGB 0..255 → (T,1,H,W) signed x (negative = disparity).
  // The frames are taken by value and released once the features and flows exist, so a
  // caller that moves them in frees them for the cascade. Taps (golden/bidastereo), at the
  // padded size: fnet_left, fnet_right (T,256,H/4,W/4); flows_forward, flows_backward
  // (T−1,2,H/4,W/4) as `flows` gives them; the cascade's.
  ocl::Tensor forward(ocl::Queue& q, ocl::Tensor left, ocl::Tensor right, int iters = 20, Tap tap = {}) const;
  // The release's forward_batch_test: windows of kernelSize frames (net/windows.h
  // bidastereoWindows), each frame once → (T,1,H,W) POSITIVE disparity.
  ocl::Tensor forwardBatchTest(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters = 20,
                               int kernelSize = 20) const;

  // forward's parts, for callers that compute frames and pairs separately (the
  // executor's nodes). Images are padded to /32 first (`padded`), the result is cropped
  // back (`refine`); every part gives what forward computes.
  ocl::Tensor padded(ocl::Queue& q, const ocl::Tensor& images) const;
  // One frame's (1,3,H,W) left and right images → (2,256,Hp/4,Wp/4): left, right features.
  ocl::Tensor frameFeatures(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right) const;
  // RAFT between two padded (1,3,Hp,Wp) right frames a, b at 1/4 (×0.25), into (1,2,Hp/4,Wp/4):
  // forward = flow(b → a), backward = flow(a → b).
  void pairFlows(ocl::Queue& q, const ocl::Tensor& a, const ocl::Tensor& b, const ocl::Tensor& forward,
                 const ocl::Tensor& backward) const;
  // The cascade on a window's features and flows (as `flows`), cropped to H×W → (T,1,H,W) signed.
  ocl::Tensor refine(ocl::Queue& q, const FrameFeatures& left, const FrameFeatures& right,
                     const ocl::Tensor& flowsForward, const ocl::Tensor& flowsBackward, int iters, int64_t height,
                     int64_t width, Tap tap = {}) const;

  const Fnet& fnet() const { return fnet_; }
  // RAFT flows between consecutive frames of `right` (T ≥ 2, padded), resized to 1/4
  // (×0.25): forward[i] = flow(i+1 → i), backward[i] = flow(i → i+1).
  void flows(ocl::Queue& q, const ocl::Tensor& right, ocl::Tensor& forward, ocl::Tensor& backward) const;
  const Cascade& cascade() const { return cascade_; }

 private:
  Fnet fnet_;
  Raft raft_;
  Cascade cascade_;
};

}  // namespace bidacl::net
