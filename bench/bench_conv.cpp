// Convolution throughput on the networks' shapes, for every path and a few blockings,
// next to the machine's measured FP32 FMA peak. Figures only.
//   bench_conv [--quick] [--filter TEXT] [--min-seconds S]
// --quick times only the planner's choice; --filter keeps shapes whose label contains TEXT.
// Where Debian's python3-torch is installed, PyTorch's time for each shape (torch_conv.py,
// same machine, same run) is printed with the ratio to the planner's choice.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <ctime>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "net/ops/conv.h"

using namespace bidacl;
using ops::ConvPlan;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// ---- FMA peak ------------------------------------------------------------------------

#if defined(__x86_64__) || defined(__i386__)
// 16 independent accumulator chains hide the FMA latency on every recent x86 core.
__attribute__((target("avx512f"))) double fmaLoop512(long iters) {
  __m512 acc[16];
  for (int i = 0; i < 16; ++i) acc[i] = _mm512_set1_ps(0.001f * i);
  const __m512 m = _mm512_set1_ps(0.999999f), c = _mm512_set1_ps(1e-7f);
  for (long k = 0; k < iters; ++k)
    for (int i = 0; i < 16; ++i) acc[i] = _mm512_fmadd_ps(acc[i], m, c);
  __m512 s = acc[0];
  for (int i = 1; i < 16; ++i) s = _mm512_add_ps(s, acc[i]);
  return _mm512_reduce_add_ps(s);
}
__attribute__((target("avx2,fma"))) double fmaLoop256(long iters) {
  __m256 acc[16];
  for (int i = 0; i < 16; ++i) acc[i] = _mm256_set1_ps(0.001f * i);
  const __m256 m = _mm256_set1_ps(0.999999f), c = _mm256_set1_ps(1e-7f);
  for (long k = 0; k < iters; ++k)
    for (int i = 0; i < 16; ++i) acc[i] = _mm256_fmadd_ps(acc[i], m, c);
  float out[8];
  _mm256_storeu_ps(out, acc[0]);
  return out[0];
}
#endif

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Peak {
  double wall = 0, cpu = 0;  // GFLOP/s by wall time, and by each thread's own CPU time
  std::string what;
};

// An FMA loop on every hardware thread; zero without a vector FMA unit.
Peak nativePeak() {
  Peak p;
#if defined(__x86_64__) || defined(__i386__)
  const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("fma");
  if (!avx512 && !avx2) return p;
  const int lanes = avx512 ? 16 : 8;
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  const long iters = 20'000'000;
  const double perThread = 2.0 * 16 * lanes * iters * 1e-9;
  for (int rep = 0; rep < 3; ++rep) {
    std::vector<std::thread> pool;
    std::vector<double> sink(threads), cpu(threads);
    const auto t0 = Clock::now();
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const double c0 = threadCpuSeconds();
        sink[t] = avx512 ? fmaLoop512(iters) : fmaLoop256(iters);
        cpu[t] = threadCpuSeconds() - c0;
      });
    for (auto& th : pool) th.join();
    p.wall = std::max(p.wall, perThread * threads / seconds(t0, Clock::now()));
    double rate = 0;
    for (double c : cpu) rate += perThread / c;
    p.cpu = std::max(p.cpu, rate);
  }
  p.what = std::string(avx512 ? "AVX-512" : "AVX2") + " FMA loop, " + std::to_string(threads) + " threads";
#else
  p.what = "no native FMA loop for this architecture";
#endif
  return p;
}

// The same through OpenCL: a register-only FMA kernel built from source.
double openclPeak(ocl::Runtime& rt) {
  const char* src = R"CL(
__kernel void fma_peak(__global float* out, int iters) {
  float16 a0 = (float16)(get_global_id(0) * 1e-9f), a1 = a0 + 1e-3f, a2 = a0 + 2e-3f, a3 = a0 + 3e-3f,
          a4 = a0 + 4e-3f, a5 = a0 + 5e-3f, a6 = a0 + 6e-3f, a7 = a0 + 7e-3f;
  const float16 m = (float16)(0.999999f), c = (float16)(1e-7f);
  for (int k = 0; k < iters; ++k) {
    a0 = fma(a0, m, c); a1 = fma(a1, m, c); a2 = fma(a2, m, c); a3 = fma(a3, m, c);
    a4 = fma(a4, m, c); a5 = fma(a5, m, c); a6 = fma(a6, m, c); a7 = fma(a7, m, c);
  }
  float16 s = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7;
  out[get_global_id(0)] = s.s0 + s.s5 + s.sa + s.sf;
})CL";
  ::cl::Program p = rt.programs().build("fma_peak", src, "-cl-std=CL1.2");
  ::cl::Kernel k(p, "fma_peak");
  const size_t items = 256 * rt.device().computeUnits;
  ::cl::Buffer out(rt.context(), CL_MEM_READ_WRITE, items * sizeof(float));
  auto& q = rt.queue(0).queue;
  double best = 0;
  for (int iters : {1000, 200000, 200000}) {
    k.setArg(0, out);
    k.setArg(1, iters);
    const auto t0 = Clock::now();
    q.enqueueNDRangeKernel(k, ::cl::NullRange, ::cl::NDRange(items), ::cl::NDRange(4));
    q.finish();
    best = std::max(best, 2.0 * 8 * 16 * iters * items / seconds(t0, Clock::now()) * 1e-9);
  }
  return best;
}

