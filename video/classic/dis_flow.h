#pragma once
#include "net/reference/host_tensor.h"

namespace bidacl::classic {

// OpenCV's DIS optical flow (Kroeger et al.), the weight-free flow: flow(a→b) as
// (2, H, W), channel 0 = x, mapping pixel p of frame a to p + flow in frame b
// (docs/release-conventions.md#flow-directions). Frames are (3, H, W) RGB 0..255.
enum class DisPreset { UltraFast, Fast, Medium };
ref::HostTensor disFlow(const ref::HostTensor& a, const ref::HostTensor& b, DisPreset preset = DisPreset::Medium);

}  // namespace bidacl::classic
