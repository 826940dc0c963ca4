#include "video/pipeline/frame_loaders.h"

#include <memory>
#include <mutex>

namespace bidacl::pipeline {

FrameLoader stereoFrames(input::StereoSource& source) {
  auto mutex = std::make_shared<std::mutex>();
  return [&source, mutex](int f) {
    std::lock_guard<std::mutex> lock(*mutex);
    auto [left, right] = source.read(f);
    return LoadedFrame{std::move(left), std::move(right), {}};
  };
}

}  // namespace bidacl::pipeline