// ---- Convolutions ----------------------------------------------------------------------

struct Shape {
  std::string label;
  ocl::Shape x, w;
  int stride = 1, groups = 1;
};

ref::HostTensor random(std::mt19937& rng, ocl::Shape s, float b) {
  ref::HostTensor t(std::move(s));
  std::uniform_real_distribution<float> u(-b, b);
  for (auto& v : t.data) v = u(rng);
  return t;
}

ConvPlan variant(ConvPlan base, int ob, int rb) {
  base.ob = ob;
  base.rb = rb;
  return base;
}

// The plans worth comparing for a layer: the planner's, other register blockings of
// the same path, and the fallback.
std::vector<ConvPlan> alternatives(const ConvPlan& chosen) {
  std::vector<ConvPlan> v{chosen};
  const auto add = [&](ConvPlan p) {
    if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
  };
  if (chosen.path == ConvPlan::Path::Direct) {
    for (auto [ob, rb] : {std::pair{16, 1}, {8, 2}, {16, 2}, {4, 4}}) add(variant(chosen, ob, rb));
  } else if (chosen.path == ConvPlan::Path::Depthwise) {
    for (int rb : {2, 4, 8, 16}) add(variant(chosen, 1, rb));
  }
  ConvPlan tiled;  // a GPU's implicit GEMM, its default tile
  tiled.path = ConvPlan::Path::Tiled;
  add(tiled);
  ConvPlan g;
  g.path = ConvPlan::Path::Generic;
  g.vw = g.ob = g.rb = 1;
  g.local = 8;
  add(g);
  return v;
}

// A layer of either rank behind one interface.
struct Layer {
  std::optional<ops::Conv2d> c2;
  std::optional<ops::Conv3d> c3;
  Layer(ocl::Runtime& rt, const Shape& s, const ref::HostTensor& w, const ref::HostTensor& b,
        std::optional<ConvPlan> plan) {
    if (s.x.size() == 5) {
      ops::Conv3dOptions o;
      o.plan = plan;
      c3.emplace(rt, w, b, o);
    } else {
      ops::Conv2dOptions o = ops::Conv2dOptions{}.stride(s.stride).grouped(s.groups);
      o.plan = plan;
      c2.emplace(rt, w, b, o);
    }
  }
  ocl::Shape out(const ocl::Shape& x) const { return c3 ? c3->outputShape(x) : c2->outputShape(x); }
  ConvPlan plan(const ocl::Shape& x) const { return c3 ? c3->plan(x) : c2->plan(x); }
  void run(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& y) const {
    if (c3)
      c3->forward(q, x, y, ops::Act::ReLU);
    else
      c2->forward(q, x, y, ops::Act::ReLU);
  }
};

double flops(const Shape& s, const ocl::Shape& out) {
  double taps = 1;
  for (size_t i = 1; i < s.w.size(); ++i) taps *= static_cast<double>(s.w[i]);  // C/groups · kernel
  double outputs = 1;
  for (auto d : out) outputs *= static_cast<double>(d);
  return 2.0 * taps * outputs;
}

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Wall seconds per call, the fastest of the calls made until minSeconds have passed
// (at least 3; 1 for the slow fallback) after one untimed call that builds the
// program; and the process CPU seconds per call. The machine may be shared: the
// fastest call is the least disturbed one, and CPU time counts only this process's
// cycles (PoCL's worker threads are ours).
struct Timing {
  double wall, cpu;
};
Timing timeLayer(ocl::Runtime& rt, const Layer& layer, const ocl::Tensor& x, const ocl::Tensor& y, double minSeconds,
                 bool slow) {
  auto& q = rt.queue(0);
  layer.run(q, x, y);
  q.finish();
  int calls = 0;
  const auto t0 = Clock::now();
  const double c0 = cpuSeconds();
  double best = 1e30;
  do {
    const auto t1 = Clock::now();
    layer.run(q, x, y);
    q.finish();
    best = std::min(best, seconds(t1, Clock::now()));
    ++calls;
  } while (seconds(t0, Clock::now()) < minSeconds || (calls < 3 && !slow));
  return {best, (cpuSeconds() - c0) / calls};
}

