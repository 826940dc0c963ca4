#pragma once
#include <functional>
#include <string>

#include "cl/graph.h"
#include "net/reference/host_tensor.h"
#include "net/windows.h"
#include "video/pipeline/run_report.h"

namespace bidacl::pipeline {

// One frame as the host reads it: left and right (3, H, W) RGB 0..255, and for methods
// that bring their own per-frame disparity (SGBM, the stabilize command) that
// disparity (1, H, W), NEGATIVE as stereo networks output it (docs/release-conventions.md#disparity-sign). Tensors a
// method does not use stay empty.
struct LoadedFrame {
  ref::HostTensor left, right, disparity;
};
// Called from worker threads, concurrently for different frames (a loader that reads a
// video decoder serialises its reads; one that runs SGBM need not).
using FrameLoader = std::function<LoadedFrame(int frame)>;

// The device side of a frame: (1, 3, H, W) images, the frame's (1, 1, H, W) NEGATIVE
// disparity once the per-frame stage has run, and what the features stage made of it.
struct FrameTensors {
  ocl::Tensor left, right, disparity, features;
};
// Flows of the pair of frames (f, f+1), in the directions of
// docs/release-conventions.md#flow-directions: forward = flow(f+1 → f), backward = flow(f → f+1), each
// (1, 2, h, w) at whatever size the temporal stage wants.
struct PairTensors {
  ocl::Tensor forward, backward;
};
// A window's frames and pairs in window order: pairs[i] joins frames[i] and frames[i+1]
// (empty without a pair stage).
struct WindowTensors {
  std::vector<FrameTensors> frames;
  std::vector<PairTensors> pairs;
};

// A method, split where the executor overlaps it. Each function enqueues its work on
// the queue it is given (its inputs are complete by then) and returns device tensors.
struct NetworkStages {
  // The node kinds the summary and the trace report ("raftstereo", "searaft", …).
  std::string frameKind = "stereo", featuresKind = "features", pairKind = "flow", windowKind = "temporal";
  // Emit |d| instead of −d: BiDAStereo's forward_batch_test returns the absolute value of
  // its signed output, where the other methods' disparity is the negated x-flow.
  bool emitAbsolute = false;
  // Which images the loader provides and the stages read.
  bool usesRight = true;
  bool loadsDisparity = false;
  // Per frame (e.g. RAFT-Stereo): the frame's NEGATIVE disparity (1, 1, H, W). Unset:
  // the loader's disparity is the frame's.
  std::function<ocl::Tensor(ocl::Queue&, const FrameTensors&)> frame;
  // Per frame, for a window stage that reads more of a frame than its images (BiDAStereo:
  // its fnet features), kept in FrameTensors::features; unset when there is none.
  std::function<ocl::Tensor(ocl::Queue&, const FrameTensors&)> features;
  // Per pair of consecutive frames (optical flow), unset when there are no pairs.
  std::function<PairTensors(ocl::Queue&, const FrameTensors& first, const FrameTensors& second)> pair;
  // Per window (the temporal stage): the NEGATIVE disparities (L, 1, H, W) of a window's
  // L frames. Unset: every frame is emitted from its per-frame disparity.
  std::function<ocl::Tensor(ocl::Queue&, const WindowTensors&)> window;
  // The windows the temporal stage runs over (net::stabilizerWindows, …). Frames of
  // windows that do not run, and every frame without a window stage, are emitted from
  // their per-frame disparity. A window may reach past the last frame (BiDAStereo's
  // appended copy): those frames repeat the last one, and the pair ending there joins
  // the last frame with itself.
  net::WindowPlan plan;
};

// Receives the flows of each pair (f, f+1) downloaded as (2, h, w): flow(f → f+1) and
// flow(f+1 → f). Called from worker threads, not in order.
using PairSink = std::function<void(int first, const ref::HostTensor& ahead, const ref::HostTensor& behind)>;

struct NetworkRunOptions {
  int hostThreads = 2;
  FrameSink frames;  // positive disparities (1, H, W); unset: nothing is emitted per frame
  PairSink pairs;    // unset: pair flows are not downloaded
};

// Windows of `length` consecutive frames that do not run a temporal stage: how a
// per-frame method's frames are grouped so device memory is bounded by the group.
net::WindowPlan frameGroups(int frames, int length);

// Windows of `length` frames overlapping by one, so that every pair of consecutive
// frames lies in one of them (the flow command's pair stage), each frame emitted once.
net::WindowPlan pairGroups(int frames, int length);

// Runs a method over frames [0, plan.frames). Window k's temporal stage runs in the
// same graph as window k+1's reading, per-frame and per-pair work (a frame or pair two
// windows share is computed once), with each frame's and pair's node on the next queue
// in turn and its host work on the workers; so device memory holds at most two
// windows' frames. A failure names the node (and, through the loader, the file).
RunReport runNetwork(ocl::Runtime& rt, int height, int width, const FrameLoader& load, const NetworkStages& stages,
                     const NetworkRunOptions& options);

// Whether an exception, or one nested inside it (a graph node's NodeError), is the
// device (or the pool's --max-memory budget) running out of memory, which a smaller
// window may avoid: a ClError with an out-of-memory code, or std::bad_alloc.
bool isOutOfMemory(const std::exception& e);

}  // namespace bidacl::pipeline
