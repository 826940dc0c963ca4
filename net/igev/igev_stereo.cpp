#include "net/igev/igev_stereo.h"

#include "net/ops/convex_upsample.h"
#include "net/ops/copy.h"
#include "net/ops/cost_volume.h"
#include "net/ops/elementwise.h"
#include "net/ops/geo_encoding.h"
#include "net/ops/norm.h"
#include "net/ops/pad.h"
#include "net/ops/softmax.h"

namespace bidacl::net {
namespace {
constexpr int kGroups = 8, kGeoChannels = IgevStereo::kCorrLevels * 9 * (8 + 1);

ops::Conv2d contextConv(ocl::Runtime& rt, const ParamScope& s) {
  return ops::Conv2d(rt, s.get("weight", {384, 128, 3, 3}), s.get("bias", {384}));
}

ops::ConvTranspose2x spxHead(ocl::Runtime& rt, const ParamScope& s) {
  return ops::ConvTranspose2x(rt, s.get("weight", {64, 9, 4, 4}), s.get("bias", {9}));
}

ocl::Tensor normalised(ocl::Queue& q, const ocl::Tensor& image) {
  ocl::Tensor out(*q.runtime, image.shape());
  ops::affine(q, image, out, 2.f / 255.f, -1.f);
  return out;
}

ocl::Tensor concat(ocl::Queue& q, const ocl::Tensor& a, const ocl::Tensor& b) {
  ocl::Tensor out(*q.runtime, {a.dim(0), a.dim(1) + b.dim(1), a.dim(2), a.dim(3)});
  ops::concatChannels(q, {a, b}, out);
  return out;
}

// The maps as <name>_4, <name>_8, <name>_16, <name>_32.
void tapMaps(ocl::Queue& q, const Tap& tap, const std::string& name, const igev::FeatureMaps& f) {
  for (const auto& [scale, t] : {std::pair{4, &f.x4}, {8, &f.x8}, {16, &f.x16}, {32, &f.x32}})
    tap(q, name + "_" + std::to_string(scale), *t);
}
}  // namespace

IgevStereo::Stem IgevStereo::stem(ocl::Runtime& rt, const ParamScope& s, int in, int out) {
  return {igev::BasicConv(rt, s.sub("0"), {in, out, 2, false, 3, 2, igev::BlockNorm::Instance, true}),
          ops::Conv2d(rt, s.sub("1").get("weight", {out, out, 3, 3}))};
}

// BasicConv_IN stride 2, conv 3×3 without bias, InstanceNorm, ReLU (stem_2, stem_4, spx_4).
ocl::Tensor IgevStereo::runStem(ocl::Queue& q, const Stem& s, const ocl::Tensor& x) {
  const ocl::Tensor a = s.first.forward(q, x);
  ocl::Tensor b(*q.runtime, s.second.outputShape(a.shape()));
  s.second.forward(q, a, b);
  ops::instanceNorm(q, b, b, ops::Act::ReLU);
  return b;
}

IgevStereo::IgevStereo(ocl::Runtime& rt, const ParamScope& scope)
    : feature_(rt, scope.sub("feature")),
      stem2_(stem(rt, scope.sub("stem_2"), 3, 32)),
      stem4_(stem(rt, scope.sub("stem_4"), 32, 48)),
      conv_(rt, scope.sub("conv"), {96, 96, 2, false, 3, 1, igev::BlockNorm::Instance, true}),
      desc_(rt, scope.sub("desc").get("weight", {96, 96, 1, 1}), scope.sub("desc").get("bias", {96})),
      corrStem_(rt, scope.sub("corr_stem"), {8, 8, 3, false, 3, 1, igev::BlockNorm::Batch, true}),
      corrFeatureAtt_(rt, scope.sub("corr_feature_att"), 8, 96),
      costAgg_(rt, scope.sub("cost_agg"), 8),
      classifier_(rt, scope.sub("classifier").get("weight", {1, 8, 3, 3, 3})),
      cnet_(rt, scope.sub("cnet"), MultiEncoderLayout::Igev, NormKind::BatchEval),
      contextZqr_{contextConv(rt, scope.sub("context_zqr_convs.0")), contextConv(rt, scope.sub("context_zqr_convs.1")),
                  contextConv(rt, scope.sub("context_zqr_convs.2"))},
      updateBlock_(rt, scope.sub("update_block"), kGeoChannels),
      spx2Gru_(rt, scope.sub("spx_2_gru"), 32, 32, igev::BlockNorm::Batch),
      spxGru_(spxHead(rt, scope.sub("spx_gru.0"))),
      spx4_{igev::BasicConv(rt, scope.sub("spx_4.0"), {96, 24, 2, false, 3, 1, igev::BlockNorm::Instance, true}),
            ops::Conv2d(rt, scope.sub("spx_4.1").get("weight", {24, 24, 3, 3}))},
      spx2_(rt, scope.sub("spx_2"), 24, 32, igev::BlockNorm::Instance),
      spx_(spxHead(rt, scope.sub("spx.0"))) {}

ocl::Tensor IgevStereo::initialDispUp(ocl::Queue& q, const ocl::Tensor& featureLeft0, const ocl::Tensor& stem2x,
                                      const ocl::Tensor& initDisp) const {
  const ocl::Tensor x4 = runStem(q, spx4_, featureLeft0);
  const ocl::Tensor x2 = spx2_.forward(q, x4, stem2x);
  ocl::Tensor logits(*q.runtime, spx_.outputShape(x2.shape()));
  spx_.forward(q, x2, logits);
  ocl::Tensor up(*q.runtime, {1, 1, logits.dim(2), logits.dim(3)});
  ops::contextUpsample(q, initDisp, logits, up, 4, 4.f);
  return up;
}

// The volumes of §3–4 are 8 × D × h × w each (236 MB at 720p): each goes back to the
// pool as soon as its consumer is enqueued (launches track their buffers), so the next
// volume of that size reuses it.
ocl::Tensor IgevStereo::geometryVolume(ocl::Queue& q, const ocl::Tensor& matchLeft, const ocl::Tensor& matchRight,
                                       const igev::FeatureMaps& left, Tap tap) const {
  ocl::Tensor cost;
  {
    ocl::Tensor gwc(*q.runtime, {1, kGroups, kMaxDisp / 4, matchLeft.dim(2), matchLeft.dim(3)});
    ops::groupwiseCorrelation(q, matchLeft, matchRight, gwc, kGroups);
    tap(q, "gwc_volume", gwc);
    cost = corrStem_.forward(q, gwc);
  }
  corrFeatureAtt_.apply(q, cost, left.x4);
  tap(q, "hourglass_input", cost);
  return costAgg_.forward(q, cost, left);
}

ocl::Tensor IgevStereo::upsampledDisparity(ocl::Queue& q, const ocl::Tensor& maskFeat, const ocl::Tensor& stem2x,
                                           const ocl::Tensor& disp, Tap tap) const {
  const ocl::Tensor xspx = spx2Gru_.forward(q, maskFeat, stem2x);
  tap(q, "spx_2_gru_out", xspx);
  ocl::Tensor spxLogits(*q.runtime, spxGru_.outputShape(xspx.shape()));
  spxGru_.forward(q, xspx, spxLogits);
  tap(q, "spx_gru_logits", spxLogits);
  ocl::Tensor up(*q.runtime, {1, 1, spxLogits.dim(2), spxLogits.dim(3)});
  ops::contextUpsample(q, disp, spxLogits, up, 4, 4.f);
  return up;
}

ocl::Tensor IgevStereo::forwardPadded(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters,
                                      Tap tap) const {
  ocl::Runtime& rt = *q.runtime;
  if (left.rank() != 4 || left.dim(0) != 1 || left.dim(1) != 3 || left.shape() != right.shape() ||
      left.dim(2) % 32 != 0 || left.dim(3) % 32 != 0 || left.dim(2) == 0 || left.dim(3) == 0)
    throw std::invalid_argument("IgevStereo: images must be (1,3,H,W) of one size divisible by 32, got " +
                                ocl::shapeString(left.shape()) + " and " + ocl::shapeString(right.shape()));
  if (iters < 1) throw std::invalid_argument("IgevStereo: iters must be at least 1, got " + std::to_string(iters));
  const ocl::Tensor image1 = normalised(q, left), image2 = normalised(q, right);
  igev::FeatureMaps fl = feature_.forward(q, image1, tap.suffixed("_left"));
  const igev::FeatureMaps fr = feature_.forward(q, image2, tap.suffixed("_right"));
  tapMaps(q, tap, "feature_left", fl);
  tapMaps(q, tap, "feature_right", fr);
  const ocl::Tensor stem2x = runStem(q, stem2_, image1), stem4x = runStem(q, stem4_, stem2x);
  const ocl::Tensor stem2y = runStem(q, stem2_, image2), stem4y = runStem(q, stem4_, stem2y);
  tap(q, "stem_2x", stem2x);
  tap(q, "stem_4x", stem4x);
  tap(q, "stem_2y", stem2y);
  tap(q, "stem_4y", stem4y);
  const ocl::Tensor left0 = concat(q, fl.x4, stem4x), right0 = concat(q, fr.x4, stem4y);
  const auto match = [&](const ocl::Tensor& f0) {
    const ocl::Tensor c = conv_.forward(q, f0);
    ocl::Tensor m(rt, desc_.outputShape(c.shape()));
    desc_.forward(q, c, m);
    return m;
  };
  const ocl::Tensor matchLeft = match(left0), matchRight = match(right0);
  tap(q, "match_left", matchLeft);
  tap(q, "match_right", matchRight);

  const int64_t D = kMaxDisp / 4, h = matchLeft.dim(2), w = matchLeft.dim(3);
  fl.x4 = left0;
  const ocl::Tensor geoVolume = geometryVolume(q, matchLeft, matchRight, fl, tap);
  tap(q, "geo_encoding_volume", geoVolume);

  ocl::Tensor logits(rt, {1, 1, D, h, w});
  classifier_.forward(q, geoVolume, logits);
  ocl::Tensor disp(rt, {1, 1, h, w});
  ops::disparityRegression(q, logits.reshaped({1, D, h, w}), disp);
  tap(q, "classifier_logits", logits.reshaped({1, D, h, w}));
  tap(q, "init_disp", disp);
  tap(q, "disp_low_iters", disp);
  tap("init_disp_up", [&] { return initialDispUp(q, left0, stem2x, disp); });

  const auto cnet = cnet_.forward(q, image1);
  igev::GruLevels levels;
  for (int l = 0; l < 3; ++l) {
    levels.net[l] = ocl::Tensor(rt, cnet[l][0].shape());
    ops::activation(q, cnet[l][0], levels.net[l], ops::Act::Tanh);
    ocl::Tensor inp(rt, cnet[l][1].shape());
    ops::activation(q, cnet[l][1], inp, ops::Act::ReLU);
    levels.context[l] = ocl::Tensor(rt, contextZqr_[l].outputShape(inp.shape()));
    contextZqr_[l].forward(q, inp, levels.context[l]);
    for (int k = 0; k < 2; ++k) tap(q, "cnet_l" + std::to_string(l) + "_" + std::to_string(k), cnet[l][k]);
  }

  const ops::GeoEncodingPyramid geo = ops::geoEncodingPyramid(q, geoVolume, matchLeft, matchRight, kCorrLevels);
  ocl::Tensor geoFeat(rt, {1, kGeoChannels, h, w}), maskFeat(rt, {1, 32, h, w});
  for (int it = 0; it < iters; ++it) {
    ops::geoEncodingLookup(q, geo, disp, geoFeat);
    const Tap first = it == 0 ? tap : Tap();
    first(q, "geo_feat_iter0", geoFeat);
    updateBlock_.step(q, levels, geoFeat, disp, maskFeat);
    for (int l = 0; l < 3; ++l) first(q, "net_l" + std::to_string(l) + "_iter1", levels.net[l]);
    tap(q, "disp_low_iters", disp);
    tap("disp_up_iters", [&] { return upsampledDisparity(q, maskFeat, stem2x, disp, Tap()); });
  }
  tap(q, "mask_feat_4", maskFeat);
  return upsampledDisparity(q, maskFeat, stem2x, disp, tap);
}

ocl::Tensor IgevStereo::forward(ocl::Queue& q, const ocl::Tensor& left, const ocl::Tensor& right, int iters) const {
  if (left.rank() != 4 || left.shape() != right.shape())
    throw std::invalid_argument("IgevStereo: left " + ocl::shapeString(left.shape()) + " and right " +
                                ocl::shapeString(right.shape()) + " must be (1,3,H,W) of one size");
  const ops::Padding p = ops::inputPadderPadding(left.dim(2), left.dim(3), 32);
  if (p.none()) return forwardPadded(q, left, right, iters);
  ocl::Runtime& rt = *q.runtime;
  ocl::Tensor l(rt, ops::paddedShape(left.shape(), p)), r(rt, l.shape());
  ops::pad(q, left, l, p);
  ops::pad(q, right, r, p);
  const ocl::Tensor disp = forwardPadded(q, l, r, iters);
  ocl::Tensor out(rt, {1, 1, left.dim(2), left.dim(3)});
  ops::unpad(q, disp, out, p);
  return out;
}

}  // namespace bidacl::net
