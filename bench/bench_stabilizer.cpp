// BiDAStabilizer on one window: peak device memory (the buffer pool's statistics) and time
// per frame of the flows (SEA-RAFT-S, both directions) and of the temporal part, with the
// kernels that take the time. Figures only.
//   bench_stabilizer [--case 720p|small|all]
// 720p: T=10 at 720×1280, run at 736×1280 as forward pads it to /32; small: T=50 at
// 256×512. Each case runs once with T=2 first
// (program builds, first-touch allocations), then measured.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/detweights.h"

using namespace bidacl;

namespace {

std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

double mb(size_t bytes) { return bytes / 1048576.0; }

// A textured scene panning by 3 px right and 1 px down per frame, and a smooth negative
// disparity that moves with it.
void scene(ocl::Runtime& rt, int64_t T, int64_t H, int64_t W, ocl::Tensor& video, ocl::Tensor& disp) {
  std::vector<float> v(T * 3 * H * W), d(T * H * W);
  for (int64_t t = 0; t < T; ++t)
    for (int64_t y = 0; y < H; ++y)
      for (int64_t x = 0; x < W; ++x) {
        const float X = float(x - 3 * t), Y = float(y - t);
        for (int c = 0; c < 3; ++c)
          v[((t * 3 + c) * H + y) * W + x] =
              127.5f + 60.f * std::sin(0.07f * X + 0.4f * c) * std::cos(0.05f * Y) + 50.f * std::sin(0.013f * X * Y / 40.f);
        d[(t * H + y) * W + x] = -(20.f + 10.f * std::sin(0.01f * X) + 5.f * std::cos(0.02f * Y));
      }
  video = ocl::Tensor(rt, {T, 3, H, W});
  disp = ocl::Tensor(rt, {T, 1, H, W});
  video.upload(rt.queue(0), v);
  disp.upload(rt.queue(0), d);
}

struct Phase {
  double wallMs = 0;
  std::map<std::string, std::pair<double, int>> kernels;  // device ms, launches
  double deviceMs() const {
    double s = 0;
    for (const auto& [k, v] : kernels) s += v.first;
    return s;
  }
};

void collect(const std::vector<ocl::LaunchRecord>& launches, Phase& p) {
  for (const auto& l : launches) {
    const double ms = (l.event.getProfilingInfo<CL_PROFILING_COMMAND_END>() -
                       l.event.getProfilingInfo<CL_PROFILING_COMMAND_START>()) * 1e-6;
    auto& k = p.kernels[l.kernel];
    k.first += ms;
    k.second += 1;
  }
}

void printTop(const char* what, const Phase& p, int units, const char* unit) {
  std::printf("  %s: %.0f ms wall, %.0f ms per %s (kernels %.0f ms device time)\n", what, p.wallMs, p.wallMs / units,
              unit, p.deviceMs());
  std::vector<std::pair<std::string, std::pair<double, int>>> sorted(p.kernels.begin(), p.kernels.end());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second.first > b.second.first; });
  const double total = p.deviceMs();
  for (size_t i = 0; i < sorted.size() && i < 8; ++i)
    std::printf("    %-36s %9.0f ms %5.1f%% %6d launches\n", sorted[i].first.c_str(), sorted[i].second.first,
                100.0 * sorted[i].second.first / total, sorted[i].second.second);
}

void run(ocl::Runtime& rt, const net::BiDAStabilizer& model, int64_t T, int64_t H, int64_t W) {
  auto& q = rt.queue(0);
  {
    ocl::Tensor video, disp;
    scene(rt, 2, H, W, video, disp);
    model.stabilize(q, disp, model.flows(q, video));
    q.finish();
  }
  ocl::Tensor video, disp;
  scene(rt, T, H, W, video, disp);
  q.finish();
  const size_t baseline = rt.pool().stats().inUse;
  rt.pool().resetPeak();

  Phase flowPhase, temporalPhase;
  std::vector<ocl::LaunchRecord> launches;
  auto t0 = std::chrono::steady_clock::now();
  net::BiDAStabilizer::Flows flows;
  {
    ocl::RecordLaunches record(&launches);
    flows = model.flows(q, video);
    q.finish();
  }
  auto t1 = std::chrono::steady_clock::now();
  flowPhase.wallMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  collect(launches, flowPhase);
  const ocl::MemoryStats afterFlows = rt.pool().stats();

  launches.clear();
  rt.pool().resetPeak();
  t0 = std::chrono::steady_clock::now();
  {
    ocl::RecordLaunches record(&launches);
    ocl::Tensor out = model.stabilize(q, disp, flows);
    q.finish();
  }
  t1 = std::chrono::steady_clock::now();
  temporalPhase.wallMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  collect(launches, temporalPhase);
  const ocl::MemoryStats afterTemporal = rt.pool().stats();

  const double set48 = mb(size_t(T) * 48 * H * W * 4);
  std::printf("\nT=%lld at %lldx%lld (load average %s)\n", (long long)T, (long long)H, (long long)W,
              loadAverage().c_str());
  std::printf("  inputs (video + disp): %.0f MB; one set of 48-channel maps for the window: %.0f MB\n", mb(baseline),
              set48);
  std::printf("  peak in use during flows: %.0f MB (flows themselves %.0f MB); during the temporal part: %.0f MB "
              "(%.2f sets of 48-ch maps above inputs + flows)\n",
              mb(afterFlows.peakInUse), mb(size_t(2) * (T - 1) * 2 * H * W * 4), mb(afterTemporal.peakInUse),
              (mb(afterTemporal.peakInUse) - mb(afterFlows.inUse)) / set48);
  std::printf("  peak reserved by the pool: %.0f MB\n", mb(std::max(afterFlows.peakReserved, afterTemporal.peakReserved)));
  printTop("flows", flowPhase, int(T), "frame");
  printTop("temporal part", temporalPhase, int(T), "frame");
  rt.pool().trim();
}

}  // namespace

int main(int argc, char** argv) {
  std::string which = "all";
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--case")) which = argv[i + 1];
  ocl::Runtime rt;
  detweights::DeterministicWeights weights;
  const net::BiDAStabilizer model(rt, checkpoint::ParamScope(weights));
  std::printf("bench_stabilizer on %s\n", rt.device().name.c_str());
  if (which == "all" || which == "small") run(rt, model, 50, 256, 512);
  if (which == "all" || which == "720p") run(rt, model, 10, 736, 1280);
  return 0;
}
