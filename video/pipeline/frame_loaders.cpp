#include "video/pipeline/frame_loaders.h"

#include <memory>
#include <mutex>

#include "video/classic/sgbm.h"

namespace bidacl::pipeline {

FrameLoader stereoFrames(input::StereoSource& source) {
  auto mutex = std::make_shared<std::mutex>();
  return [&source, mutex](int f) {
    std::lock_guard<std::mutex> lock(*mutex);
    auto [left, right] = source.read(f);
    return LoadedFrame{std::move(left), std::move(right), {}};
  };
}

FrameLoader sgbmFrames(input::StereoSource& source) {
  FrameLoader read = stereoFrames(source);
  return [read](int f) {
    LoadedFrame frame = read(f);
    const auto m = classic::sgbm(frame.left, frame.right);
    frame.disparity = classic::fillInvalid(m.disparity, m.valid);
    for (auto& v : frame.disparity.data) v = -v;
    frame.right = {};
    return frame;
  };
}

}  // namespace bidacl::pipeline
