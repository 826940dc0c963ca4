// Convolution throughput on the networks' shapes, for every path and a few blockings,
// next to the machine's measured FP32 FMA peak and memory bandwidth (a STREAM-like triad on
// the host and the same triad as an OpenCL kernel), and a few memory-bound ops. Figures only.
//   bench_conv [--quick] [--filter TEXT] [--min-seconds S] [--threads N] [--shapes FILE]
//              [--json FILE] [--no-torch]
// --quick times only the planner's choice; --filter keeps shapes whose label contains TEXT;
// --threads: host threads of the FMA loop and the triad (default: every hardware thread; on
// PoCL set POCL_MAX_PTHREAD_COUNT to the same number); --shapes: a JSON list of
// {"label", "x", "w", "stride", "groups", "padding"} instead of the built-in shapes
// (bench/compare_official writes the networks' dominant ones); --json: every figure,
// machine-readable (peaks, bandwidths, and per row FLOPs, compulsory bytes, time).
// Where Debian's python3-torch is installed (and without --no-torch), PyTorch's time for
// each shape (torch_conv.py, same machine, same run) is printed with the ratio to the
// planner's choice.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <ctime>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include <nlohmann/json.hpp>

#include "net/ops/conv.h"
#include "net/ops/elementwise.h"

using namespace bidacl;
using ops::ConvPlan;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// ---- FMA peak ------------------------------------------------------------------------

#if defined(__x86_64__) || defined(__i386__)
// Independent accumulator chains hide the FMA latency on every recent x86 core.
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
// AVX2 has 16 registers: 12 chains and the two constants fit (16 chains spill).
__attribute__((target("avx2,fma"))) double fmaLoop256(long iters) {
  __m256 acc[12];
  for (int i = 0; i < 12; ++i) acc[i] = _mm256_set1_ps(0.001f * i);
  const __m256 m = _mm256_set1_ps(0.999999f), c = _mm256_set1_ps(1e-7f);
  for (long k = 0; k < iters; ++k)
    for (int i = 0; i < 12; ++i) acc[i] = _mm256_fmadd_ps(acc[i], m, c);
  // Every chain feeds the result: returning one let the compiler drop the others, and
  // that single latency-bound chain, counted 16 times, overstated the peak by 1.6×.
  __m256 s = acc[0];
  for (int i = 1; i < 12; ++i) s = _mm256_add_ps(s, acc[i]);
  float out[8];
  _mm256_storeu_ps(out, s);
  return out[0] + out[7];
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

// An FMA loop on each of `threads` threads; zero without a vector FMA unit.
Peak nativePeak(unsigned threads) {
  Peak p;
#if defined(__x86_64__) || defined(__i386__)
  const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("fma");
  if (!avx512 && !avx2) return p;
  const int lanes = avx512 ? 16 : 8;
  const long iters = 20'000'000;
  const double perThread = 2.0 * (avx512 ? 16 : 12) * lanes * iters * 1e-9;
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

// The same through OpenCL: a register-only FMA kernel built from source, 12 chains of
// the device's native float vector (with the two constants, 14 of AVX2's 16 registers;
// more chains spill there and halve the rate).
double openclPeak(ocl::Runtime& rt) {
  const char* src = R"CL(
#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
typedef CAT(float, VW) vec;
__kernel void fma_peak(__global float* out, int iters) {
  vec a[12];
  for (int i = 0; i < 12; ++i) a[i] = (vec)(get_global_id(0) * 1e-9f + i * 1e-3f);
  const vec m = (vec)(0.999999f), c = (vec)(1e-7f);
  for (int k = 0; k < iters; ++k) {
#pragma unroll
    for (int i = 0; i < 12; ++i) a[i] = fma(a[i], m, c);
  }
  vec s = a[0];
  for (int i = 1; i < 12; ++i) s += a[i];
  out[get_global_id(0)] = s.s0 + s.s1 + s.s2 + s.s3;
})CL";
  const int vw = std::max(4u, std::min(16u, rt.device().floatVectorWidth));
  ::cl::Program p = rt.programs().build("fma_peak", src, "-cl-std=CL1.2 -DVW=" + std::to_string(vw));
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
    best = std::max(best, 2.0 * 12 * vw * iters * items / seconds(t0, Clock::now()) * 1e-9);
  }
  return best;
}

// ---- Memory bandwidth ------------------------------------------------------------------

