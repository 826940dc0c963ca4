#include "video/pipeline/network_pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>

namespace bidacl::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

// Device nodes are handed the events of their dependencies; the stages enqueue kernels
// that take no wait list, so a barrier holds them back until those have completed.
void waitFor(ocl::Queue& q, const ocl::Events& wait) {
  if (wait.empty()) return;
  ocl::check(q.queue.enqueueBarrierWithWaitList(&wait), "clEnqueueBarrierWithWaitList");
}

void requireShape(const ref::HostTensor& t, const ocl::Shape& shape, const char* what, int frame) {
  if (t.shape != shape)
    throw std::invalid_argument("frame " + std::to_string(frame) + ": the " + what + " is " + ocl::shapeString(t.shape) +
                                ", expected " + ocl::shapeString(shape));
}

// Negative disparity on the device → positive (1, H, W) on the host (|d| when asked).
ref::HostTensor positive(ocl::Runtime& rt, const ocl::Tensor& negative, int h, int w, bool absolute) {
  ref::HostTensor d({1, h, w}, negative.download(rt.transfer()));
  for (auto& v : d.data) v = absolute ? std::abs(v) : -v;
  return d;
}

// What the steps of one run share: frames and pairs on the device from the step that
// computes them to the last window that needs them, and the left images until written.
struct Cache {
  std::map<int, std::shared_ptr<FrameTensors>> frames;
  std::map<int, std::shared_ptr<PairTensors>> pairs;
  std::mutex leftMutex;
  std::map<int, std::shared_ptr<ref::HostTensor>> lefts;

  std::shared_ptr<ref::HostTensor> takeLeft(int f) {
    std::lock_guard<std::mutex> lock(leftMutex);
    auto it = lefts.find(f);
    if (it == lefts.end()) throw std::logic_error("frame " + std::to_string(f) + " emitted twice");
    auto left = it->second;
    lefts.erase(it);
    return left;
  }
  void dropBefore(int f) {
    frames.erase(frames.begin(), frames.lower_bound(f));
    pairs.erase(pairs.begin(), pairs.lower_bound(f));
  }
};

class Runner {
 public:
  Runner(ocl::Runtime& rt, int h, int w, const FrameLoader& load, const NetworkStages& stages,
         const NetworkRunOptions& options)
      : rt_(rt), h_(h), w_(w), load_(load), stages_(stages), options_(options), frames_(stages.plan.frames) {
    const int queues = rt.queueCount();
    // With a temporal stage it keeps queue 0 to itself, the frames and pairs of the next
    // window take the others in turn.
    firstQueue_ = stages.window && queues > 1 ? 1 : 0;
    nextQueue_ = firstQueue_;
  }

  RunReport run() {
    const auto t0 = Clock::now();
    rt_.pool().resetPeak();
    RunReport report;
    report.frames = frames_;
    const auto& windows = stages_.plan.windows;
    for (size_t s = 0; s <= windows.size(); ++s) {
      ocl::Graph g(rt_);
      if (s > 0) finish(g, windows[s - 1]);
      if (s < windows.size()) prepare(g, windows[s]);
      const double offset = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      report.add(g.run(options_.hostThreads), offset);
      if (s < windows.size()) cache_.dropBefore(windows[s].start);
    }
    report.wallMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    report.peakDeviceBytes = rt_.pool().stats().peakInUse;
    report.peakDeviceReservedBytes = rt_.pool().stats().peakReserved;
    return report;
  }

 private:
  int queue() {
    const int q = nextQueue_;
    nextQueue_ = nextQueue_ + 1 < rt_.queueCount() ? nextQueue_ + 1 : firstQueue_;
    return q;
  }
  int frameOf(int windowFrame) const { return std::min(windowFrame, frames_ - 1); }

