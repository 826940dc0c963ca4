#pragma once
#include <string>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// A convolutional GRU of the RAFT family (RAFT's and RAFT-Stereo's `ConvGRU`, each half
// of RAFT's `SepConvGRU`): with hx = concat(h, x),
//   z = σ(convz(hx) + cz), r = σ(convr(hx) + cr), q = tanh(convq(concat(r·h, x)) + cq),
//   h = (1 − z)·h + z·q,
// the context terms (cz, cr, cq) only in RAFT-Stereo. Keys `convz<suffix>`,
// `convr<suffix>`, `convq<suffix>`, each (hidden, hidden + input, kh, kw). convz and
// convr run as one convolution of 2·hidden outputs (they read the same input); convq
// as its x half, beside them (ConvLayer::forwardBeside: x is transformed once), and its
// r·h half, which adds the bias and the x half: q = tanh((convq_h(r·h) + b) + (convq_x(x) + cq)).
class ConvGRU {
 public:
  ConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input, int kh = 3, int kw = 3,
          const std::string& suffix = "");

  int hidden() const { return hidden_; }
  int input() const { return zr_.inChannels() - hidden_; }
  // h (1, hidden, H, W), updated in place. hx (1, hidden + input, H, W) holds x in its
  // channels [hidden, hidden + input); its first `hidden` channels are the GRU's scratch
  // (h, then r·h), so the caller writes x there once and the halves of a SepConvGRU can
  // share one buffer. context: (1, 3·hidden, H, W) = concat(cz, cr, cq), or null.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx, const ocl::Tensor* context = nullptr,
                      const ocl::Events& wait = {}) const;

 private:
  ConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input, int kh, int kw, const std::string& suffix,
          const ref::HostTensor& q);

  int hidden_;
  ops::Conv2d zr_, qx_, qh_;
};

}  // namespace bidacl::net