// STREAM's triad a = b + s·c over arrays far larger than any cache (64 MiB each), split
// over `threads` threads; GB/s counting the 12 bytes per element STREAM counts, best of 5.
double hostTriad(unsigned threads) {
  const size_t n = size_t(1) << 24;
  std::vector<float> a(n), b(n, 1.f), c(n, 2.f);
  const float scalar = 3.f;
  double best = 0;
  for (int rep = 0; rep < 6; ++rep) {
    std::vector<std::thread> pool;
    const auto t0 = Clock::now();
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const size_t lo = n * t / threads, hi = n * (t + 1) / threads;
        for (size_t i = lo; i < hi; ++i) a[i] = b[i] + scalar * c[i];
      });
    for (auto& th : pool) th.join();
    if (rep > 0) best = std::max(best, 12.0 * n / seconds(t0, Clock::now()) * 1e-9);  // rep 0 touches the pages
  }
  return best;
}

// The same triad as an OpenCL kernel (float4 per work-item), on the device's queue.
double openclTriad(ocl::Runtime& rt) {
  const char* src = R"CL(
__kernel void triad(__global float4* a, __global const float4* b, __global const float4* c, float s) {
  const size_t i = get_global_id(0);
  a[i] = b[i] + s * c[i];
})CL";
  ::cl::Program p = rt.programs().build("triad", src, "-cl-std=CL1.2");
  ::cl::Kernel k(p, "triad");
  const size_t n = size_t(1) << 24, bytes = n * sizeof(float);
  ::cl::Buffer a(rt.context(), CL_MEM_READ_WRITE, bytes), b(rt.context(), CL_MEM_READ_WRITE, bytes),
      c(rt.context(), CL_MEM_READ_WRITE, bytes);
  auto& q = rt.queue(0).queue;
  q.enqueueFillBuffer(b, 1.f, 0, bytes);
  q.enqueueFillBuffer(c, 2.f, 0, bytes);
  k.setArg(0, a);
  k.setArg(1, b);
  k.setArg(2, c);
  k.setArg(3, 3.f);
  double best = 0;
  for (int rep = 0; rep < 6; ++rep) {
    q.finish();
    const auto t0 = Clock::now();
    q.enqueueNDRangeKernel(k, ::cl::NullRange, ::cl::NDRange(n / 4), ::cl::NullRange);
    q.finish();
    if (rep > 0) best = std::max(best, 12.0 * n / seconds(t0, Clock::now()) * 1e-9);
  }
  return best;
}

// ---- Convolutions ----------------------------------------------------------------------

