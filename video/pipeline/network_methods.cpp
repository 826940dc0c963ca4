#include "video/pipeline/network_methods.h"

#include <stdexcept>

#include "net/raftstereo/raft_stereo.h"
#include "video/pipeline/frame_loaders.h"

namespace bidacl::pipeline {
namespace {

using FrameStage = std::function<ocl::Tensor(ocl::Queue&, const FrameTensors&)>;

// A per-frame stereo network, its frames grouped `window` to a graph.
class StereoMethodRun : public NetworkMethodRun {
 public:
  StereoMethodRun(std::string kind, FrameStage frame, std::shared_ptr<const void> network)
      : kind_(std::move(kind)), frame_(std::move(frame)), network_(std::move(network)) {}
  FrameLoader loader(input::StereoSource& source) const override { return stereoFrames(source); }
  NetworkStages stages(int frames, int, int, int window) const override {
    NetworkStages s;
    s.frameKind = kind_;
    s.frame = frame_;
    s.plan = frameGroups(frames, window);
    return s;
  }

 private:
  std::string kind_;
  FrameStage frame_;
  std::shared_ptr<const void> network_;  // what frame_ runs
};

std::unique_ptr<NetworkMethodRun> raftStereo(ocl::Runtime& rt, const NetworkSettings& s) {
  std::shared_ptr<const net::RaftStereo> net = loadNetwork<net::RaftStereo>(rt, s.weights, "raftstereo");
  const int iters = s.iters;
  FrameStage frame = [net, iters](ocl::Queue& q, const FrameTensors& f) { return net->forward(q, f.left, f.right, iters); };
  return std::make_unique<StereoMethodRun>("raftstereo", frame, net);
}

}  // namespace

const std::vector<NetworkMethod>& networkMethods() {
  // Per-frame methods hold 4 frames per graph: frames in flight on the queues.
  static const std::vector<NetworkMethod> all = {
      {"raftstereo", "RAFT-Stereo per frame", 32, 4, 1, raftStereo},
  };
  return all;
}

const NetworkMethod* findNetworkMethod(const std::string& name) {
  for (const auto& m : networkMethods())
    if (name == m.name) return &m;
  return nullptr;
}

int smallerWindow(int window, int frames, int minimum) {
  const int half = (window == 0 || window > frames ? frames : window) / 2;
  return half >= minimum ? half : 0;
}

}  // namespace bidacl::pipeline
