#pragma once
#include <utility>
#include <vector>

#include "video/input/stereo_source.h"
#include "video/synth/renderer.h"

namespace bidacl::synth {

// A generated scene rendered once up front and served from memory, so a pipeline's
// timing excludes the renderer; the ground-truth disparities stay at hand.
class RenderedSource : public input::StereoSource {
 public:
  RenderedSource(int height, int width, int frames, uint64_t seed = 3);
  int frameCount() const override { return static_cast<int>(frames_.size()); }
  std::pair<ref::HostTensor, ref::HostTensor> read(int i) override { return {frames_.at(i).left, frames_.at(i).right}; }
  std::string frameName(int i) const override { return std::to_string(i); }
  const RenderedFrame& frame(int i) const { return frames_.at(i); }

 private:
  std::vector<RenderedFrame> frames_;
};

}  // namespace bidacl::synth
