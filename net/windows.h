#pragma once
#include <vector>

namespace bidacl::net {

// How the release cuts a long video into overlapping windows and which frames of each
// window it keeps (docs/release-conventions.md#stabilizer-windows for
// BiDAStabilizer.forward_batch, #bidastereo-windows for BiDAStereo.forward_batch_test). bidacl runs the
// same windows, so the kept frames get the release's numbers, but emits every frame exactly once:
// - where the release emits a frame twice (odd K: consecutive keep ranges overlap by
//   one; the stabilizer's pass-through of a window of fewer than 3 frames that starts
//   inside frames already kept), the first window that keeps it provides it;
// - BiDAStereo's appended copy of the last frame is computed (it changes the last
//   window's input) but not emitted.
struct Window {
  int start = 0;       // first frame of the window in the (possibly extended) video
  int length = 0;
  bool run = true;     // false: the release passes these frames through unprocessed
  // Frames this window provides, as video frame indices (each appears in one window).
  std::vector<int> emit;
  // The window-local index of each emitted frame.
  std::vector<int> local;
};

struct WindowPlan {
  int frames = 0;          // T
  int extendedFrames = 0;  // T, or T + 1 when the last frame is appended once more
  std::vector<Window> windows;
};

// K = the window length (kernel_size); T ≤ K gives one window.
WindowPlan stabilizerWindows(int frames, int windowLength);
WindowPlan bidastereoWindows(int frames, int windowLength);

}  // namespace bidacl::net
