#include "net/raft/sep_conv_gru.h"

namespace bidacl::net {

SepConvGRU::SepConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden, int input)
    : horizontal_(rt, scope, hidden, input, 1, 5, "1"), vertical_(rt, scope, hidden, input, 5, 1, "2") {}

::cl::Event SepConvGRU::forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx,
                                const ocl::Events& wait) const {
  horizontal_.forward(q, h, hx, nullptr, wait);
  return vertical_.forward(q, h, hx);
}

}  // namespace bidacl::net
