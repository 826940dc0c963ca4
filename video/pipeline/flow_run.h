#pragma once
#include <string>

#include "cl/runtime.h"
#include "video/pipeline/network_pipeline.h"
#include "video/pipeline/network_weights.h"

namespace bidacl::pipeline {

// The flow networks of `bidacl flow` (and bidacl.flow from Python).
struct FlowSettings {
  std::string method = "searaft";  // searaft (SEA-RAFT-S) or raft (RAFT large)
  WeightChoice weights;
  int iters = 0;  // 0: the method's default, 4 for searaft and 20 for raft
};

// The optical flow of every pair of consecutive frames in both directions: `pairs`
// receives (f, flow f → f+1, flow f+1 → f), each (2, H, W), from worker threads and not
// in order. `load` gives the left images. Throws naming the method or checkpoint at
// fault, or when there are fewer than 2 frames.
RunReport runFlow(ocl::Runtime& rt, int frames, int height, int width, const FrameLoader& load,
                  const FlowSettings& settings, const PairSink& pairs);

}  // namespace bidacl::pipeline
