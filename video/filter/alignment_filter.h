#pragma once
#include "cl/runtime.h"

namespace bidacl::filter {

// Parameters of the bidirectional alignment filter (kernels/alignment_filter.cl). The
// defaults were chosen on `bidacl synth` seeds 6–15 (256×512, 10 frames; SGBM + DIS),
// never on seeds 1–5, which the README's table reports: against its own input (SGBM,
// holes filled) EPE 1.425 → 1.284 and TEPE 1.184 → 0.506 there, lower on every one of
// the ten. A wider edge gate (5 px rather than 3) lets more of the past through; wider
// still, or a weaker photometric gate, raised EPE on some sequences.
struct FilterParams {
  float decay = 0.9f;     // confidence carried per frame (bounds how far the past reaches)
  float edgePx = 5.0f;    // a departure from the measurement beyond max(edgePx, edgeRel·d)
  float edgeRel = 0.05f;  //   counts as a moving edge and stops the propagation
  float fbSigma = 3.0f;   // forward–backward flow disagreement (pixels) that halves trust ≈ 1.2σ
  float maxConf = 8.0f;   // cap on the state's confidence (keeps it responsive)
  // k of the occlusion weight exp(−k·‖I_t − Â‖/255); the paper's OPW uses 50, which on
  // noisy frames (σ ≈ 2/255 per channel) already stops most propagation.
  float photometric = 10.0f;
};

// One recursive step at frame t (all (1,·,H,W) tensors of one size):
// state/conf: the pass's state at the neighbour frame; imgPrev/img: (1,3,H,W) RGB of the
// neighbour and of t; meas/valid: t's measurement and its confidence (0..1);
// flow: t → neighbour, flowBack: neighbour → t.
::cl::Event filterStep(ocl::Queue& q, const ocl::Tensor& state, const ocl::Tensor& conf, const ocl::Tensor& imgPrev,
                       const ocl::Tensor& img, const ocl::Tensor& meas, const ocl::Tensor& valid,
                       const ocl::Tensor& flow, const ocl::Tensor& flowBack, const ocl::Tensor& stateOut,
                       const ocl::Tensor& confOut, const FilterParams& p, const ocl::Events& wait = {});

// The start of a pass, at a frame without a neighbour: state = meas, conf = valid.
::cl::Event filterStart(ocl::Queue& q, const ocl::Tensor& meas, const ocl::Tensor& valid, const ocl::Tensor& stateOut,
                        const ocl::Tensor& confOut, const ocl::Events& wait = {});

// Fuses the forward and backward states of one frame with its measurement; also writes
// a per-pixel confidence in [0, 1) (1 − exp(−fused information)).
::cl::Event filterFuse(ocl::Queue& q, const ocl::Tensor& sf, const ocl::Tensor& cf, const ocl::Tensor& sb,
                       const ocl::Tensor& cb, const ocl::Tensor& meas, const ocl::Tensor& valid, const ocl::Tensor& out,
                       const ocl::Tensor& confidence, const ocl::Events& wait = {});

}  // namespace bidacl::filter
