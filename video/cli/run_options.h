#pragma once
#include <memory>
#include <string>
#include <vector>

#include "video/cli/args.h"
#include "video/input/stereo_source.h"
#include "video/output/output_set.h"
#include "video/pipeline/classic_pipeline.h"

namespace bidacl::cli {

// The option groups every processing command shares, so `run`, `stabilize`, `eval`
// and the network methods take their inputs and outputs the same way.
std::vector<Option> inputOptions();
std::vector<Option> outputOptions();
std::vector<Option> runtimeOptions();
// --overwrite: replace an existing non-empty --out (io::OutputDir).
Option overwriteOption();

// The input files and directories the options name (frames, videos, disparities,
// calibration, checkpoints): outputs may be none of them nor lie inside one.
std::vector<std::string> inputPaths(const Args& args);
// Before any work: --out is given and may be written (io::checkOutputDir, with
// --overwrite), and --summary and --trace, where given, are files that can be written
// and are not inputs.
void checkOutputPaths(const Args& args, const std::vector<std::string>& inputs);

// The size of the input before --resize (outputs are written at this size).
struct InputSize {
  int height = 0, width = 0;
};
// The stereo input the options name, with --frames and --resize applied; throws with
// the option or file at fault.
std::unique_ptr<input::StereoSource> openInput(const Args& args, InputSize& original);
output::OutputOptions outputSettings(const Args& args);

// Writes the JSON summary of a run (stdout unless --summary names a file) and the
// Chrome trace when --trace is given.
void reportRun(const Args& args, const std::string& method, const pipeline::RunReport& report);

// A sink that brings each frame back to the input resolution (disparity values scaled
// by the width ratio) and writes it; progress is advanced per frame.
class Progress;
pipeline::FrameSink resizingSink(output::OutputSet& outputs, const input::StereoSource& source, InputSize original,
                                 Progress& progress);
// The same for confidence maps; empty when --confidence is not asked for.
std::function<void(int, const ref::HostTensor&)> confidenceSink(output::OutputSet& outputs,
                                                                const input::StereoSource& source, InputSize original);

}  // namespace bidacl::cli
