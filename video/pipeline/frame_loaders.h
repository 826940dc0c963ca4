#pragma once
#include "video/input/stereo_source.h"
#include "video/pipeline/network_pipeline.h"

namespace bidacl::pipeline {

// Left and right frames of a source (reads serialised: video decoders are sequential).
FrameLoader stereoFrames(input::StereoSource& source);
// Left frames with SGBM's disparity as the per-frame method (sgbm+stabilizer): SGBM's
// invalid pixels (left–right check, no texture, the left border) are filled as
// classic::fillInvalid documents — along each row with the farther (smaller) of the
// valid disparities at the ends of the hole — since the stabilizer needs a dense map.
FrameLoader sgbmFrames(input::StereoSource& source);

}  // namespace bidacl::pipeline
