// Per-call time of RAFT (one pair, 20 iterations) and RAFT-Stereo (32 iterations) at
// 256×512 and once at 720×1280, with the pool's peak device memory and where the time
// goes (device time per kernel name from the profiling events). Figures, not pass/fail;
// the weights are the deterministic ones (the work does not depend on their values).
//   bench_raft_family [--quick]   (--quick: 256×512 only)
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "net/detweights.h"
#include "net/raft/raft.h"
#include "net/raftstereo/raft_stereo.h"

using namespace bidacl;

namespace {

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

// A textured RGB image 0..255 and the same shifted by (dx, dy): something to match.
ocl::Tensor image(ocl::Runtime& rt, int h, int w, float dx, float dy) {
  std::vector<float> v(size_t(3) * h * w);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float u = x + dx, t = y + dy;
        v[(size_t(c) * h + y) * w + x] = 127.5f + 60.f * std::sin(0.13f * u + 0.07f * t + c) +
                                         60.f * std::sin(0.031f * u * (1 + 0.3f * c) - 0.05f * t);
      }
  ocl::Tensor t(rt, {1, 3, h, w});
  t.upload(rt.queue(0), v);
  return t;
}

struct KernelTime {
  double ms = 0;
  int launches = 0;
};

void printProfile(const std::vector<ocl::LaunchRecord>& launches, int top) {
  std::map<std::string, KernelTime> byName;
  double total = 0;
  for (const auto& l : launches) {
    const double ms = 1e-6 * double(l.event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                                    l.event.getProfilingInfo<CL_PROFILING_COMMAND_START>());
    auto& k = byName[l.kernel];
    k.ms += ms;
    ++k.launches;
    total += ms;
  }
  std::vector<std::pair<std::string, KernelTime>> sorted(byName.begin(), byName.end());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second.ms > b.second.ms; });
  std::printf("    device time %.1f ms in %zu launches of %zu kernels; top:\n", total, launches.size(), sorted.size());
  for (int i = 0; i < top && i < int(sorted.size()); ++i)
    std::printf("    %6.1f%% %9.1f ms %6d x  %s\n", 100.0 * sorted[i].second.ms / total, sorted[i].second.ms,
                sorted[i].second.launches, sorted[i].first.c_str());
}

// Runs `call` once to warm up (program builds), then `reps` timed runs (median wall and
// CPU time), the last one profiled.
void measure(ocl::Runtime& rt, const std::string& what, int reps, const std::function<ocl::Tensor()>& call) {
  auto& q = rt.queue(0);
  rt.pool().trim();
  call();
  q.finish();
  rt.pool().resetPeak();
  std::vector<double> wall, cpu;
  std::vector<ocl::LaunchRecord> launches;
  for (int i = 0; i < reps; ++i) {
    launches.clear();
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    {
      ocl::RecordLaunches record(&launches);
      call();
    }
    q.finish();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(1e3 * (cpuSeconds() - c0));
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  const ocl::MemoryStats m = rt.pool().stats();
  std::printf("%-44s %9.1f ms wall %9.1f ms CPU (median of %d)  peak in use %.1f MB, reserved %.1f MB\n",
              what.c_str(), wall[wall.size() / 2], cpu[cpu.size() / 2], reps, m.peakInUse / 1048576.0,
              m.peakReserved / 1048576.0);
  printProfile(launches, 8);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  ocl::Runtime rt;
  std::printf("device: %s; load average %s\n", rt.device().name.c_str(), loadAverage().c_str());
  detweights::DeterministicWeights weights;
  const checkpoint::ParamScope scope(weights);
  const net::Raft raftVolume(rt, scope, net::RaftCorrelation::Volume);
  const net::Raft raftFeatures(rt, scope, net::RaftCorrelation::Features);
  const net::RaftStereo raftStereo(rt, scope);
  auto& q = rt.queue(0);

  struct Size {
    int h, w, reps;
  };
  std::vector<Size> sizes = {{256, 512, 3}};
  if (!quick) sizes.push_back({720, 1280, 1});
  for (const Size& s : sizes) {
    const ocl::Tensor a = image(rt, s.h, s.w, 0, 0), b = image(rt, s.h, s.w, 3.5f, 1.25f);
    const std::string size = std::to_string(s.h) + "x" + std::to_string(s.w);
    if (net::Raft::volumeFits(s.h / 8, s.w / 8))
      measure(rt, "RAFT " + size + " 20 iters, volume (Auto)", s.reps, [&] { return raftVolume.forward(q, a, b, 20); });
    measure(rt, "RAFT " + size + " 20 iters, features" + std::string(net::Raft::volumeFits(s.h / 8, s.w / 8) ? "" : " (Auto)"),
            s.reps, [&] { return raftFeatures.forward(q, a, b, 20); });
    measure(rt, "RAFT-Stereo " + size + " 32 iters", s.reps, [&] { return raftStereo.forward(q, a, b, 32); });
    rt.pool().trim();
  }
  std::printf("load average %s\n", loadAverage().c_str());
  return 0;
}
