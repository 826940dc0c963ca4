#pragma once
#include "net/raft_family/conv_gru.h"

namespace bidacl::net {

// RAFT's SepConvGRU (third_party/RAFT/core/update.py): a GRU with 1×5 kernels (`convz1`, `convr1`, `convq1`), then
// one with 5×1 kernels (`…2`), on the same input x.
class SepConvGRU {
 public:
  SepConvGRU(ocl::Runtime& rt, const ParamScope& scope, int hidden = 128, int input = 256);
  // h and hx as ConvGRU::forward (hx = [scratch | x]).
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx, const ocl::Events& wait = {}) const;

 private:
  ConvGRU horizontal_, vertical_;
};

}  // namespace bidacl::net
