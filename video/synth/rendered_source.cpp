#include "video/synth/rendered_source.h"

#include "video/synth/scene_generator.h"

namespace bidacl::synth {

RenderedSource::RenderedSource(int height, int width, int frames, uint64_t seed) {
  height_ = height;
  width_ = width;
  SceneOptions o;
  o.height = height;
  o.width = width;
  o.frames = frames;
  const auto scene = generateScene(o, seed);
  for (int t = 0; t < frames; ++t) frames_.push_back(renderFrame(scene, Effects{}, t, frames));
}

}  // namespace bidacl::synth