struct Shape {
  std::string label;
  ocl::Shape x, w;
  int stride = 1, groups = 1;
  std::vector<int> padding;  // per spatial dimension; empty: k//2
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
    const bool padded = !s.padding.empty();
    if (s.x.size() == 5) {
      ops::Conv3dOptions o;
      o.stride(s.stride);
      if (padded) o.padding(s.padding[0], s.padding[1], s.padding[2]);
      o.plan = plan;
      c3.emplace(rt, w, b, o);
    } else {
      ops::Conv2dOptions o = ops::Conv2dOptions{}.stride(s.stride).grouped(s.groups);
      if (padded) o.padding(s.padding[0], s.padding[1]);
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

nlohmann::json shapeJson(const Shape& s) {
  return {{"label", s.label}, {"x", s.x}, {"w", s.w}, {"stride", s.stride}, {"groups", s.groups},
          {"padding", s.padding}};
}

std::vector<Shape> builtinShapes() {
  return {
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
}

// A --shapes file: a JSON list of {"label", "x", "w", "stride", "groups", "padding"}.
std::vector<Shape> readShapes(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("--shapes " + path + ": cannot open");
  std::vector<Shape> out;
  try {
    for (const auto& j : nlohmann::json::parse(f)) {
      Shape s{j.at("label"), j.at("x").get<ocl::Shape>(), j.at("w").get<ocl::Shape>(), j.value("stride", 1),
              j.value("groups", 1), j.value("padding", std::vector<int>{})};
      if ((s.x.size() != 4 && s.x.size() != 5) || s.w.size() != s.x.size() ||
          (!s.padding.empty() && s.padding.size() != s.x.size() - 2))
        throw std::runtime_error("shape '" + s.label + "': x and w must both be 4-D or 5-D, padding one per spatial dimension");
      out.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("--shapes " + path + ": " + e.what());
  }
  return out;
}

// One timed op: what the roofline plots (FLOPs and the bytes it must move at least:
// every input, weight and output once).
struct Row {
  std::string label, kind, plan;
  double ms, flops, bytes;
};

nlohmann::json rowJson(const Row& r) {
  return {{"label", r.label}, {"kind", r.kind}, {"plan", r.plan}, {"ms", r.ms}, {"gflop", r.flops * 1e-9},
          {"bytes", r.bytes}, {"gflops", r.flops / r.ms * 1e-6}, {"intensity", r.flops / r.bytes}};
}

struct Rates {
  double peak, cpuPeak, cores;
};

// PyTorch's ms per call for each shape (by label), from torch_conv.py run by Debian's
// python3; empty, with a line saying why, when torch is not installed.
std::map<std::string, double> torchTimes(const std::vector<Shape>& shapes, double minSeconds) {
  std::map<std::string, double> out;
  nlohmann::json list = nlohmann::json::array();
  for (const Shape& s : shapes) list.push_back(shapeJson(s));
  const std::string command = "/usr/bin/python3 " BIDACL_BENCH_DIR "/torch_conv.py '" + list.dump() + "' " +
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

// Every plan worth comparing for one shape (the planner's only with quick), one line each;
// returns the planner's choice as a roofline row.
Row benchShape(ocl::Runtime& rt, std::mt19937& rng, const Shape& s, bool quick, double minSeconds, const Rates& r) {
  int64_t fan = 1;
  for (size_t i = 1; i < s.w.size(); ++i) fan *= s.w[i];
  const auto w = random(rng, s.w, 1.f / std::sqrt(static_cast<float>(fan))), b = random(rng, {s.w[0]}, 0.1f);
  const Layer chosenLayer(rt, s, w, b, std::nullopt);
  ocl::Tensor x(rt, s.x), y(rt, chosenLayer.out(s.x));
  x.upload(rt.queue(0), random(rng, s.x, 1.f).data);
  const ConvPlan chosen = chosenLayer.plan(s.x);
  const std::vector<ConvPlan> plans = quick ? std::vector<ConvPlan>{chosen} : alternatives(chosen);
  std::vector<ConvPlan> timed;  // as fitted to this input: a row block may shrink to another's
  Row row{s.label, "conv", chosen.describe(), 0, flops(s, y.shape()),
          4.0 * double(ocl::shapeCount(s.x) + ocl::shapeCount(s.w) + s.w[0] + y.count())};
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
    const double f = flops(s, yv.shape()), g = f / t.wall * 1e-9, gc = f / (t.cpu / r.cores) * 1e-9;
    std::string what = layer.plan(xs).describe() + (isChosen ? " *" : "");
    if (xs != s.x) what += " (" + std::to_string(xs[hDim]) + " rows)";
    const double ms = t.wall * 1e3 * static_cast<double>(s.x[hDim]) / xs[hDim];
    std::printf("%-30s %-32s %9.2f %8.1f %6.1f%% %8.1f %6.1f%%\n", isChosen ? s.label.c_str() : "", what.c_str(), ms,
                g, 100 * g / r.peak, gc, 100 * gc / r.cpuPeak);
    std::fflush(stdout);
    if (isChosen) row.ms = ms;
  }
  return row;
}

// The GRU's elementwise tail and a weighted sum on the stabilizer's full-resolution maps of
// a 4-frame 256×512 window (96 MiB a tensor, beyond any cache, as the triad's arrays):
// memory-bound ops for the roofline's left side.
std::vector<Row> memoryOps(ocl::Runtime& rt, double minSeconds) {
  const ocl::Shape shape{4, 48, 256, 512};
  ocl::Tensor h(rt, shape), z(rt, shape), qv(rt, shape), out(rt, shape);
  auto& q = rt.queue(0);
  for (const ocl::Tensor* t : {&h, &z, &qv}) ops::fill(q, *t, 0.5f);
  const double n = static_cast<double>(h.count());
  struct Op {
    std::string label;
    double flopsPerElement, bytesPerElement;
    std::function<void()> run;
  };
  const std::vector<Op> opsToTime = {
      {"gruCombine 4x48ch @256x512", 3, 16, [&] { ops::gruCombine(q, h, z, qv); }},
      {"axpby 4x48ch @256x512", 3, 12, [&] { ops::axpby(q, h, z, out, 0.5f, 2.f); }},
  };
  std::vector<Row> rows;
  for (const Op& op : opsToTime) {
    op.run();
    q.finish();
    double best = 1e30;
    const auto t0 = Clock::now();
    for (int calls = 0; calls < 5 || seconds(t0, Clock::now()) < minSeconds; ++calls) {
      const auto t1 = Clock::now();
      op.run();
      q.finish();
      best = std::min(best, seconds(t1, Clock::now()));
    }
    rows.push_back({op.label, "memory", "elementwise", best * 1e3, op.flopsPerElement * n, op.bytesPerElement * n});
    std::printf("%-30s %-32s %9.2f %8.1f   (%.1f GB/s)\n", op.label.c_str(), "elementwise", best * 1e3,
                rows.back().flops / best * 1e-9, rows.back().bytes / best * 1e-9);
  }
  return rows;
}

struct Options {
  bool quick = false, torch = true;
  std::string filter, shapesFile, jsonFile;
  double minSeconds = 0.5;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--quick") o.quick = true;
    else if (a == "--no-torch") o.torch = false;
    else if (a == "--filter" && hasValue) o.filter = argv[++i];
    else if (a == "--shapes" && hasValue) o.shapesFile = argv[++i];
    else if (a == "--json" && hasValue) o.jsonFile = argv[++i];
    else if (a == "--min-seconds" && hasValue) o.minSeconds = std::atof(argv[++i]);
    else if (a == "--threads" && hasValue && std::atoi(argv[i + 1]) > 0) o.threads = unsigned(std::atoi(argv[++i]));
    else
      throw std::invalid_argument("usage: bench_conv [--quick] [--filter TEXT] [--min-seconds S] [--threads N >= 1] "
                                  "[--shapes FILE] [--json FILE] [--no-torch] (unknown or incomplete: " + a + ")");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parse(argc, argv);
  std::vector<Shape> shapes = o.shapesFile.empty() ? builtinShapes() : readShapes(o.shapesFile);
  if (!o.filter.empty())
    shapes.erase(std::remove_if(shapes.begin(), shapes.end(),
                                [&](const Shape& s) { return s.label.find(o.filter) == std::string::npos; }),
                 shapes.end());
  ocl::Runtime rt;
  std::printf("device: %s (%s, %u compute units)\n", rt.device().name.c_str(), rt.device().type.c_str(),
              rt.device().computeUnits);
  const double loadBefore = loadAverage();
  std::printf("load average before: %.2f\n", loadBefore);
  const Peak native = nativePeak(o.threads);
  const double viaCl = openclPeak(rt);
  std::printf("FP32 FMA peak: %.0f GFLOP/s by wall time, %.0f by CPU time (%s); %.0f GFLOP/s (OpenCL FMA "
              "kernel, wall time)\n",
              native.wall, native.cpu, native.what.c_str(), viaCl);
  const double triadHost = hostTriad(o.threads), triadCl = openclTriad(rt);
  std::printf("memory bandwidth (triad a = b + s*c, 64 MiB arrays): %.1f GB/s on the host (%u threads), %.1f GB/s "
              "(OpenCL kernel)\n",
              triadHost, o.threads, triadCl);
  const bool cpuDevice = rt.device().type == "CPU" && native.cpu > 0;
  const Rates rates{cpuDevice ? native.wall : viaCl, cpuDevice ? native.cpu : viaCl,
                    static_cast<double>(rt.device().computeUnits)};
  std::printf("every conv has a fused ReLU. GFLOP/s: by the fastest call's wall time, %%peak of %.0f; cpu-GF/s: by\n"
              "this process's CPU time per call spread over the %u compute units, %%peak of %.0f (what the machine\n"
              "gives when not shared)\n\n",
              rates.peak, rt.device().computeUnits, rates.cpuPeak);
  const std::map<std::string, double> torchMs = o.torch ? torchTimes(shapes, o.minSeconds) : std::map<std::string, double>{};
  std::mt19937 rng(1);
  std::printf("%-30s %-32s %9s %8s %7s %8s %7s\n", "shape", "path", "ms/call", "GFLOP/s", "%peak", "cpu-GF/s",
              "%peak");
  std::vector<Row> rows;
  for (const Shape& s : shapes) {
    rows.push_back(benchShape(rt, rng, s, o.quick, o.minSeconds, rates));
    const Row& chosen = rows.back();
    if (const auto it = torchMs.find(s.label); it != torchMs.end())
      std::printf("%-30s %-32s %9.2f %8.1f %6.1f%%   (bidacl %.2fx PyTorch's speed)\n", "", "PyTorch (CPU, same run)",
                  it->second, chosen.flops / it->second * 1e-6, 100 * chosen.flops / it->second * 1e-6 / rates.peak,
                  it->second / chosen.ms);
  }
  for (Row& r : memoryOps(rt, o.minSeconds)) rows.push_back(std::move(r));
  const double loadAfter = loadAverage();
  std::printf("\n* = the planner's choice. load average after: %.2f\n", loadAfter);
  if (!o.jsonFile.empty()) {
    nlohmann::json j = {{"device", rt.device().name}, {"device_type", rt.device().type},
                        {"compute_units", rt.device().computeUnits}, {"threads", o.threads},
                        {"fma_peak_gflops", {{"native_wall", native.wall}, {"native_cpu", native.cpu},
                                             {"native_what", native.what}, {"opencl", viaCl}, {"used", rates.peak}}},
                        {"bandwidth_gbs", {{"host_triad", triadHost}, {"opencl_triad", triadCl}}},
                        {"load_average", {loadBefore, loadAfter}}, {"rows", nlohmann::json::array()}};
    for (const Row& r : rows) j["rows"].push_back(rowJson(r));
    std::ofstream f(o.jsonFile);
    if (!(f << j.dump(1) << "\n")) throw std::runtime_error("--json " + o.jsonFile + ": cannot write");
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_conv: %s\n", e.what());
  return 1;
}
