#include "video/pipeline/flow_run.h"

#include <functional>
#include <memory>
#include <stdexcept>

#include "net/raft/raft.h"
#include "net/searaft/sea_raft.h"

namespace bidacl::pipeline {
namespace {

using Flow = std::function<ocl::Tensor(ocl::Queue&, const ocl::Tensor&, const ocl::Tensor&)>;

// The flow network as a function of two (1,3,H,W) frames; the function keeps it alive.
Flow flowNetwork(ocl::Runtime& rt, const FlowSettings& s) {
  if (s.method == "searaft") {
    std::shared_ptr<const net::SeaRaft> net = loadNetwork<net::SeaRaft>(rt, s.weights, "searaft");
    const int iters = s.iters ? s.iters : 4;
    return [net, iters](ocl::Queue& q, const ocl::Tensor& a, const ocl::Tensor& b) { return net->forward(q, a, b, iters); };
  }
  if (s.method == "raft") {
    std::shared_ptr<const net::Raft> net = loadNetwork<net::Raft>(rt, s.weights, "raft");
    const int iters = s.iters ? s.iters : 20;
    return [net, iters](ocl::Queue& q, const ocl::Tensor& a, const ocl::Tensor& b) { return net->forward(q, a, b, iters); };
  }
  throw std::invalid_argument("--method '" + s.method + "' is not a flow method (searaft, raft)");
}

}  // namespace

RunReport runFlow(ocl::Runtime& rt, int frames, int height, int width, const FrameLoader& load,
                  const FlowSettings& settings, const PairSink& pairs) {
  if (settings.iters < 0) throw std::invalid_argument("--iters must be at least 1, got " + std::to_string(settings.iters));
  if (frames < 2) throw std::invalid_argument("optical flow needs at least 2 frames, got " + std::to_string(frames));
  const Flow flow = flowNetwork(rt, settings);
  NetworkStages stages;
  stages.usesRight = false;
  stages.pairKind = settings.method;
  stages.plan = pairGroups(frames, 4);
  stages.pair = [flow](ocl::Queue& q, const FrameTensors& a, const FrameTensors& b) {
    return PairTensors{flow(q, b.left, a.left), flow(q, a.left, b.left)};
  };
  NetworkRunOptions o;
  o.pairs = pairs;
  return runNetwork(rt, height, width, load, stages, o);
}

}  // namespace bidacl::pipeline
