#pragma once
#include <functional>
#include <map>
#include <string>

#include "cl/graph.h"
#include "net/reference/host_tensor.h"
#include "video/classic/dis_flow.h"
#include "video/filter/alignment_filter.h"
#include "video/input/stereo_source.h"
#include "video/pipeline/run_report.h"

namespace bidacl::pipeline {

// The weight-free methods: "sgbm" (OpenCV StereoSGBM per frame, invalid pixels 0, or
// filled as classic::fillInvalid fills them) and "sgbm+filter" (SGBM with its holes
// filled, DIS flows both ways, and the bidirectional alignment filter).
struct ClassicOptions {
  bool filter = true;
  bool fillHoles = false;  // without the filter: fill SGBM's holes as the filter's input is
  filter::FilterParams params;
  classic::DisPreset flowPreset = classic::DisPreset::Medium;
  // Frames are processed in chunks; the backward pass of a chunk starts `lookahead`
  // frames past its end (its influence decays by params.decay per frame, so the seam
  // is invisible), the forward pass runs on across chunks. Memory is bounded by
  // chunk + lookahead frames, not by the video.
  int chunk = 20;
  int lookahead = 10;
  // Causal mode for live cameras: each frame is emitted once `lookahead` later frames
  // are in (latency = lookahead frames); the backward pass restarts at every frame.
  bool causal = false;
  int hostThreads = 2;
  // When set, receives each frame's confidence (1, H, W) in [0, 1) from the filter
  // (sgbm: the SGBM validity, whose left–right check is its confidence).
  std::function<void(int index, const ref::HostTensor& confidence)> confidence;
};

RunReport runClassic(ocl::Runtime& rt, input::StereoSource& source, const ClassicOptions& options, const FrameSink& sink);

}  // namespace bidacl::pipeline
