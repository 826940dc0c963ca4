#include "video/pipeline/network_methods.h"

#include <stdexcept>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/bidastereo/bida_stereo.h"
#include "net/igev/igev_stereo.h"
#include "net/ops/copy.h"
#include "net/ops/elementwise.h"
#include "net/raftstereo/raft_stereo.h"
#include "video/pipeline/frame_loaders.h"
#include "video/pipeline/stabilizer_stages.h"

namespace bidacl::pipeline {
namespace {

using FrameStage = std::function<ocl::Tensor(ocl::Queue&, const FrameTensors&)>;

// A per-frame method (a stereo network, or SGBM in the loader when `frame` is unset),
// optionally followed by BiDAStabilizer over the release's windows.
class StereoMethodRun : public NetworkMethodRun {
 public:
  StereoMethodRun(ocl::Runtime& rt, std::string kind, FrameStage frame, std::shared_ptr<const void> frameNetwork,
                  std::unique_ptr<net::BiDAStabilizer> stabilizer)
      : rt_(rt),
        kind_(std::move(kind)),
        frame_(std::move(frame)),
        frameNetwork_(std::move(frameNetwork)),
        stabilizer_(std::move(stabilizer)) {}
  FrameLoader loader(input::StereoSource& source) const override {
    return frame_ ? stereoFrames(source) : sgbmFrames(source);
  }
  NetworkStages stages(int frames, int height, int width, int window) const override {
    NetworkStages s;
    s.frameKind = kind_;
    if (frame_) {
      s.frame = frame_;
    } else {
      s.usesRight = false;
      s.loadsDisparity = true;
    }
    if (stabilizer_) {
      addStabilizer(s, rt_, *stabilizer_, height, width);
      s.plan = net::stabilizerWindows(frames, window);
    } else {
      s.plan = frameGroups(frames, window);
    }
    return s;
  }

