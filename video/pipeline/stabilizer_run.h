#pragma once
#include "cl/runtime.h"
#include "video/pipeline/network_pipeline.h"
#include "video/pipeline/network_weights.h"
#include "video/pipeline/run_method.h"

namespace bidacl::pipeline {

// BiDAStabilizer alone on per-frame disparities the caller brings (bidacl stabilize,
// bidacl.stabilize from Python), over the release's windows of `window` frames (at
// least 3).
struct StabilizeSettings {
  WeightChoice weights;
  int window = 50;
};

// `load` gives frame f's left image and its NEGATIVE (1, H, W) disparity; the attempts
// receive the stabilized positive disparities. Retries out of memory as runMethod does.
RunReport runStabilizer(ocl::Runtime& rt, int frames, int height, int width, const FrameLoader& load,
                        const StabilizeSettings& settings, const RunCallbacks& callbacks);

}  // namespace bidacl::pipeline
