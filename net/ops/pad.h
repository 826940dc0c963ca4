#pragma once
#include "cl/runtime.h"

namespace bidacl::ops {
using ocl::Events;
using ocl::Queue;
using ocl::Tensor;

// Pixels added on each side of an H×W plane.
struct Padding {
  int left = 0, right = 0, top = 0, bottom = 0;
  bool none() const { return left == 0 && right == 0 && top == 0 && bottom == 0; }
};

// InputPadder, 'sintel' mode (docs/release-conventions.md#padding): pad = ((H // d) + 1)·d − H) mod d, ⌊pad/2⌋
// on the top, the rest at the bottom; the same for W with left/right.
Padding inputPadderPadding(int64_t h, int64_t w, int divisor);
// in's shape grown by the padding in its last two dimensions.
ocl::Shape paddedShape(const ocl::Shape& in, const Padding& p);

enum class PadMode { Replicate, Zero };

// F.pad(x, (left, right, top, bottom), mode='replicate' or constant 0) of every H×W
// plane of an NCHW (or N,C,T,H,W) tensor; out has paddedShape(x.shape(), p). Views allowed.
::cl::Event pad(Queue& q, const Tensor& x, const Tensor& out, const Padding& p, PadMode mode = PadMode::Replicate,
                const Events& wait = {});
// The inverse of pad: out = x[..., p.top : H − p.bottom, p.left : W − p.right].
::cl::Event unpad(Queue& q, const Tensor& x, const Tensor& out, const Padding& p, const Events& wait = {});
// out = x[..., y0 : y0 + out's H, x0 : x0 + out's W]; the rectangle must lie inside x.
::cl::Event crop(Queue& q, const Tensor& x, const Tensor& out, int y0, int x0, const Events& wait = {});

}  // namespace bidacl::ops