  // Reads, uploads and runs the per-frame and per-pair stages of the window's frames
  // that no earlier window had.
  void prepare(ocl::Graph& g, const net::Window& win) {
    std::map<int, int> readNode;
    for (int l = 0; l < win.length; ++l) {
      const int f = frameOf(win.start + l);
      if (cache_.frames.count(f)) continue;
      auto slot = std::make_shared<FrameTensors>();
      slot->left = ocl::Tensor(rt_, {1, 3, h_, w_});
      if (stages_.usesRight) slot->right = ocl::Tensor(rt_, {1, 3, h_, w_});
      if (stages_.loadsDisparity) slot->disparity = ocl::Tensor(rt_, {1, 1, h_, w_});
      cache_.frames[f] = slot;
      readNode[f] = g.addHost("read " + std::to_string(f), "read", {}, [this, slot, f] {
        LoadedFrame frame = load_(f);
        ocl::Queue& q = rt_.transfer();
        requireShape(frame.left, {3, h_, w_}, "left image", f);
        slot->left.upload(q, frame.left.data);
        if (stages_.usesRight) {
          requireShape(frame.right, {3, h_, w_}, "right image", f);
          slot->right.upload(q, frame.right.data);
        }
        if (stages_.loadsDisparity) {
          requireShape(frame.disparity, {1, h_, w_}, "disparity", f);
          slot->disparity.upload(q, frame.disparity.data);
        }
        if (options_.frames) {
          std::lock_guard<std::mutex> lock(cache_.leftMutex);
          cache_.lefts[f] = std::make_shared<ref::HostTensor>(std::move(frame.left));
        }
      });
      for (const auto& [kind, stage, result] : {std::tuple{&stages_.frameKind, &stages_.frame, &FrameTensors::disparity},
                                                {&stages_.featuresKind, &stages_.features, &FrameTensors::features}})
        if (*stage)
          g.addDevice(*kind + " " + std::to_string(f), *kind, queue(), {readNode[f]},
                      [slot, stage = stage, result = result](ocl::Queue& q, const ocl::Events& wait) {
                        waitFor(q, wait);
                        (*slot).*result = (*stage)(q, *slot);
                        return ::cl::Event();
                      });
    }
    if (!stages_.pair) return;
    for (int l = 0; l + 1 < win.length; ++l) {
      const int f = win.start + l;
      if (f >= frames_) throw std::logic_error("a window with a pair stage reaches two frames past the last");
      if (cache_.pairs.count(f)) continue;
      auto slot = std::make_shared<PairTensors>();
      cache_.pairs[f] = slot;
      std::vector<int> deps;
      for (int k : {f, frameOf(f + 1)})
        if (readNode.count(k)) deps.push_back(readNode[k]);
      auto first = cache_.frames.at(f), second = cache_.frames.at(frameOf(f + 1));
      const int node = g.addDevice(stages_.pairKind + " " + std::to_string(f), stages_.pairKind, queue(), deps,
                                   [this, slot, first, second](ocl::Queue& q, const ocl::Events& wait) {
                                     waitFor(q, wait);
                                     *slot = stages_.pair(q, *first, *second);
                                     return ::cl::Event();
                                   });
      if (options_.pairs)
        g.addHost("write flow " + std::to_string(f), "write", {node}, [this, slot, f] {
          const ocl::Shape& s = slot->forward.shape();
          const ocl::Shape hw{2, s[2], s[3]};
          ref::HostTensor ahead(hw, slot->backward.download(rt_.transfer())),
              behind(hw, slot->forward.download(rt_.transfer()));
          options_.pairs(f, ahead, behind);
        });
    }
  }

  // Runs the window's temporal stage (its frames and pairs were prepared by the step
  // before) and writes the frames it provides.
  void finish(ocl::Graph& g, const net::Window& win) {
    if (stages_.window && win.run) {
      WindowTensors inputs;
      for (int l = 0; l < win.length; ++l) inputs.frames.push_back(*cache_.frames.at(frameOf(win.start + l)));
      if (stages_.pair)
        for (int l = 0; l + 1 < win.length; ++l) inputs.pairs.push_back(*cache_.pairs.at(win.start + l));
      auto out = std::make_shared<ocl::Tensor>();
      const int node = g.addDevice(stages_.windowKind + " " + std::to_string(win.start), stages_.windowKind, 0, {},
                                   [this, inputs, out, length = win.length](ocl::Queue& q, const ocl::Events&) {
                                     *out = stages_.window(q, inputs);
                                     if (out->shape() != ocl::Shape{length, 1, h_, w_})
                                       throw std::logic_error("the temporal stage returned " +
                                                              ocl::shapeString(out->shape()) + " for a window of " +
                                                              std::to_string(length) + " frames");
                                     return ::cl::Event();
                                   });
      if (!options_.frames) return;
      for (size_t i = 0; i < win.emit.size(); ++i) {
        const int f = win.emit[i], l = win.local[i];
        g.addHost("write " + std::to_string(f), "write", {node}, [this, out, f, l] {
          const auto d = positive(rt_, out->items(l, 1), h_, w_, stages_.emitAbsolute);
          options_.frames(f, *cache_.takeLeft(f), d);
        });
      }
      return;
    }
    if (!options_.frames) return;
    for (int f : win.emit) {
      auto slot = cache_.frames.at(f);
      g.addHost("write " + std::to_string(f), "write", {}, [this, slot, f] {
        const auto d = positive(rt_, slot->disparity, h_, w_, stages_.emitAbsolute);
        options_.frames(f, *cache_.takeLeft(f), d);
      });
    }
  }

