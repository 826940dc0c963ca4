#include "video/pipeline/classic_pipeline.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>

#include "video/classic/sgbm.h"

namespace bidacl::pipeline {
namespace {

// One frame from its SGBM to its last use: the host results (DIS flows and the sink
// need the left image) and, when filtering, their device copies.
struct Frame {
  ref::HostTensor left, disparity, valid;  // disparity: filled when filtering or asked to, raw otherwise
  ocl::Tensor img, meas, validDevice;
};
// The pair (f, f+1): flow(f+1 → f) and flow(f → f+1) on the device.
struct Pair {
  ocl::Tensor forward, backward;
};
struct PassState {
  ocl::Tensor state, conf;
};

// The frames [a, b) a chunk emits and the look-ahead [b, ext) its backward pass starts from.
struct Chunk {
  int a, b, ext;
};

class ClassicRunner {
 public:
  ClassicRunner(ocl::Runtime& rt, input::StereoSource& source, const ClassicOptions& o, const FrameSink& sink)
      : rt_(rt), source_(source), o_(o), sink_(sink), H_(source.height()), W_(source.width()) {}

  // Chunk k's filter passes and writes run in the same graph as chunk k+1's SGBM, DIS
  // and uploads, so the host matches the next frames while the device filters; frames
  // and pairs stay on the device from the graph that makes them to the last chunk that
  // needs them.
  RunReport run() {
    const int T = source_.frameCount();
    const int chunk = o_.causal ? 1 : o_.chunk;
    std::vector<Chunk> chunks;
    for (int a = 0; a < T; a += chunk) {
      const int b = std::min(a + chunk, T);
      chunks.push_back({a, b, o_.filter ? std::min(b + o_.lookahead, T) : b});
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto sinceStart = [t0] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); };
    rt_.pool().resetPeak();
    RunReport report;
    report.frames = T;
    for (size_t s = 0; s <= chunks.size(); ++s) {
      ocl::Graph g(rt_);
      if (s > 0) finish(g, chunks[s - 1]);
      if (s < chunks.size()) prepare(g, chunks[s]);
      const double offset = sinceStart();
      report.add(g.run(o_.hostThreads), offset);
      // The next graph filters chunk s, whose forward step reaches back to frame a − 1.
      if (s < chunks.size()) {
        const int keep = std::max(chunks[s].a - 1, 0);
        frames_.erase(frames_.begin(), frames_.lower_bound(keep));
        pairs_.erase(pairs_.begin(), pairs_.lower_bound(keep));
      }
    }
    report.wallMs = sinceStart();
    report.peakDeviceBytes = rt_.pool().stats().peakInUse;
    report.peakDeviceReservedBytes = rt_.pool().stats().peakReserved;
    return report;
  }

 private:
  // SGBM (and uploads) of the chunk's frames and DIS of its pairs that earlier chunks
  // did not have.
  void prepare(ocl::Graph& g, const Chunk& c) {
    const ocl::Shape one{1, 1, H_, W_}, two{1, 2, H_, W_}, three{1, 3, H_, W_};
    std::map<int, int> frameNode;
    for (int f = c.a; f < c.ext; ++f) {
      if (frames_.count(f)) continue;
      auto frame = std::make_shared<Frame>();
      if (o_.filter) {
        frame->img = ocl::Tensor(rt_, three);
        frame->meas = ocl::Tensor(rt_, one);
        frame->validDevice = ocl::Tensor(rt_, one);
      }
      frames_[f] = frame;
      frameNode[f] = g.addHost("stereo " + std::to_string(f), "sgbm", {}, [this, frame, f] {
        auto [l, r] = read(f);
        auto m = classic::sgbm(l, r);
        frame->disparity = o_.filter || o_.fillHoles ? classic::fillInvalid(m.disparity, m.valid) : std::move(m.disparity);
        frame->valid = std::move(m.valid);
        frame->left = std::move(l);
        if (!o_.filter) return;
        ocl::Queue& q = rt_.transfer();
        frame->img.upload(q, frame->left.data);
        frame->meas.upload(q, frame->disparity.data);
        frame->validDevice.upload(q, frame->valid.data);
      });
    }
    if (!o_.filter) return;
    for (int f = std::max(c.a - 1, 0); f + 1 < c.ext; ++f) {
      if (pairs_.count(f)) continue;
      auto pair = std::make_shared<Pair>();
      pair->forward = ocl::Tensor(rt_, two);
      pair->backward = ocl::Tensor(rt_, two);
      pairs_[f] = pair;
      std::vector<int> deps;
      for (int k : {f, f + 1})
        if (frameNode.count(k)) deps.push_back(frameNode[k]);
      auto first = frames_.at(f), second = frames_.at(f + 1);
      g.addHost("flow " + std::to_string(f), "flow", deps, [this, pair, first, second] {
        ocl::Queue& q = rt_.transfer();
        pair->forward.upload(q, classic::disFlow(second->left, first->left, o_.flowPreset).data);
        pair->backward.upload(q, classic::disFlow(first->left, second->left, o_.flowPreset).data);
      });
    }
  }

