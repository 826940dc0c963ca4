#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "cl/graph.h"
#include "net/reference/host_tensor.h"

namespace bidacl::pipeline {

// Receives each finished frame: its index, the left image (3, H, W) and the positive
// disparity (1, H, W) at the processing resolution. Called from worker threads, for
// different frames concurrently and not in order.
using FrameSink = std::function<void(int index, const ref::HostTensor& left, const ref::HostTensor& disparity)>;

// What a pipeline run cost, over all the graphs it ran.
struct RunReport {
  int frames = 0;
  double wallMs = 0;
  double busyMs = 0;  // summed over graph nodes
  double overlap() const { return wallMs > 0 ? busyMs / wallMs : 0; }
  std::map<std::string, ocl::KindStats> byKind;
  size_t peakDeviceBytes = 0;          // live tensors
  size_t peakDeviceReservedBytes = 0;  // allocated from the driver: live tensors and the pool's free list
  std::vector<ocl::NodeTiming> nodes;  // every node of every graph, for traces

  // Adds one graph's timings; its node times move by the graph's start (ms since the
  // run began) so one trace shows the whole run.
  void add(ocl::GraphStats stats, double offsetMs);
};

}  // namespace bidacl::pipeline
