// IGEV-Stereo per frame (deterministic weights, 32 iterations) at 256×512 and 720×1280:
// wall time per frame (after a warm-up frame at the first size, which builds the
// programs; the larger size reuses them), peak device memory of the pool during the frame
// (the 8 × max_disp/4 × H/4 × W/4 cost volumes dominate it), and the kernels that take
// the most device time (profiling events of every launch of one frame). Figures only.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "cl/runtime.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"

using namespace bidacl;

namespace {
ocl::Tensor image(ocl::Runtime& rt, int64_t h, int64_t w, int shift) {
  ocl::Tensor t(rt, {1, 3, h, w});
  std::vector<float> v(static_cast<size_t>(t.count()));
  for (int64_t c = 0; c < 3; ++c)
    for (int64_t y = 0; y < h; ++y)
      for (int64_t x = 0; x < w; ++x)
        v[static_cast<size_t>((c * h + y) * w + x)] =
            static_cast<float>(((x + shift) * 7 + y * 3 + c * 50) % 256);
  t.upload(rt.queue(0), v);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const int iters = argc > 1 ? std::atoi(argv[1]) : 32;
  ocl::Runtime rt;
  auto& q = rt.queue(0);
  std::printf("device: %s, %d iterations\n", rt.device().name.c_str(), iters);
  detweights::DeterministicWeights weights;
  const net::IgevStereo model(rt, net::ParamScope(weights));
  bool warm = false;
  for (const auto [h, w] : {std::pair<int64_t, int64_t>{256, 512}, {720, 1280}}) {
    const ocl::Tensor left = image(rt, h, w, 0), right = image(rt, h, w, 9);
    if (!warm) model.forward(q, left, right, iters).download(q);
    warm = true;
    rt.pool().resetPeak();
    const size_t before = rt.pool().stats().inUse;
    std::vector<ocl::LaunchRecord> launches;
    const auto t0 = std::chrono::steady_clock::now();
    {
      ocl::RecordLaunches record(&launches);
      model.forward(q, left, right, iters).download(q);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ocl::MemoryStats mem = rt.pool().stats();
    std::map<std::string, std::pair<double, int>> byKernel;
    double device = 0;
    for (const auto& l : launches) {
      l.event.wait();
      const double t = (l.event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                        l.event.getProfilingInfo<CL_PROFILING_COMMAND_START>()) * 1e-6;
      byKernel[l.kernel].first += t;
      byKernel[l.kernel].second += 1;
      device += t;
    }
    std::printf("\n%lldx%lld: %.2f s per frame, peak device memory %.0f MB (pool peak in use, %.0f MB before the "
                "frame; peak reserved %.0f MB), %zu launches, %.2f s kernel time\n",
                static_cast<long long>(h), static_cast<long long>(w), wall, mem.peakInUse / 1e6, before / 1e6,
                mem.peakReserved / 1e6, launches.size(), device * 1e-3);
    std::vector<std::pair<double, std::string>> top;
    for (const auto& [k, v] : byKernel) top.push_back({v.first, k + " (" + std::to_string(v.second) + " launches)"});
    std::sort(top.rbegin(), top.rend());
    for (size_t i = 0; i < std::min<size_t>(top.size(), 10); ++i)
      std::printf("  %8.1f ms  %5.1f%%  %s\n", top[i].first, 100 * top[i].first / device, top[i].second.c_str());
    std::fflush(stdout);
  }
  return 0;
}
