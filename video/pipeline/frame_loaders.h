#pragma once
#include "video/input/stereo_source.h"
#include "video/pipeline/network_pipeline.h"

namespace bidacl::pipeline {

// Left and right frames of a source (reads serialised: video decoders are sequential).
FrameLoader stereoFrames(input::StereoSource& source);

}  // namespace bidacl::pipeline
