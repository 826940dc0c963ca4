#pragma once
#include "video/pipeline/network_weights.h"

namespace bidacl::pipeline {

// What the command line sets for a network method (bidacl run, stabilize, flow).
struct NetworkSettings {
  WeightChoice weights;            // the per-frame, video or flow network (--weights)
  WeightChoice stabilizerWeights;  // BiDAStabilizer (--stabilizer-weights)
  int iters = 0;                   // 0: the method's default
  int window = -1;                 // -1: the method's default; BiDAStereo: 0 = the whole sequence
};

}  // namespace bidacl::pipeline