  // The chunk's filter passes, fusion and writes; everything they read was prepared by
  // an earlier graph.
  void finish(ocl::Graph& g, const Chunk& c) {
    if (!o_.filter) {
      for (int f = c.a; f < c.b; ++f) {
        auto frame = frames_.at(f);
        g.addHost("write " + std::to_string(f), "write", {}, [this, frame, f] {
          sink_(f, frame->left, frame->disparity);
          if (o_.confidence) o_.confidence(f, frame->valid);
        });
      }
      return;
    }
    const ocl::Shape one{1, 1, H_, W_};
    // Forward chain on queue 0, carried on from the previous chunk.
    std::map<int, PassState> fwd, bwd;
    std::map<int, int> fwdNode, bwdNode;
    int previous = -1;
    for (int f = c.a; f < c.b; ++f) {
      PassState& s = fwd[f];
      s = {ocl::Tensor(rt_, one), ocl::Tensor(rt_, one)};
      const bool first = f == 0;
      const PassState prev = f == c.a ? carried_ : fwd[f - 1];
      const ocl::Tensor prevImg = first ? ocl::Tensor() : frames_.at(f - 1)->img;
      const auto cur = frames_.at(f);
      const auto pair = first ? nullptr : pairs_.at(f - 1);
      std::vector<int> deps;
      if (previous >= 0) deps.push_back(previous);
      previous = fwdNode[f] = g.addDevice(
          "forward " + std::to_string(f), "filter forward", 0, deps, [=](ocl::Queue& q, const ocl::Events& w) {
            if (first) return filter::filterStart(q, cur->meas, cur->validDevice, s.state, s.conf, w);
            // Forward: frame f's state comes from f−1 through flow(f → f−1) = forward[f−1].
            return filter::filterStep(q, prev.state, prev.conf, prevImg, cur->img, cur->meas, cur->validDevice,
                                      pair->forward, pair->backward, s.state, s.conf, o_.params, w);
          });
    }
    // Backward chain on queue 1, from the end of the look-ahead down to a.
    previous = -1;
    for (int f = c.ext - 1; f >= c.a; --f) {
      PassState& s = bwd[f];
      s = {ocl::Tensor(rt_, one), ocl::Tensor(rt_, one)};
      const bool first = f == c.ext - 1;
      const auto cur = frames_.at(f);
      const ocl::Tensor nextImg = first ? ocl::Tensor() : frames_.at(f + 1)->img;
      const auto pair = first ? nullptr : pairs_.at(f);
      const PassState prev = first ? PassState{} : bwd[f + 1];
      std::vector<int> deps;
      if (previous >= 0) deps.push_back(previous);
      previous = bwdNode[f] = g.addDevice(
          "backward " + std::to_string(f), "filter backward", 1 % rt_.queueCount(), deps,
          [=](ocl::Queue& q, const ocl::Events& w) {
            if (first) return filter::filterStart(q, cur->meas, cur->validDevice, s.state, s.conf, w);
            // Backward: frame f's state comes from f+1 through flow(f → f+1) = backward[f].
            return filter::filterStep(q, prev.state, prev.conf, nextImg, cur->img, cur->meas, cur->validDevice,
                                      pair->backward, pair->forward, s.state, s.conf, o_.params, w);
          });
    }
    for (int f = c.a; f < c.b; ++f) {
      ocl::Tensor out(rt_, one), confidence(rt_, one);
      const PassState sf = fwd[f], sb = bwd[f];
      const auto cur = frames_.at(f);
      const int fused = g.addDevice("fuse " + std::to_string(f), "filter fuse", 2 % rt_.queueCount(),
                                    {fwdNode[f], bwdNode[f]}, [=](ocl::Queue& q, const ocl::Events& w) {
                                      return filter::filterFuse(q, sf.state, sf.conf, sb.state, sb.conf, cur->meas,
                                                                cur->validDevice, out, confidence, w);
                                    });
      g.addHost("write " + std::to_string(f), "write", {fused}, [this, out, confidence, cur, f] {
        ref::HostTensor d({1, H_, W_}, out.download(rt_.transfer()));
        sink_(f, cur->left, d);
        if (o_.confidence) o_.confidence(f, ref::HostTensor({1, H_, W_}, confidence.download(rt_.transfer())));
      });
    }
    carried_ = fwd[c.b - 1];
  }

  // Video decoders read one frame at a time.
  std::pair<ref::HostTensor, ref::HostTensor> read(int f) {
    std::lock_guard<std::mutex> lock(readMutex_);
    return source_.read(f);
  }

  ocl::Runtime& rt_;
  input::StereoSource& source_;
  const ClassicOptions& o_;
  const FrameSink& sink_;
  const int H_, W_;
  std::mutex readMutex_;
  std::map<int, std::shared_ptr<Frame>> frames_;
  std::map<int, std::shared_ptr<Pair>> pairs_;
  // The forward pass's state at the last frame of the previous chunk.
  PassState carried_;
};

}  // namespace

RunReport runClassic(ocl::Runtime& rt, input::StereoSource& source, const ClassicOptions& o, const FrameSink& sink) {
  const int T = source.frameCount();
  if (T < 1) throw std::invalid_argument("the input holds no frames");
  if (o.filter && T < 2) throw std::invalid_argument("sgbm+filter needs at least 2 frames, the input holds " + std::to_string(T));
  if (o.chunk < 1 || o.lookahead < 0) throw std::invalid_argument("chunk must be ≥ 1 and look-ahead ≥ 0");
  return ClassicRunner(rt, source, o, sink).run();
}

}  // namespace bidacl::pipeline