double loadAverage() {
  double l = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = -1;
    std::fclose(f);
  }
  return l;
}

}  // namespace

// PyTorch's ms per call for each shape (by label), from torch_conv.py run by Debian's
// python3; empty, with a line saying why, when torch is not installed.
std::map<std::string, double> torchTimes(const std::vector<Shape>& shapes, const std::string& filter, double minSeconds) {
  std::map<std::string, double> out;
  std::string json = "[";
  for (const Shape& s : shapes) {
    if (!filter.empty() && s.label.find(filter) == std::string::npos) continue;
    const auto list = [](const ocl::Shape& v) {
      std::string t = "[";
      for (size_t i = 0; i < v.size(); ++i) t += (i ? "," : "") + std::to_string(v[i]);
      return t + "]";
    };
    json += (json.size() > 1 ? "," : "") + std::string("{\"label\":\"") + s.label + "\",\"x\":" + list(s.x) +
            ",\"w\":" + list(s.w) + ",\"stride\":" + std::to_string(s.stride) + ",\"groups\":" +
            std::to_string(s.groups) + "}";
  }
  json += "]";
  const std::string command = "/usr/bin/python3 " BIDACL_BENCH_DIR "/torch_conv.py '" + json + "' " +
                              std::to_string(minSeconds) + " 2>/dev/null";
  FILE* p = popen(command.c_str(), "r");
  char line[512];
  while (p && std::fgets(line, sizeof line, p)) {
    const char* tab = std::strchr(line, '\t');
    if (tab) out[std::string(line, static_cast<size_t>(tab - line))] = std::atof(tab + 1);
  }
  if (p) pclose(p);
  if (out.empty()) std::printf("PyTorch: not available (Debian's python3-torch), no comparison\n");
  return out;
}

