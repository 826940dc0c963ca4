#pragma once
#include <cstdint>

#include "cl/runtime.h"
#include "net/ops/activation.h"

namespace bidacl::ops {

// How panels hold their inputs (kernels/conv_panels.cl, LAYOUT): Winograd-transformed
// tiles with taps over frames, im2col's copy of every tap, one row segment per block
// that a kernel of one row reads at each of its taps, or the rows of a strip of blocks
// that a kernel of one column reads.
enum class PanelLayout { Winograd = 0, Im2col = 1, RowSegments = 2, ColumnStrips = 3 };

// The matrix products over packed panels (kernels/conv_panels.cl), shared by the
// Winograd path and the im2col path of CPU convolutions: ob output channels × 16
// lanes per work-item, kt taps over the panels' frames (Winograd) or within them,
// summed into an image with the bias, the residual and act; strip: blocks per column
// strip (ColumnStrips).
ocl::Kernel panelProducts(ocl::Runtime& rt, int ob, int kt, Act act, bool residual, PanelLayout layout,
                          int strip = 1);

// The scratch of one chunk of panels (and products), in floats: a chunk's values are
// still in the last-level cache when the next stage reads them, and one size for
// every layer lets the pool hand each convolution the buffer the previous one freed.
constexpr int64_t kPanelChunkFloats = int64_t{2} << 20;

}  // namespace bidacl::ops
