#include "net/ops/conv_core.h"

#include <cstddef>

#include "net/ops/conv_gemm.h"
#include "net/ops/conv_tuner.h"
#include "net/ops/conv_winograd.h"
#include "net/ops/shape_check.h"

namespace bidacl::ops {

// The mirrors of common.cl's conv_images and conv_geometry: OpenCL C lays out a struct
// of ints as C++ does, 4-byte aligned and unpadded; these pin it.
static_assert(sizeof(cl_int) == 4 && alignof(ConvImages) == 4 && alignof(ConvGeometry) == 4);
static_assert(sizeof(ConvImages) == 8 * 4 && offsetof(ConvImages, c) == 4 && offsetof(ConvImages, t) == 8 &&
              offsetof(ConvImages, h) == 12 && offsetof(ConvImages, w) == 16 && offsetof(ConvImages, ns) == 20 &&
              offsetof(ConvImages, cs) == 24 && offsetof(ConvImages, ts) == 28);
static_assert(sizeof(ConvGeometry) == 10 * 4 && offsetof(ConvGeometry, kh) == 4 && offsetof(ConvGeometry, kw) == 8 &&
              offsetof(ConvGeometry, st) == 12 && offsetof(ConvGeometry, sh) == 16 &&
              offsetof(ConvGeometry, sw) == 20 && offsetof(ConvGeometry, pt) == 24 &&
              offsetof(ConvGeometry, ph) == 28 && offsetof(ConvGeometry, pw) == 32 &&
              offsetof(ConvGeometry, groups) == 36);

namespace {

// conv_direct wants weights as [O/ob][C][K][ob], zero rows for the padded channels.
std::vector<float> packBlocked(const std::vector<float>& w, int outChannels, int cin, int taps, int ob) {
  const int blocks = (outChannels + ob - 1) / ob;
  std::vector<float> packed(static_cast<size_t>(blocks) * cin * taps * ob, 0.f);
  for (int o = 0; o < outChannels; ++o)
    for (int c = 0; c < cin; ++c)
      for (int k = 0; k < taps; ++k)
        packed[((static_cast<size_t>(o / ob) * cin + c) * taps + k) * ob + o % ob] =
            w[(static_cast<size_t>(o) * cin + c) * taps + k];
  return packed;
}

std::string sizes(const ConvGeometry& g) {
  return " -DKT=" + std::to_string(g.kt) + " -DKH=" + std::to_string(g.kh) + " -DKW=" + std::to_string(g.kw) +
         " -DST=" + std::to_string(g.st) + " -DSH=" + std::to_string(g.sh) + " -DSW=" + std::to_string(g.sw);
}

std::string options(const ConvPlan& p, const ConvGeometry& g, Act act, bool residual) {
  std::string s = epilogueOptions(act, residual);
  switch (p.path) {
    case ConvPlan::Path::Generic: return s;
    case ConvPlan::Path::Tiled:
      return s + sizes(g) + " -DTM=" + std::to_string(p.tile.m) + " -DTN=" + std::to_string(p.tile.n) +
             " -DRM=" + std::to_string(p.tile.rm) + " -DRN=" + std::to_string(p.tile.rn) +
             " -DTK=" + std::to_string(kTiledDepth);
    case ConvPlan::Path::Direct:
    case ConvPlan::Path::Depthwise:
    case ConvPlan::Path::Winograd:
    case ConvPlan::Path::Gemm: break;
  }
  return s + " -DVW=" + std::to_string(p.vw) + " -DOB=" + std::to_string(p.ob) + " -DRB=" + std::to_string(p.rb) +
         sizes(g) + " -DDEPTHWISE=" + (p.path == ConvPlan::Path::Depthwise ? "1" : "0") +
         " -DSUM_BLOCKS=" + (g.kt > 1 ? "1" : "0") + " -DOB_FAST=" + (p.obFast ? "1" : "0") +
         (p.prefetch ? " -DPREFETCH=" + std::to_string(p.prefetch) : "");
}

size_t ceilDiv(size_t a, size_t b) { return (a + b - 1) / b; }
int pow2AtLeast(int64_t v) {
  int p = 1;
  while (p < v) p *= 2;
  return p;
}

// The weight layout a plan reads, as a key: the direct (and Gemm) path's output channel
// block, the Winograd path's as a negative number, 0 for PyTorch's layout.
int packing(const ConvPlan& p) {
  if (p.path == ConvPlan::Path::Direct || p.path == ConvPlan::Path::Gemm) return p.ob;
  return p.path == ConvPlan::Path::Winograd ? -p.ob : 0;
}

std::vector<float> pack(const std::vector<float>& w, int key, int outChannels, int cin, int taps) {
  if (key > 0) return packBlocked(w, outChannels, cin, taps, key);
  return key < 0 ? winograd::transformWeights(w, outChannels, cin, taps / 9, -key) : w;
}

// localBytes: the device's local memory, which a fused Winograd plan needs.
void validate(const ConvPlan& p, const ConvGeometry& g, int outChannels, int cin, size_t localBytes,
              const char* name) {
  const bool depthwise = g.groups > 1 && g.groups == outChannels && cin == 1;
  const ConvShape shape{outChannels, cin, g.groups, g.kt, g.kh, g.kw, g.st, g.sh, g.sw};
  require(!p.fused || p.path == ConvPlan::Path::Winograd, name, "only a Winograd plan runs fused: " + p.describe());
  switch (p.path) {
    case ConvPlan::Path::Generic: break;
    case ConvPlan::Path::Tiled:
      require(p.tile.rm > 0 && p.tile.rn > 0 && p.tile.m % p.tile.rm == 0 && p.tile.n % p.tile.rn == 0 &&
                  p.tile.workGroup() % p.tile.m == 0 && kTiledDepth * p.tile.m % p.tile.workGroup() == 0 &&
                  kTiledDepth * p.tile.n % p.tile.workGroup() == 0,
              name, "the tiled plan's tile does not divide its work-group: " + p.describe());
      break;
    case ConvPlan::Path::Winograd:
      require(winograd::eligible(shape), name, "the Winograd path takes ungrouped 3×3 convolutions of stride 1");
      require(p.vw >= 1 && p.ob >= 1, name, "empty block in plan");
      require(!p.fused || winograd::fusable(shape, localBytes), name,
              "a fused plan takes one frame tap and " + std::to_string(winograd::fusedLocalBytes(cin)) +
                  " bytes of local memory; the device has " + std::to_string(localBytes));
      break;
    case ConvPlan::Path::Gemm:
      require(gemm::eligible(shape), name,
              "the gemm path takes ungrouped stride-1 convolutions of one kernel row or column");
      require(p.ob >= 1, name, "empty block in plan");
      break;
    case ConvPlan::Path::Depthwise:
      require(depthwise && p.ob == 1, name, "the depthwise path needs groups = in = out channels and ob 1");
      [[fallthrough]];
    case ConvPlan::Path::Direct:
      require(p.path == ConvPlan::Path::Depthwise || g.groups == 1, name,
              "the direct path needs groups 1, got " + std::to_string(g.groups));
      require(g.st <= 2 && g.sh <= 2 && (g.sw <= 2 || p.vw == 1), name, "the vectorised paths take strides 1 and 2");
      require(p.vw >= 1 && p.ob >= 1 && p.rb >= 1 && p.local >= 1, name, "empty block in plan");
      break;
  }
}

ocl::Tensor upload(ocl::Runtime& rt, const std::vector<float>& v) {
  ocl::Tensor t(rt, {static_cast<int64_t>(v.size())});
  // The transfer queue: a first launch inside a graph must not wait behind the
  // device queues' work to get its weights.
  t.upload(rt.transfer(), v);
  return t;
}
}  // namespace

ConvCore::ConvCore(ocl::Runtime& rt, std::string op, int outChannels, int inChannels, ConvGeometry g,
                   const std::vector<float>& weight, const std::vector<float>& bias,
                   std::optional<ConvPlan> forced)
    : rt_(&rt), op_(std::move(op)), outChannels_(outChannels), g_(g), weights_(std::make_shared<Packings>()) {
  const char* name = op_.c_str();
  require(outChannels > 0 && inChannels > 0, name, "zero channels");
  require(g.groups > 0 && inChannels % g.groups == 0 && outChannels % g.groups == 0, name,
          "groups " + std::to_string(g.groups) + " must divide in " + std::to_string(inChannels) + " and out " +
              std::to_string(outChannels) + " channels");
  require(g.kt > 0 && g.kh > 0 && g.kw > 0 && g.st > 0 && g.sh > 0 && g.sw > 0, name, "zero kernel size or stride");
  require(g.pt >= 0 && g.ph >= 0 && g.pw >= 0, name, "negative padding");
  cin_ = inChannels / g.groups;
  const int taps = g.kt * g.kh * g.kw;
  require(weight.size() == static_cast<size_t>(outChannels) * cin_ * taps, name,
          "weight has " + std::to_string(weight.size()) + " values, expected " +
              std::to_string(static_cast<size_t>(outChannels) * cin_ * taps));
  require(bias.empty() || bias.size() == static_cast<size_t>(outChannels), name,
          "bias has " + std::to_string(bias.size()) + " values for " + std::to_string(outChannels) + " channels");

  const ConvShape shape{outChannels, cin_, g.groups, g.kt, g.kh, g.kw, g.st, g.sh, g.sw};
  // A forced path (BIDACL_CONV_TUNE) keeps every layer off the CPU paths but that one.
  const TuneMode mode = tuneMode();
  const bool anyPath = mode.kind != TuneMode::Kind::Path;
  const CpuPaths paths{anyPath || mode.path == ConvPlan::Path::Winograd, anyPath || mode.path == ConvPlan::Path::Gemm,
                       static_cast<int>(rt.device().floatVectorWidth), rt.device().localMemBytes};
  if (forced || rt.device().type != "GPU") fixed_ = forced ? *forced : choosePlan(rt.device().type, shape, paths);
  if (fixed_) validate(*fixed_, g, outChannels, cin_, rt.device().localMemBytes, name);

  // Padded to the widest output channel block any plan reads unchecked.
  std::vector<float> b(ceilDiv(outChannels, 64) * 64, 0.f);
  std::copy(bias.begin(), bias.end(), b.begin());
  bias_ = upload(rt, b);
  if (!fixed_) {
    weights_->host = weight;
    return;
  }
  const int key = packing(*fixed_);
  weights_->device[key] = upload(rt, pack(weight, key, outChannels, cin_, taps));
}

const ocl::Tensor& ConvCore::weightsFor(const ConvPlan& p) const {
  const int key = packing(p);
  std::lock_guard<std::mutex> lock(weights_->mutex);
  auto it = weights_->device.find(key);
  if (it != weights_->device.end()) return it->second;
  return weights_->device
      .emplace(key, upload(*rt_, pack(weights_->host, key, outChannels_, cin_, g_.kt * g_.kh * g_.kw)))
      .first->second;
}

ConvPlan ConvCore::plan(const ConvImages& xi, const ConvImages& oi) const {
  if (fixed_) return fitRows(*fixed_, oi.h);
  return choose(xi, oi, Act::None, false);
}

::cl::Event ConvCore::run(ocl::Queue& q, const ocl::Tensor& x, const ConvImages& xi, const ocl::Tensor& out,
                          const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs,
                          const ocl::Events& wait) const {
  const ConvPlan p = fixed_ ? fitRows(*fixed_, oi.h) : choose(xi, oi, act, res != nullptr);
  return launch(q, p, x, xi, out, oi, act, res, resNs, wait);
}

bool ConvCore::sharesInput(const ConvCore& other, const ConvImages& xi, const ConvImages& oi,
                           const ConvImages& otherOi) const {
  const bool sameExtent = oi.n == otherOi.n && oi.t == otherOi.t && oi.h == otherOi.h && oi.w == otherOi.w;
  // Only fixed plans: a GPU's are chosen per shape by measurement.
  return fixed_ && other.fixed_ && g_ == other.g_ && sameExtent && other.cin_ < cin_ &&
         winograd::takesCompanion(plan(xi, oi)) && other.plan(xi, otherOi).path == ConvPlan::Path::Winograd;
}

::cl::Event ConvCore::runBeside(ocl::Queue& q, const ocl::Tensor& x, const ConvImages& xi, const ocl::Tensor& out,
                                const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs, const Beside& b,
                                const ocl::Events& wait) const {
  const ConvPlan p = plan(xi, oi), p2 = b.other.plan(xi, b.oi);
  const ConvLaunch second{x, xi, b.other.weightsFor(p2), b.other.bias_, b.out, b.oi, b.res, b.resNs};
  const winograd::Companion companion{p2, b.act, second, b.c0};
  return winograd::run(q, p, g_, act, {x, xi, weightsFor(p), bias_, out, oi, res, resNs}, wait, &companion);
}

// A GPU's plan for this shape class: the class is the layer and the output's size in
// powers of two, so one measurement serves a range of frame sizes.
ConvPlan ConvCore::choose(const ConvImages& xi, const ConvImages& oi, Act act, bool hasRes) const {
  const ConvShape shape{outChannels_, cin_, g_.groups, g_.kt, g_.kh, g_.kw, g_.st, g_.sh, g_.sw};
  const auto& dev = rt_->device();
  const size_t maxGroup = dev.device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
  const std::vector<ConvPlan> candidates = gpuCandidates(shape, maxGroup, dev.localMemBytes);
  const int64_t pixels = static_cast<int64_t>(oi.n) * oi.t * oi.h * oi.w;
  const ConvPlan fallback = gpuDefault(candidates, shape, pixels);
  const std::string cls = "O" + std::to_string(outChannels_) + " C" + std::to_string(cin_) + " g" +
                          std::to_string(g_.groups) + " k" + std::to_string(g_.kt) + "x" + std::to_string(g_.kh) +
                          "x" + std::to_string(g_.kw) + " s" + std::to_string(g_.st) + "x" + std::to_string(g_.sh) +
                          "x" + std::to_string(g_.sw) + " M" + std::to_string(pow2AtLeast(pixels)) + " W" +
                          std::to_string(pow2AtLeast(oi.w));
  const ConvPlan p = tunedPlan(dev, cls, candidates, fallback,
                               [&](const ConvPlan& c) { return time(fitRows(c, oi.h), xi, oi, act, hasRes); });
  return fitRows(p, oi.h);
}

double ConvCore::time(const ConvPlan& p, const ConvImages& xi, const ConvImages& oi, Act act, bool hasRes) const {
  // A queue of its own, on scratch tensors of the launch's extent: the measurement
  // neither waits for nor disturbs the work already queued.
  cl_int err = CL_SUCCESS;
  ocl::Queue q{::cl::CommandQueue(rt_->context(), rt_->device().device, CL_QUEUE_PROFILING_ENABLE, &err), -1, rt_};
  ocl::check(err, "clCreateCommandQueue", "convolution tuning", rt_->device().name);
  const auto scratch = [&](const ConvImages& i) {
    const int64_t n = static_cast<int64_t>(i.n - 1) * i.ns + static_cast<int64_t>(i.c) * i.cs;
    ocl::Tensor t(*rt_, {n});
    t.upload(q, std::vector<float>(static_cast<size_t>(n), 0.f));
    return t;
  };
  const ocl::Tensor x = scratch(xi), out = scratch(oi), res = hasRes ? scratch(oi) : ocl::Tensor();
  const ::cl::Event e = launch(q, p, x, xi, out, oi, act, hasRes ? &res : nullptr, oi.ns, {});
  ocl::check(e.wait(), "clWaitForEvents", "convolution tuning", rt_->device().name);
  const auto start = e.getProfilingInfo<CL_PROFILING_COMMAND_START>(), end = e.getProfilingInfo<CL_PROFILING_COMMAND_END>();
  return static_cast<double>(end - start) * 1e-9;
}

::cl::Event ConvCore::launch(ocl::Queue& q, const ConvPlan& p, const ocl::Tensor& x, const ConvImages& xi,
                             const ocl::Tensor& out, const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs,
                             const ocl::Events& wait) const {
  const ocl::Tensor& r = res ? *res : bias_;
  const ocl::Tensor& w = weightsFor(p);
  const std::string opts = options(p, g_, act, res != nullptr);
  const size_t images = static_cast<size_t>(oi.n) * oi.t;
  switch (p.path) {
    case ConvPlan::Path::Generic: {
      auto k = q.runtime->kernel("conv_generic", "conv_generic", opts);
      return k.launch(q, ocl::Range(oi.w, oi.h, images * outChannels_), ocl::Range(p.local, 1, 1), wait, x, xi, w,
                      bias_, out, oi, r, resNs, g_);
    }
    case ConvPlan::Path::Tiled: {
      const size_t wx = p.tile.m / p.tile.rm, wy = p.tile.n / p.tile.rn;
      const size_t pixels = images * oi.h * oi.w, og = outChannels_ / g_.groups;
      auto k = q.runtime->kernel("conv_tiled", "conv_tiled", opts);
      return k.launch(q, ocl::Range(ceilDiv(pixels, p.tile.m) * wx, ceilDiv(og, p.tile.n) * wy, g_.groups),
                      ocl::Range(wx, wy, 1), wait, x, xi, w, bias_, out, oi, r, resNs, g_);
    }
    case ConvPlan::Path::Winograd:
      return winograd::run(q, p, g_, act, {x, xi, w, bias_, out, oi, res, resNs}, wait);
    case ConvPlan::Path::Gemm: return gemm::run(q, p, g_, act, {x, xi, w, bias_, out, oi, res, resNs}, wait);
    case ConvPlan::Path::Direct:
    case ConvPlan::Path::Depthwise: break;
  }
  const cl_int nob = static_cast<cl_int>(ceilDiv(outChannels_, p.ob)), nyb = static_cast<cl_int>(ceilDiv(oi.h, p.rb));
  const size_t nxb = ceilDiv(oi.w, p.vw);
  const ocl::Range global = p.obFast ? ocl::Range(nob, nxb, images * nyb) : ocl::Range(nxb, nyb, images * nob);
  auto k = q.runtime->kernel("conv", "conv_direct", opts);
  return k.launch(q, global, ocl::Range(p.local, 1, 1), wait, x, xi, w, bias_, out, oi, r, resNs, g_, nob, nyb);
}

bool sharesElements(const ocl::Tensor& a, const ocl::Tensor& b) {
  if (a.empty() || b.empty() || &a.storage() != &b.storage()) return false;
  const int64_t na = a.rank() ? a.dim(0) : 1, nb = b.rank() ? b.dim(0) : 1;
  for (int64_t i = 0; i < na; ++i) {
    const int64_t a0 = a.offset() + i * a.batchStride(), a1 = a0 + a.itemCount();
    for (int64_t j = 0; j < nb; ++j) {
      const int64_t b0 = b.offset() + j * b.batchStride(), b1 = b0 + b.itemCount();
      if (a0 < b1 && b0 < a1) return true;
    }
  }
  return false;
}

}  // namespace bidacl::ops
