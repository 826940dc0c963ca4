#include "net/windows.h"

#include <stdexcept>
#include <string>

namespace bidacl::net {
namespace {

void requireSizes(int frames, int windowLength, const char* who) {
  if (frames < 1) throw std::invalid_argument(std::string(who) + ": a video needs at least one frame");
  if (windowLength < 2)
    throw std::invalid_argument(std::string(who) + ": the window must hold at least 2 frames, got " +
                                std::to_string(windowLength));
}

// Adds window-local frames [begin, end) of a window at `start` that are real frames
// (< frames) and not yet emitted.
void keep(Window& w, int begin, int end, int frames, std::vector<bool>& emitted) {
  for (int l = begin; l < end; ++l) {
    const int f = w.start + l;
    if (f >= frames || emitted[f]) continue;
    emitted[f] = true;
    w.emit.push_back(f);
    w.local.push_back(l);
  }
}

WindowPlan single(int frames) {
  WindowPlan plan;
  plan.frames = plan.extendedFrames = frames;
  Window w;
  w.length = frames;
  for (int f = 0; f < frames; ++f) {
    w.emit.push_back(f);
    w.local.push_back(f);
  }
  plan.windows.push_back(std::move(w));
  return plan;
}

void requireCoverage(const std::vector<bool>& emitted, const char* who) {
  for (size_t f = 0; f < emitted.size(); ++f)
    if (!emitted[f]) throw std::logic_error(std::string(who) + ": frame " + std::to_string(f) + " is in no window");
}

}  // namespace

WindowPlan stabilizerWindows(int frames, int K) {
  requireSizes(frames, K, "stabilizer windows");
  if (frames <= K) return single(frames);
  const int s = K / 2, head = (s + 1) / 2, tail = s / 2;  // ⌈s/2⌉, ⌊s/2⌋
  WindowPlan plan;
  plan.frames = plan.extendedFrames = frames;
  std::vector<bool> emitted(frames, false);
  for (int start = 0; start < frames; start += s) {
    Window w;
    w.start = start;
    w.length = std::min(K, frames - start);
    bool last = false;
    if (w.length < 3) {
      w.run = false;
      keep(w, 0, w.length, frames, emitted);
    } else if (start == 0) {
      keep(w, 0, K - head, frames, emitted);
    } else if (w.length == K) {
      keep(w, tail, K - head, frames, emitted);
    } else if (w.length >= s) {
      keep(w, tail, w.length, frames, emitted);
      last = true;
    }
    plan.windows.push_back(std::move(w));
    if (last) break;
  }
  requireCoverage(emitted, "stabilizer windows");
  return plan;
}

WindowPlan bidastereoWindows(int frames, int K) {
  requireSizes(frames, K, "BiDAStereo windows");
  if (frames <= K) return single(frames);
  const int s = K / 2, head = (s + 1) / 2, tail = s / 2;
  WindowPlan plan;
  plan.frames = frames;
  plan.extendedFrames = (frames - K) % s == 1 ? frames + 1 : frames;
  std::vector<bool> emitted(frames, false);
  for (int start = 0; start < plan.extendedFrames; start += s) {
    Window w;
    w.start = start;
    w.length = std::min(K, plan.extendedFrames - start);
    if (start == 0)
      keep(w, 0, K - head, frames, emitted);
    else if (w.length == K)
      keep(w, tail, K - head, frames, emitted);
    else if (w.length >= s)
      keep(w, tail, w.length, frames, emitted);
    // A window that provides no frame is not worth computing.
    if (!w.emit.empty()) plan.windows.push_back(std::move(w));
  }
  requireCoverage(emitted, "BiDAStereo windows");
  return plan;
}

}  // namespace bidacl::net
