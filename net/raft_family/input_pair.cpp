#include "net/raft_family/input_pair.h"

#include <stdexcept>

#include "net/ops/elementwise.h"

namespace bidacl::net {

InputPair inputPair(ocl::Queue& q, const std::string& network, const ocl::Tensor& first, const ocl::Tensor& second,
                    int iters, ops::Padding (*padding)(int64_t h, int64_t w)) {
  const ocl::Shape& s = first.shape();
  if (s.size() != 4 || s[0] != 1 || s[1] != 3 || second.shape() != s)
    throw std::invalid_argument(network + ": images must be two (1,3,H,W) tensors of one size, got " +
                                ocl::shapeString(s) + " and " + ocl::shapeString(second.shape()));
  if (iters < 1) throw std::invalid_argument(network + ": iters must be at least 1, got " + std::to_string(iters));
  InputPair in;
  in.pad = padding(s[2], s[3]);
  const ocl::Shape padded = ops::paddedShape(s, in.pad);
  in.images = ocl::Tensor(*q.runtime, {2, 3, padded[2], padded[3]});
  ops::pad(q, first, in.images.items(0, 1), in.pad);
  ops::pad(q, second, in.images.items(1, 1), in.pad);
  ops::affine(q, in.images, in.images, 2.f / 255.f, -1.f);
  return in;
}

ocl::Tensor InputPair::cropped(ocl::Queue& q, const ocl::Tensor& x) const {
  if (pad.none()) return x;
  ocl::Tensor out(*q.runtime, {x.dim(0), x.dim(1), x.dim(2) - pad.top - pad.bottom, x.dim(3) - pad.left - pad.right});
  ops::unpad(q, x, out, pad);
  return out;
}

}  // namespace bidacl::net
