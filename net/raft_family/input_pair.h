#pragma once
#include <string>

#include "net/ops/pad.h"

namespace bidacl::net {

// The input of RAFT and RAFT-Stereo: two (1,3,H,W) RGB 0..255 images of one size,
// padded (replicate, the release's InputPadder) and normalised to 2·x/255 − 1 as one
// (2,3,Hp,Wp) batch.
struct InputPair {
  ocl::Tensor images;
  ops::Padding pad;
  // x (N,C,Hp,Wp) cropped back to H×W (x itself when nothing was padded).
  ocl::Tensor cropped(ocl::Queue& q, const ocl::Tensor& x) const;
};

// Checks the images and iters (errors begin with `network`) and pads by padding(H, W).
InputPair inputPair(ocl::Queue& q, const std::string& network, const ocl::Tensor& first, const ocl::Tensor& second,
                    int iters, ops::Padding (*padding)(int64_t h, int64_t w));

}  // namespace bidacl::net
