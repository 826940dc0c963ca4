#include "net/bidastereo/fnet.h"

#include <algorithm>

#include "net/bidastereo/frame_chunk.h"
#include "net/ops/copy.h"

namespace bidacl::net {
namespace {
BasicEncoderConfig config() {
  BasicEncoderConfig c;
  c.norm = NormKind::Instance;
  c.stemStride = 2;
  c.layer3Stride = 1;
  c.outputDim = 256;
  c.skip = Skip::Always;
  return c;
}
}  // namespace

Fnet::Fnet(ocl::Runtime& rt, const ParamScope& scope, int frameChunk) : encoder_(rt, scope, config()), chunk_(frameChunk) {}

ocl::Tensor Fnet::forward(ocl::Queue& q, const ocl::Tensor& images) const {
  ocl::Runtime& rt = *q.runtime;
  const int frames = static_cast<int>(images.dim(0));
  const int chunk = frameChunk(chunk_, (images.dim(2) / 4) * (images.dim(3) / 4));
  ocl::Tensor out;
  for (int t0 = 0; t0 < frames; t0 += chunk) {
    const int n = std::min(chunk, frames - t0);
    ocl::Tensor normalised(rt, {n, 3, images.dim(2), images.dim(3)});
    ops::affine(q, images.items(t0, n), normalised, 2.f / 255.f, -1.f);
    const ocl::Tensor f = encoder_.forward(q, normalised);
    if (frames == n) return f;
    if (out.empty()) out = ocl::Tensor(rt, {frames, f.dim(1), f.dim(2), f.dim(3)});
    ops::copy(q, f, out.items(t0, n));
  }
  return out;
}

}  // namespace bidacl::net