 private:
  ocl::Runtime& rt_;
  std::string kind_;
  FrameStage frame_;
  std::shared_ptr<const void> frameNetwork_;  // what frame_ runs
  std::unique_ptr<net::BiDAStabilizer> stabilizer_;
};

std::unique_ptr<net::BiDAStabilizer> stabilizer(ocl::Runtime& rt, const NetworkSettings& s) {
  return loadNetwork<net::BiDAStabilizer>(rt, s.stabilizerWeights, "bidastabilizer");
}

std::unique_ptr<NetworkMethodRun> raftStereo(ocl::Runtime& rt, const NetworkSettings& s, bool stabilized) {
  std::shared_ptr<const net::RaftStereo> net = loadNetwork<net::RaftStereo>(rt, s.weights, "raftstereo");
  const int iters = s.iters;
  FrameStage frame = [net, iters](ocl::Queue& q, const FrameTensors& f) { return net->forward(q, f.left, f.right, iters); };
  return std::make_unique<StereoMethodRun>(rt, "raftstereo", frame, net, stabilized ? stabilizer(rt, s) : nullptr);
}

std::unique_ptr<NetworkMethodRun> igevStereo(ocl::Runtime& rt, const NetworkSettings& s, bool stabilized) {
  std::shared_ptr<const net::IgevStereo> net = loadNetwork<net::IgevStereo>(rt, s.weights, "igevstereo");
  const int iters = s.iters;
  // IGEV predicts positive disparity; the frame stages carry the negative x-flow, which is
  // also what the release's wrapper hands its stabilizer (it negates IGEV's output).
  FrameStage frame = [net, iters](ocl::Queue& q, const FrameTensors& f) {
    const ocl::Tensor d = net->forward(q, f.left, f.right, iters);
    ops::affine(q, d, d, -1.f);
    return d;
  };
  return std::make_unique<StereoMethodRun>(rt, "igevstereo", frame, net, stabilized ? stabilizer(rt, s) : nullptr);
}

std::unique_ptr<NetworkMethodRun> sgbmStabilizer(ocl::Runtime& rt, const NetworkSettings& s) {
  if (!s.weights.file.empty())
    throw std::invalid_argument("sgbm+stabilizer takes --stabilizer-weights only (SGBM is weight-free), got --weights " +
                                s.weights.file);
  return std::make_unique<StereoMethodRun>(rt, "sgbm", nullptr, nullptr, stabilizer(rt, s));
}

// BiDAStereo over the release's forward_batch_test windows; window 0 is one window of the
// whole sequence.
class BiDAStereoRun : public NetworkMethodRun {
 public:
  BiDAStereoRun(ocl::Runtime& rt, const NetworkSettings& s)
      : rt_(rt), net_(loadNetwork<net::BiDAStereo>(rt, s.weights, "bidastereo")), iters_(s.iters) {}
  FrameLoader loader(input::StereoSource& source) const override { return stereoFrames(source); }
  NetworkStages stages(int frames, int height, int width, int window) const override {
    NetworkStages s;
    s.windowKind = "bidastereo";
    s.featuresKind = "fnet";
    s.pairKind = "raft";
    s.emitAbsolute = true;
    s.plan = net::bidastereoWindows(frames, window == 0 ? std::max(frames, 2) : window);
    s.features = [this](ocl::Queue& q, const FrameTensors& f) { return net_->frameFeatures(q, f.left, f.right); };
    s.pair = [this](ocl::Queue& q, const FrameTensors& a, const FrameTensors& b) {
      const ocl::Tensor ra = net_->padded(q, a.right), rb = net_->padded(q, b.right);
      PairTensors p{ocl::Tensor(rt_, {1, 2, ra.dim(2) / 4, ra.dim(3) / 4}), {}};
      p.backward = ocl::Tensor(rt_, p.forward.shape());
      net_->pairFlows(q, ra, rb, p.forward, p.backward);
      return p;
    };
    s.window = [this, height, width](ocl::Queue& q, const WindowTensors& w) {
      std::vector<ocl::Tensor> left, right;
      for (const FrameTensors& f : w.frames) {
        left.push_back(f.features.items(0, 1));
        right.push_back(f.features.items(1, 1));
      }
      ocl::Tensor forward, backward;
      if (!w.pairs.empty()) {
        const ocl::Shape& p = w.pairs.front().forward.shape();
        forward = ocl::Tensor(rt_, {static_cast<int64_t>(w.pairs.size()), 2, p[2], p[3]});
        backward = ocl::Tensor(rt_, forward.shape());
        for (size_t i = 0; i < w.pairs.size(); ++i) {
          ops::copy(q, w.pairs[i].forward, forward.items(static_cast<int64_t>(i), 1));
          ops::copy(q, w.pairs[i].backward, backward.items(static_cast<int64_t>(i), 1));
        }
      }
      return net_->refine(q, net::FrameFeatures(std::move(left)), net::FrameFeatures(std::move(right)), forward,
                          backward, iters_, height, width);
    };
    return s;
  }

 private:
  ocl::Runtime& rt_;
  std::unique_ptr<net::BiDAStereo> net_;
  int iters_;
};

}  // namespace

const std::vector<NetworkMethod>& networkMethods() {
  // Per-frame methods hold 4 frames per graph: frames in flight on the queues.
  static const std::vector<NetworkMethod> all = {
      {"raftstereo", "RAFT-Stereo per frame", 32, 4, 1,
       [](ocl::Runtime& rt, const NetworkSettings& s) { return raftStereo(rt, s, false); }},
      {"raftstereo+stabilizer", "RAFT-Stereo per frame, then BiDAStabilizer", 32, 50, 3,
       [](ocl::Runtime& rt, const NetworkSettings& s) { return raftStereo(rt, s, true); }},
      {"igevstereo", "IGEV-Stereo per frame", 32, 4, 1,
       [](ocl::Runtime& rt, const NetworkSettings& s) { return igevStereo(rt, s, false); }},
      {"igevstereo+stabilizer", "IGEV-Stereo per frame, negated as the release does, then BiDAStabilizer", 32, 50, 3,
       [](ocl::Runtime& rt, const NetworkSettings& s) { return igevStereo(rt, s, true); }},
      {"sgbm+stabilizer", "SGBM per frame, its invalid pixels filled along rows with the farther valid neighbour, then BiDAStabilizer", 0, 50, 3, sgbmStabilizer},
      {"bidastereo", "BiDAStereo over windows of frames", 20, 20, 2,
       [](ocl::Runtime& rt, const NetworkSettings& s) -> std::unique_ptr<NetworkMethodRun> {
         return std::make_unique<BiDAStereoRun>(rt, s);
       },
       2},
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
