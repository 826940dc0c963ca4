#pragma once
#include "net/bidastabilizer/bida_stabilizer.h"
#include "video/pipeline/network_pipeline.h"

namespace bidacl::pipeline {

// BiDAStabilizer as the executor's pair and window stages, as its forward_batch computes
// it: frames and disparities padded to /32 (InputPadder, replicate); per pair, SEA-RAFT
// flows both ways (computed once for windows that share the pair: with batch-statistics
// norms a pair's flows depend on that pair alone); per window, the temporal part,
// cropped back to height × width.
void addStabilizer(NetworkStages& stages, ocl::Runtime& rt, const net::BiDAStabilizer& stabilizer, int height,
                   int width);

}  // namespace bidacl::pipeline
