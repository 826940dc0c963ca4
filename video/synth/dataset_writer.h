#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "video/synth/photometric.h"
#include "video/synth/renderer.h"
#include "video/synth/scene_generator.h"

namespace bidacl::synth {

// A dataset of `sequences` random scenes (layout.h), sequence i generated from
// sequenceSeed(seed, i): a sequence does not change when more are requested.
struct DatasetOptions {
  std::string out;
  bool overwrite = false;  // replace a non-empty existing `out` (io::OutputDir)
  int sequences = 1;
  uint64_t seed = 1;
  SceneOptions scene;
  Effects effects;
  int threads = 0;  // render threads (≤ 0: one per core)
};

uint64_t sequenceSeed(uint64_t seed, int index);

// "256x512" → {256, 512}; throws std::invalid_argument saying what a size looks like,
// naming `what` (the option or setting) first.
std::pair<int, int> parseSize(const std::string& text, const std::string& what = "synth");

// Throws std::invalid_argument naming the first unusable setting.
void validate(const DatasetOptions& options);

struct SequenceReport {
  std::string name;
  int frames = 0;
  double renderSeconds = 0, writeSeconds = 0;
};

// Writes one rendered sequence into the existing directory `dir`.
SequenceReport writeSequence(const Scene& scene, const Effects& effects, int frames, const std::string& dir,
                             const std::string& settingsJson, int threads);

// Writes the whole dataset atomically (io::OutputDir: it appears in `out` only when
// complete). Refuses, before rendering, to replace a sequence already in `out`.
// `progress` is told about each sequence when it is written.
void writeDataset(const DatasetOptions& options, const std::function<void(const SequenceReport&)>& progress = {});

}  // namespace bidacl::synth
