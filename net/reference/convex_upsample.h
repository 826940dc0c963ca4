#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::ref {

// RAFT's upsample_flow: softmax over the (9, r, r) view of mask, unfold(valueScale·flow,
// 3×3, padding 1), weighted sum, output pixel (y·r+i, x·r+j).
HostTensor convexUpsample(const HostTensor& flow, const HostTensor& mask, int rate, float valueScale);

// IGEV's context_upsample: unfold(valueScale·disp, 3×3, padding 1), nearest ×rate, times
// softmax(logits) over the 9 channels, summed.
HostTensor contextUpsample(const HostTensor& disp, const HostTensor& logits, int rate, float valueScale);

}  // namespace bidacl::ref