  ocl::Runtime& rt_;
  const int h_, w_;
  const FrameLoader& load_;
  const NetworkStages& stages_;
  const NetworkRunOptions& options_;
  const int frames_;
  int firstQueue_ = 0, nextQueue_ = 0;
  Cache cache_;
};

}  // namespace

net::WindowPlan frameGroups(int frames, int length) {
  if (frames < 1) throw std::invalid_argument("the input holds no frames");
  if (length < 1) throw std::invalid_argument("frame groups must hold at least one frame");
  net::WindowPlan plan;
  plan.frames = plan.extendedFrames = frames;
  for (int start = 0; start < frames; start += length) {
    net::Window w;
    w.start = start;
    w.length = std::min(length, frames - start);
    w.run = false;
    for (int l = 0; l < w.length; ++l) {
      w.emit.push_back(start + l);
      w.local.push_back(l);
    }
    plan.windows.push_back(std::move(w));
  }
  return plan;
}

net::WindowPlan pairGroups(int frames, int length) {
  if (frames < 2) throw std::invalid_argument("optical flow needs at least 2 frames, the input holds " + std::to_string(frames));
  if (length < 2) throw std::invalid_argument("pair groups must hold at least 2 frames");
  net::WindowPlan plan;
  plan.frames = plan.extendedFrames = frames;
  for (int start = 0; start + 1 < frames; start += length - 1) {
    net::Window w;
    w.start = start;
    w.length = std::min(length, frames - start);
    w.run = false;
    const bool last = start + w.length == frames;
    for (int l = 0; l < w.length - (last ? 0 : 1); ++l) {
      w.emit.push_back(start + l);
      w.local.push_back(l);
    }
    plan.windows.push_back(std::move(w));
  }
  return plan;
}

RunReport runNetwork(ocl::Runtime& rt, int height, int width, const FrameLoader& load, const NetworkStages& stages,
                     const NetworkRunOptions& options) {
  const int T = stages.plan.frames;
  if (T < 1) throw std::invalid_argument("the input holds no frames");
  if ((stages.pair || stages.window) && T < 2)
    throw std::invalid_argument("this method needs at least 2 frames, the input holds " + std::to_string(T));
  bool perFrameOutputs = !stages.window;
  for (const auto& w : stages.plan.windows) perFrameOutputs |= !w.run;
  if (!stages.frame && !stages.loadsDisparity && options.frames && perFrameOutputs)
    throw std::logic_error("frames emitted without a temporal stage need a per-frame stage or loaded disparities");
  std::set<int> emitted;
  for (const auto& w : stages.plan.windows)
    for (int f : w.emit)
      if (!emitted.insert(f).second) throw std::logic_error("frame " + std::to_string(f) + " is in two windows' keep ranges");
  if (options.frames && static_cast<int>(emitted.size()) != T)
    throw std::logic_error("the window plan does not emit each of the " + std::to_string(T) + " frames");
  return Runner(rt, height, width, load, stages, options).run();
}

bool isOutOfMemory(const std::exception& e) {
  return ocl::anyInChain(e, [](const std::exception& x) {
    if (dynamic_cast<const std::bad_alloc*>(&x)) return true;
    const auto* cl = dynamic_cast<const ocl::ClError*>(&x);
    if (!cl) return false;
    const int code = cl->code();
    return code == CL_MEM_OBJECT_ALLOCATION_FAILURE || code == CL_OUT_OF_RESOURCES || code == CL_OUT_OF_HOST_MEMORY;
  });
}

}  // namespace bidacl::pipeline
