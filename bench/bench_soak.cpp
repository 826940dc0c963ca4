// Soak: the host memory (RSS) of long runs, sampled every 50 frames, to show that it
// stays flat once the first chunks or windows are in (nothing grows with the video's
// length). A rendered loop of 40 frames is served forwards and backwards as long as the
// run asks, so the input itself takes constant memory.
// Usage: bench_soak [HxW] [--frames-classic N] [--frames-network N] [--iters N]
// Defaults: 128x256, sgbm+filter over 500 frames, raftstereo+stabilizer (deterministic
// weights, 2 iterations) over 120 frames.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "video/pipeline/classic_pipeline.h"
#include "video/pipeline/network_methods.h"
#include "video/synth/rendered_source.h"

using namespace bidacl;

namespace {

// Frame i of a long video made of a short rendered one played back and forth.
class LoopedSource : public input::StereoSource {
 public:
  LoopedSource(synth::RenderedSource& base, int frames) : base_(base), frames_(frames) {
    height_ = base.height();
    width_ = base.width();
  }
  int frameCount() const override { return frames_; }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override {
    const int n = base_.frameCount(), k = i % (2 * n - 2);
    return base_.read(k < n ? k : 2 * n - 2 - k);
  }
  std::string frameName(int i) const override { return std::to_string(i); }

 private:
  synth::RenderedSource& base_;
  int frames_;
};

double statusMegabytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  double kb = 0;
  while (in >> key) {
    if (key == field) {
      in >> kb;
      return kb / 1024;
    }
    in.ignore(1 << 10, '\n');
  }
  return -1;
}

// Samples the RSS every 50 frames delivered (in any order, from any thread), and at the
// end. Given a window, it also keeps the RSS once the first window's frames are out and
// the highest RSS after that: a windowed run must stay within two windows' memory.
class RssSampler {
 public:
  explicit RssSampler(int window = 0) : window_(window), before_(statusMegabytes("VmRSS:")) {}
  void frameDone() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++frames_;
    const bool sampled = frames_ % 50 == 0, windowed = window_ > 0 && frames_ >= window_;
    if (!sampled && !windowed) return;
    const double mb = statusMegabytes("VmRSS:");
    if (sampled) samples_.push_back({frames_, mb});
    if (frames_ == window_) firstWindow_ = mb;
    else if (windowed) peakAfter_ = std::max(peakAfter_, mb);
  }
  void print(const std::string& title) const {
    std::printf("%s\n  %8s %10s\n", title.c_str(), "frames", "RSS MB");
    for (const auto& [f, mb] : samples_) std::printf("  %8d %10.1f\n", f, mb);
    std::printf("  at the end (%d frames) %.1f MB; peak RSS (VmHWM) %.1f MB\n", frames_, statusMegabytes("VmRSS:"),
                statusMegabytes("VmHWM:"));
    if (window_ > 0 && frames_ > window_)
      std::printf("  before the run %.1f MB; after the first window (%d frames) %.1f MB; peak after it %.1f MB: "
                  "%.3fx the first window's RSS, %.3fx its growth over the start\n",
                  before_, window_, firstWindow_, peakAfter_, peakAfter_ / firstWindow_,
                  (peakAfter_ - before_) / (firstWindow_ - before_));
    std::printf("\n");
    std::fflush(stdout);
  }

 private:
  std::mutex mutex_;
  const int window_;
  const double before_;
  int frames_ = 0;
  double firstWindow_ = 0, peakAfter_ = 0;
  std::vector<std::pair<int, double>> samples_;
};

}  // namespace

int main(int argc, char** argv) {
  int h = 128, w = 256, classicFrames = 500, networkFrames = 120, iters = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frames-classic" && i + 1 < argc) classicFrames = std::stoi(argv[++i]);
    else if (a == "--frames-network" && i + 1 < argc) networkFrames = std::stoi(argv[++i]);
    else if (a == "--iters" && i + 1 < argc) iters = std::stoi(argv[++i]);
    else if (a.find('x') != std::string::npos) h = std::stoi(a), w = std::stoi(a.substr(a.find('x') + 1));
  }
  ocl::Runtime rt("");
  std::printf("device: %s, %dx%d, RSS before rendering %.1f MB\n", rt.device().name.c_str(), h, w,
              statusMegabytes("VmRSS:"));
  synth::RenderedSource rendered(h, w, 40);
  std::printf("RSS with the 40 rendered frames %.1f MB\n\n", statusMegabytes("VmRSS:"));

  if (classicFrames > 0) {
    LoopedSource source(rendered, classicFrames);
    RssSampler rss;
    pipeline::ClassicOptions o;
    o.filter = true;
    const auto r = pipeline::runClassic(rt, source, o, [&](int, const ref::HostTensor&, const ref::HostTensor&) { rss.frameDone(); });
    rss.print("sgbm+filter, " + std::to_string(r.frames) + " frames, chunk " + std::to_string(o.chunk) + ", look-ahead " +
              std::to_string(o.lookahead) + ":");
  }
  if (networkFrames > 0) {
    const auto* method = pipeline::findNetworkMethod("raftstereo+stabilizer");
    pipeline::NetworkSettings settings;
    settings.weights.deterministic = settings.stabilizerWeights.deterministic = true;
    settings.iters = iters;
    const auto built = method->build(rt, settings);
    LoopedSource source(rendered, networkFrames);
    RssSampler rss(method->defaultWindow);
    pipeline::NetworkRunOptions o;
    o.frames = [&](int, const ref::HostTensor&, const ref::HostTensor&) { rss.frameDone(); };
    const auto r = pipeline::runNetwork(rt, h, w, built->loader(source),
                                        built->stages(networkFrames, h, w, method->defaultWindow), o);
    rss.print("raftstereo+stabilizer (deterministic weights, " + std::to_string(iters) + " iterations), " +
              std::to_string(r.frames) + " frames, window " + std::to_string(method->defaultWindow) + ":");
  }
  return 0;
}
