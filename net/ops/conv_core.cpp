#include "net/ops/conv_core.h"

#include "net/ops/shape_check.h"

namespace bidacl::ops {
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

std::string options(const ConvPlan& p, const ConvGeometry& g, Act act, bool residual) {
  std::string s = actOption(act) + " -DHAS_RES=" + (residual ? "1" : "0");
  if (p.path == ConvPlan::Path::Generic) return s;
  return s + " -DVW=" + std::to_string(p.vw) + " -DOB=" + std::to_string(p.ob) + " -DRB=" + std::to_string(p.rb) +
         " -DKT=" + std::to_string(g.kt) + " -DKH=" + std::to_string(g.kh) + " -DKW=" + std::to_string(g.kw) +
         " -DST=" + std::to_string(g.st) + " -DSH=" + std::to_string(g.sh) + " -DSW=" + std::to_string(g.sw) +
         " -DDEPTHWISE=" + (p.path == ConvPlan::Path::Depthwise ? "1" : "0") +
         " -DSUM_BLOCKS=" + (g.kt > 1 ? "1" : "0") + " -DOB_FAST=" + (p.obFast ? "1" : "0") +
         (p.prefetch ? " -DPREFETCH=" + std::to_string(p.prefetch) : "");
}

size_t ceilDiv(size_t a, size_t b) { return (a + b - 1) / b; }
}  // namespace

ConvCore::ConvCore(ocl::Runtime& rt, std::string op, int outChannels, int inChannels, ConvGeometry g,
                   const std::vector<float>& weight, const std::vector<float>& bias,
                   std::optional<ConvPlan> forced)
    : op_(std::move(op)), outChannels_(outChannels), g_(g) {
  const char* name = op_.c_str();
  require(outChannels > 0 && inChannels > 0, name, "zero channels");
  require(g.groups > 0 && inChannels % g.groups == 0 && outChannels % g.groups == 0, name,
          "groups " + std::to_string(g.groups) + " must divide in " + std::to_string(inChannels) + " and out " +
              std::to_string(outChannels) + " channels");
  require(g.kt > 0 && g.kh > 0 && g.kw > 0 && g.st > 0 && g.sh > 0 && g.sw > 0, name, "zero kernel size or stride");
  require(g.pt >= 0 && g.ph >= 0 && g.pw >= 0, name, "negative padding");
  const int cin = inChannels / g.groups, taps = g.kt * g.kh * g.kw;
  require(weight.size() == static_cast<size_t>(outChannels) * cin * taps, name,
          "weight has " + std::to_string(weight.size()) + " values, expected " +
              std::to_string(static_cast<size_t>(outChannels) * cin * taps));
  require(bias.empty() || bias.size() == static_cast<size_t>(outChannels), name,
          "bias has " + std::to_string(bias.size()) + " values for " + std::to_string(outChannels) + " channels");

  const ConvShape shape{outChannels, cin, g.groups, g.kt, g.kh, g.kw, g.st, g.sh, g.sw};
  plan_ = forced ? *forced : choosePlan(rt.device().type, shape);
  const bool depthwise = g.groups > 1 && g.groups == outChannels && cin == 1;
  switch (plan_.path) {
    case ConvPlan::Path::Generic: break;
    case ConvPlan::Path::Depthwise:
      require(depthwise && plan_.ob == 1, name, "the depthwise path needs groups = in = out channels and ob 1");
      [[fallthrough]];
    case ConvPlan::Path::Direct:
      require(plan_.path == ConvPlan::Path::Depthwise || g.groups == 1, name,
              "the direct path needs groups 1, got " + std::to_string(g.groups));
      require(g.st <= 2 && g.sh <= 2 && (g.sw <= 2 || plan_.vw == 1), name,
              "the vectorised paths take strides 1 and 2");
      require(plan_.vw >= 1 && plan_.ob >= 1 && plan_.rb >= 1 && plan_.local >= 1, name, "empty block in plan");
      break;
  }

  const int ob = plan_.path == ConvPlan::Path::Generic ? 1 : plan_.ob;
  const int padded = static_cast<int>(ceilDiv(outChannels, ob)) * ob;
  std::vector<float> b(static_cast<size_t>(padded), 0.f);
  std::copy(bias.begin(), bias.end(), b.begin());
  bias_ = ocl::Tensor(rt, {padded});
  bias_.upload(rt.queue(0), b);
  const std::vector<float> w =
      plan_.path == ConvPlan::Path::Direct ? packBlocked(weight, outChannels, cin, taps, ob) : weight;
  weight_ = ocl::Tensor(rt, {static_cast<int64_t>(w.size())});
  weight_.upload(rt.queue(0), w);
}

::cl::Event ConvCore::run(ocl::Queue& q, const ocl::Tensor& x, const ConvImages& xi, const ocl::Tensor& out,
                          const ConvImages& oi, Act act, const ocl::Tensor* res, int resNs,
                          const ocl::Events& wait) const {
  const ConvPlan p = plan(oi.h);
  const bool hasRes = res != nullptr;
  const ocl::Tensor& r = hasRes ? *res : bias_;
  const std::string opts = options(p, g_, act, hasRes);
  const size_t images = static_cast<size_t>(oi.n) * oi.t;
  if (p.path == ConvPlan::Path::Generic) {
    auto k = q.runtime->kernel("conv_generic", "conv_generic", opts);
    return k.launch(q, ocl::Range(oi.w, oi.h, images * outChannels_), ocl::Range(p.local, 1, 1), wait, x, xi.ns,
                    xi.cs, xi.ts, xi.c, xi.t, xi.h, xi.w, weight_, bias_, out, oi.ns, oi.cs, oi.ts, oi.c, oi.t, oi.h,
                    oi.w, r, resNs, g_.kt, g_.kh, g_.kw, g_.st, g_.sh, g_.sw, g_.pt, g_.ph, g_.pw, g_.groups);
  }
  const cl_int nob = static_cast<cl_int>(ceilDiv(outChannels_, p.ob)), nyb = static_cast<cl_int>(ceilDiv(oi.h, p.rb));
  const size_t nxb = ceilDiv(oi.w, p.vw);
  const ocl::Range global = p.obFast ? ocl::Range(nob, nxb, images * nyb) : ocl::Range(nxb, nyb, images * nob);
  auto k = q.runtime->kernel("conv", "conv_direct", opts);
  return k.launch(q, global, ocl::Range(p.local, 1, 1), wait, x, xi.ns, xi.cs, xi.ts, xi.c, xi.t, xi.h, xi.w, weight_,
                  bias_, out, oi.ns, oi.cs, oi.ts, oi.c, oi.t, oi.h, oi.w, r, resNs, g_.pt, g_.ph, g_.pw, nob, nyb);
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
