#pragma once
#include <cstdint>

#include "cl/runtime.h"
#include "net/ops/activation.h"

namespace bidacl::ops {

// The matrix products over packed panels (kernels/conv_panels.cl), shared by the
// Winograd path and the im2col path of CPU convolutions: ob output channels × 16
// lanes per work-item, kt taps over the panels' frames, or (im2col) kt taps within
// the panels, summed into an image with the bias, the residual and act.
ocl::Kernel panelProducts(ocl::Runtime& rt, int ob, int kt, Act act, bool residual, bool im2col);

// The scratch of one chunk of panels (and products), in floats: a chunk's values are
// still in the last-level cache when the next stage reads them, and one size for
// every layer lets the pool hand each convolution the buffer the previous one freed.
constexpr int64_t kPanelChunkFloats = int64_t{2} << 20;

}  // namespace bidacl::ops
