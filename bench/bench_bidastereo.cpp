// BiDAStereo on one window: wall time of each stage and the device memory the buffer
// pool held (peak of live tensors, and peak reserved from the driver, which adds the
// free lists of the other sizes). Deterministic weights, synthetic frames.
//   bench_bidastereo [T=20] [H=256] [W=512] [iters=20]
// Figures, not pass/fail.
#include <algorithm>
#include <chrono>
#include <map>
#include <string>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cl/runtime.h"
#include "net/bidastereo/cascade.h"
#include "net/bidastereo/fnet.h"
#include "net/detweights.h"
#include "net/ops/elementwise.h"

using namespace bidacl;

namespace {

double seconds(const std::chrono::steady_clock::time_point& since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double gib(size_t bytes) { return bytes / double(1u << 30); }

void memory(const char* what, ocl::Runtime& rt) {
  const ocl::MemoryStats s = rt.pool().stats();
  std::printf("  %-28s in use %.3f GiB, peak in use %.3f GiB, peak reserved %.3f GiB\n", what, gib(s.inUse),
              gib(s.peakInUse), gib(s.peakReserved));
}

// A textured frame pair stand-in: values 0..255, the right frames shifted.
ocl::Tensor frames(ocl::Runtime& rt, int t, int h, int w, int shift) {
  ocl::Tensor x(rt, {t, 3, h, w});
  std::vector<float> v(static_cast<size_t>(x.count()));
  for (size_t i = 0; i < v.size(); ++i) {
    const size_t col = i % w + shift, row = (i / w) % h;
    v[i] = static_cast<float>(((col * 7 + row * 13) ^ (col * row)) % 256);
  }
  x.upload(rt.queue(0), v);
  return x;
}

// Device time by kernel, from the profiling events of the recorded launches.
void kernelTimes(const std::vector<ocl::LaunchRecord>& launches) {
  std::map<std::string, std::pair<double, int>> byKernel;
  double total = 0;
  for (const auto& l : launches) {
    const double s = (l.event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                      l.event.getProfilingInfo<CL_PROFILING_COMMAND_START>()) * 1e-9;
    byKernel[l.kernel].first += s;
    byKernel[l.kernel].second += 1;
    total += s;
  }
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [k, v] : byKernel) order.push_back({v.first, k});
  std::sort(order.rbegin(), order.rend());
  std::printf("  device time %.2f s in %zu launches:\n", total, launches.size());
  for (const auto& [s, k] : order)
    if (s > 0.01 * total) std::printf("    %-36s %7.2f s  %5.1f %%  (%d launches)\n", k.c_str(), s, 100 * s / total,
                                      byKernel[k].second);
}

}  // namespace

int main(int argc, char** argv) {
  const int T = argc > 1 ? std::atoi(argv[1]) : 20, H = argc > 2 ? std::atoi(argv[2]) : 256,
            W = argc > 3 ? std::atoi(argv[3]) : 512, iters = argc > 4 ? std::atoi(argv[4]) : 20;
  ocl::Runtime rt;
  auto& q = rt.queue(0);
  std::printf("device: %s\nBiDAStereo T=%d, %dx%d, %d iterations (flows: zero)\n", rt.device().name.c_str(), T, H, W,
              iters);

  detweights::DeterministicWeights source;
  const checkpoint::ParamScope root(source);
  const net::Fnet fnet(rt, root.sub("fnet"));
  const net::Cascade cascade(rt, root);
  memory("weights", rt);

  const ocl::Tensor left = frames(rt, T, H, W, 0), right = frames(rt, T, H, W, 5);
  ocl::Tensor flowsForward, flowsBackward;
  if (T > 1) {
    flowsForward = ocl::Tensor(rt, {T - 1, 2, H / 4, W / 4});
    flowsBackward = ocl::Tensor(rt, flowsForward.shape());
    ops::fill(q, flowsForward, 0.f);
    ops::fill(q, flowsBackward, 0.f);
  }
  q.finish();
  rt.pool().resetPeak();

  auto start = std::chrono::steady_clock::now();
  const ocl::Tensor lf = fnet.forward(q, left), rf = fnet.forward(q, right);
  q.finish();
  const double tFnet = seconds(start);
  std::vector<ocl::LaunchRecord> launches;
  start = std::chrono::steady_clock::now();
  ocl::Tensor out;
  {
    const ocl::RecordLaunches record(&launches);
    out = cascade.forward(q, lf, rf, flowsForward, flowsBackward, iters);
  }
  q.finish();
  const double tCascade = seconds(start);
  std::printf("  fnet (2T frames)             %.2f s\n  cascade                      %.2f s  (%.3f s per frame-iteration at 1/4)\n",
              tFnet, tCascade, tCascade / (T * (iters + iters / 8.0 + iters / 32.0)));
  memory("after the window", rt);
  kernelTimes(launches);
  return out.empty() ? 1 : 0;
}