int main(int argc, char** argv) {
  bool quick = false;
  std::string filter;
  double minSeconds = 0.5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    else if (!std::strcmp(argv[i], "--filter") && i + 1 < argc) filter = argv[++i];
    else if (!std::strcmp(argv[i], "--min-seconds") && i + 1 < argc) minSeconds = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_conv [--quick] [--filter TEXT] [--min-seconds S]\n");
      return 2;
    }
  }
  ocl::Runtime rt;
  std::printf("device: %s (%s, %u compute units)\n", rt.device().name.c_str(), rt.device().type.c_str(),
              rt.device().computeUnits);
  std::printf("load average before: %.2f\n", loadAverage());
  const Peak native = nativePeak();
  const double viaCl = openclPeak(rt);
  std::printf("FP32 FMA peak: %.0f GFLOP/s by wall time, %.0f by CPU time (%s); %.0f GFLOP/s (OpenCL float16 FMA "
              "kernel, wall time)\n",
              native.wall, native.cpu, native.what.c_str(), viaCl);
  const bool cpuDevice = rt.device().type == "CPU" && native.cpu > 0;
  const double peak = cpuDevice ? native.wall : viaCl, cpuPeak = cpuDevice ? native.cpu : viaCl;
  std::printf("every conv has a fused ReLU. GFLOP/s: by the fastest call's wall time, %%peak of %.0f; cpu-GF/s: by\n"
              "this process's CPU time per call spread over the %u compute units, %%peak of %.0f (what the machine\n"
              "gives when not shared)\n\n",
              peak, rt.device().computeUnits, cpuPeak);
  const std::vector<Shape> shapes = {
      {"3x3 96->48 @256x512", {1, 96, 256, 512}, {48, 96, 3, 3}},
      {"3x3 48->48 @256x512", {1, 48, 256, 512}, {48, 48, 3, 3}},
      {"3x3 48->64 @256x512", {1, 48, 256, 512}, {64, 48, 3, 3}},
      {"3x3 64->1 @256x512", {1, 64, 256, 512}, {1, 64, 3, 3}},
      {"3x3 128->256 @180x320", {1, 128, 180, 320}, {256, 128, 3, 3}},
      {"3x3 400->174 @64x128", {4, 400, 64, 128}, {174, 400, 3, 3}},
      {"7x7 s2 3->64 @256x512", {1, 3, 256, 512}, {64, 3, 7, 7}, 2},
      {"3x3 s2 64->96 @128x256", {1, 64, 128, 256}, {96, 64, 3, 3}, 2},
      {"1x1 256->256 @90x160", {1, 256, 90, 160}, {256, 256, 1, 1}},
      {"1x1 384->512 @90x160", {1, 384, 90, 160}, {512, 384, 1, 1}},
      {"dw7x7 384 @90x160", {1, 384, 90, 160}, {384, 1, 7, 7}, 1, 384},
      {"3d 1x1x15 384->128 T4 @64x128", {1, 384, 4, 64, 128}, {128, 384, 1, 1, 15}},
      {"3d 1x1x5 128->128 T4 @64x128", {1, 128, 4, 64, 128}, {128, 128, 1, 1, 5}},
      {"3d 1x5x1 384->128 T4 @64x128", {1, 384, 4, 64, 128}, {128, 384, 1, 5, 1}},
      {"3d 5x1x1 384->128 T4 @64x128", {1, 384, 4, 64, 128}, {128, 384, 5, 1, 1}},
      {"3d 3x3x3 128->256 T4 @64x128", {1, 128, 4, 64, 128}, {256, 128, 3, 3, 3}},
  };
  const std::map<std::string, double> torchMs = torchTimes(shapes, filter, minSeconds);
  std::mt19937 rng(1);
  const double cores = rt.device().computeUnits;
  std::printf("%-30s %-32s %9s %8s %7s %8s %7s\n", "shape", "path", "ms/call", "GFLOP/s", "%peak", "cpu-GF/s",
              "%peak");
  for (const Shape& s : shapes) {
    if (!filter.empty() && s.label.find(filter) == std::string::npos) continue;
    int64_t fan = 1;
    for (size_t i = 1; i < s.w.size(); ++i) fan *= s.w[i];
    const auto w = random(rng, s.w, 1.f / std::sqrt(static_cast<float>(fan))), b = random(rng, {s.w[0]}, 0.1f);
    const Layer chosenLayer(rt, s, w, b, std::nullopt);
    ocl::Tensor x(rt, s.x), y(rt, chosenLayer.out(s.x));
    x.upload(rt.queue(0), random(rng, s.x, 1.f).data);
    const ConvPlan chosen = chosenLayer.plan(s.x);
    const std::vector<ConvPlan> plans = quick ? std::vector<ConvPlan>{chosen} : alternatives(chosen);
    std::vector<ConvPlan> timed;  // as fitted to this input: a row block may shrink to another's
    double chosenMs = 0;
    for (const ConvPlan& p : plans) {
      const bool isChosen = p == chosen, slow = p.path == ConvPlan::Path::Generic;
      const Layer layer(rt, s, w, b, isChosen ? std::nullopt : std::optional<ConvPlan>(p));
      if (std::find(timed.begin(), timed.end(), layer.plan(s.x)) != timed.end()) continue;
      timed.push_back(layer.plan(s.x));
      // The fallback runs on fewer rows (its rate does not depend on the height), or
      // the big shapes would take minutes.
      ocl::Shape xs = s.x;
      const size_t hDim = xs.size() - 2;
      while (slow && flops(s, layer.out(xs)) > 2e9 && xs[hDim] > 8) xs[hDim] /= 2;
      const ocl::Tensor xv = xs == s.x ? x : x.reshaped({x.count()}).items(0, ocl::shapeCount(xs)).reshaped(xs);
      const ocl::Tensor yv = xs == s.x ? y : ocl::Tensor(rt, layer.out(xs));
      const Timing t = timeLayer(rt, layer, xv, yv, slow ? 0 : minSeconds, slow);
      const double f = flops(s, yv.shape()), g = f / t.wall * 1e-9, gc = f / (t.cpu / cores) * 1e-9;
      std::string what = layer.plan(xs).describe() + (isChosen ? " *" : "");
      if (xs != s.x) what += " (" + std::to_string(xs[hDim]) + " rows)";
      std::printf("%-30s %-32s %9.2f %8.1f %6.1f%% %8.1f %6.1f%%\n", isChosen ? s.label.c_str() : "", what.c_str(),
                  t.wall * 1e3 * static_cast<double>(s.x[hDim]) / xs[hDim], g, 100 * g / peak, gc, 100 * gc / cpuPeak);
      std::fflush(stdout);
      if (isChosen) chosenMs = t.wall * 1e3 * static_cast<double>(s.x[hDim]) / xs[hDim];
    }
    if (const auto it = torchMs.find(s.label); it != torchMs.end())
      std::printf("%-30s %-32s %9.2f %8.1f %6.1f%%   (bidacl %.2fx PyTorch's speed)\n", "", "PyTorch (CPU, same run)",
                  it->second, flops(s, chosenLayer.out(s.x)) / it->second * 1e-6,
                  100 * flops(s, chosenLayer.out(s.x)) / it->second * 1e-6 / peak, it->second / chosenMs);
  }
  std::printf("\n* = the planner's choice. load average after: %.2f\n", loadAverage());
  return 0;
}
