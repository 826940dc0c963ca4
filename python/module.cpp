// bidacl from Python: the methods of `bidacl run`, `stabilize` and `flow` on NumPy
// arrays, the paper's metrics and the OpenCL devices. Errors are the library's
// exceptions with the command line's messages (ValueError for bad arguments,
// RuntimeError otherwise); options keep the command line's names with '_' for '-'.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <functional>
#include <optional>
#include <stdexcept>

#include "cl/device.h"
#include "net/raft/raft.h"
#include "python/arrays.h"
#include "python/progress_relay.h"
#include "python/runtimes.h"
#include "video/input/disparity_frames.h"
#include "video/metrics/dis_flow_source.h"
#include "video/metrics/evaluate.h"
#include "video/metrics/raft_flow_source.h"
#include "video/pipeline/flow_run.h"
#include "video/pipeline/run_method.h"
#include "video/pipeline/run_settings.h"
#include "video/pipeline/stabilizer_run.h"

namespace bidacl::python {
namespace {

using Optional = std::optional<int>;

// --iters, --window and the weight options checked as the command line checks them
// (video/pipeline/run_settings.h), its messages after the command's name; unset is the
// method's default.
void checkSetting(const std::string& command, const std::function<void()>& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(command + ": " + e.what());
  }
}

int rangeSetting(const std::string& command, const pipeline::IntegerRange& range, Optional value, int unset) {
  if (value) checkSetting(command, [&] { pipeline::checkRange(range, *value); });
  return value.value_or(unset);
}

pipeline::WeightChoice weightChoice(const std::string& command, const std::optional<std::string>& file,
                                    bool deterministic, bool nonStrict, const char* option) {
  const pipeline::WeightChoice choice{file.value_or(""), deterministic, !nonStrict, option};
  checkSetting(command, [&] { pipeline::checkWeightChoice(choice); });
  return choice;
}

// A sink that copies each (C, H, W) frame into frame `index` of `out` as (H, W[, C]).
void place(float* out, int index, const ref::HostTensor& frame) {
  const size_t plane = static_cast<size_t>(frame.shape[1]) * frame.shape[2], channels = frame.shape[0];
  float* first = out + static_cast<size_t>(index) * plane * channels;
  for (size_t c = 0; c < channels; ++c)
    for (size_t p = 0; p < plane; ++p) first[p * channels + c] = frame.data[c * plane + p];
}

py::object run(const py::object& left, const py::object& right, const std::string& method,
               const std::optional<std::string>& weights, const std::optional<std::string>& stabilizerWeights,
               Optional iters, Optional window, Optional chunk, Optional lookahead, bool causal, bool confidence,
               bool nonStrict, bool deterministicWeights, const std::string& device, std::optional<double> maxMemory,
               const py::object& progress) {
  pipeline::RunSettings s;
  s.method = method;
  pipeline::checkMethod(method);
  s.network.weights = weightChoice("run", weights, deterministicWeights, nonStrict, "--weights");
  s.network.stabilizerWeights = weightChoice("run", stabilizerWeights, deterministicWeights, nonStrict, "--stabilizer-weights");
  s.network.iters = rangeSetting("run", pipeline::kItersRange, iters, 0);
  s.network.window = rangeSetting("run", pipeline::kWindowRange, window, -1);
  s.chunk = chunk;
  s.lookahead = lookahead;
  s.causal = causal;
  s.confidence = confidence;
  py::array keepLeft, keepRight;
  auto source = input::openArrays(frameArray(left, "left", keepLeft), frameArray(right, "right", keepRight));
  const int T = source->frameCount(), H = source->height(), W = source->width();
  auto disparity = resultArray(T, H, W);
  auto confidenceMaps = resultArray(confidence ? T : 0, H, W);
  float* const d = disparity.mutable_data();
  float* const c = confidenceMaps.mutable_data();
  ProgressRelay relay(progress, T);
  pipeline::RunCallbacks callbacks;
  callbacks.start = [&] {
    relay.start();
    pipeline::RunAttempt attempt;
    attempt.frames = [&](int f, const ref::HostTensor&, const ref::HostTensor& frame) {
      place(d, f, frame);
      relay.advance();
    };
    if (confidence) attempt.confidence = [c](int f, const ref::HostTensor& frame) { place(c, f, frame); };
    return attempt;
  };
  callbacks.retrying = [&](const std::string& note) { relay.warn(note); };
  relay.call([&] {
    RuntimeLease lease(device, maxMemory);
    pipeline::runMethod(lease.runtime(), *source, s, callbacks);
  });
  if (confidence) return py::make_tuple(disparity, confidenceMaps);
  return std::move(disparity);
}

py::array_t<float> stabilize(const py::object& left, const py::object& disparity,
                             const std::optional<std::string>& weights, int window, bool nonStrict,
                             bool deterministicWeights, const std::string& device, std::optional<double> maxMemory,
                             const py::object& progress) {
  py::array keep;
  const auto images = frameArray(left, "left", keep);
  images.check();
  const auto maps = floatArray(disparity, "disparity", 3, "(T, H, W) of positive disparities");
  const int T = images.frames, H = images.height, W = images.width;
  if (maps.shape(0) != T || maps.shape(1) != H || maps.shape(2) != W)
    throw std::invalid_argument("disparity must be (T, H, W) like left's frames: (" + std::to_string(T) + ", " +
                                std::to_string(H) + ", " + std::to_string(W) + ")");
  const pipeline::FrameLoader load = [&](int f) {
    pipeline::LoadedFrame frame;
    frame.left = images.frame(f);
    frame.disparity = input::denseDisparity(frameOf(maps, f, {1, H, W}), "disparity frame " + std::to_string(f));
    for (auto& v : frame.disparity.data) v = -v;
    return frame;
  };
  auto out = resultArray(T, H, W);
  float* const o = out.mutable_data();
  ProgressRelay relay(progress, T);
  pipeline::RunCallbacks callbacks;
  callbacks.start = [&] {
    relay.start();
    return pipeline::RunAttempt{[&](int f, const ref::HostTensor&, const ref::HostTensor& frame) {
                                  place(o, f, frame);
                                  relay.advance();
                                },
                                {}};
  };
  callbacks.retrying = [&](const std::string& note) { relay.warn(note); };
  const pipeline::StabilizeSettings settings{weightChoice("stabilize", weights, deterministicWeights, nonStrict, "--weights"),
                                             rangeSetting("stabilize", pipeline::kStabilizeWindowRange, window, 0)};
  relay.call([&] {
    RuntimeLease lease(device, maxMemory);
    pipeline::runStabilizer(lease.runtime(), T, H, W, load, settings, callbacks);
  });
  return out;
}

py::tuple flow(const py::object& left, const std::string& method, const std::optional<std::string>& weights,
               Optional iters, bool nonStrict, bool deterministicWeights, const std::string& device,
               std::optional<double> maxMemory, const py::object& progress) {
  py::array keep;
  const auto images = frameArray(left, "left", keep);
  images.check();
  const int T = images.frames, H = images.height, W = images.width;
  const pipeline::FlowSettings settings{method, weightChoice("flow", weights, deterministicWeights, nonStrict, "--weights"),
                                        rangeSetting("flow", pipeline::kItersRange, iters, 0)};
  const pipeline::FrameLoader load = [&](int f) { return pipeline::LoadedFrame{images.frame(f), {}, {}}; };
  auto ahead = resultArray(T - 1, H, W, 2), behind = resultArray(T - 1, H, W, 2);
  float* const a = ahead.mutable_data();
  float* const b = behind.mutable_data();
  ProgressRelay relay(progress, T - 1);
  const pipeline::PairSink pairs = [&](int f, const ref::HostTensor& forward, const ref::HostTensor& backward) {
    place(a, f, forward);
    place(b, f, backward);
    relay.advance();
  };
  relay.call([&] {
    RuntimeLease lease(device, maxMemory);
    pipeline::runFlow(lease.runtime(), T, H, W, load, settings, pairs);
  });
  return py::make_tuple(ahead, behind);
}

// T,C,H,W host tensor of a (T, H, W[, C]) array.
ref::HostTensor planar(const py::array_t<float>& a, int channels) {
  const int T = static_cast<int>(a.shape(0)), H = static_cast<int>(a.shape(1)), W = static_cast<int>(a.shape(2));
  ref::HostTensor t({T, channels, H, W});
  const size_t plane = static_cast<size_t>(H) * W;
  const float* in = a.data();
  for (int f = 0; f < T; ++f)
    for (size_t p = 0; p < plane; ++p)
      for (int c = 0; c < channels; ++c)
        t.data[(static_cast<size_t>(f) * channels + c) * plane + p] = in[(static_cast<size_t>(f) * plane + p) * channels + c];
  return t;
}

py::dict metrics(const py::object& left, const py::object& disparity, const py::object& groundTruth,
                 double focalBaseline, const py::object& valid, const py::object& flow,
                 const std::optional<std::string>& flowWeights, bool deterministicWeights, const std::string& device) {
  py::array keep;
  const auto images = frameArray(left, "left", keep);
  images.check();
  const int T = images.frames, H = images.height, W = images.width;
  if (T < 2) throw std::invalid_argument("the metrics need at least 2 frames, got " + std::to_string(T));
  auto map = [&](const py::object& o, const char* name) {
    const auto a = floatArray(o, name, 3, "(T, H, W)");
    if (a.shape(0) != T || a.shape(1) != H || a.shape(2) != W)
      throw std::invalid_argument(std::string(name) + " must be (T, H, W) like left's frames");
    return planar(a, 1);
  };
  const ref::HostTensor rgb = planar(floatArray(left, "left", 4, "(T, H, W, 3)"), 3);
  const ref::HostTensor prediction = map(disparity, "disparity"), truth = map(groundTruth, "ground_truth");
  ref::HostTensor mask(truth.shape);
  if (valid.is_none())
    for (size_t k = 0; k < truth.data.size(); ++k) mask.data[k] = truth.data[k] > 0 ? 1.f : 0.f;  // NaN: invalid
  else
    mask = map(valid, "valid");
  std::optional<metrics::ReplayFlowSource> given;
  if (!py::isinstance<py::str>(flow)) {
    const auto flows = floatArray(flow, "flow", 4, "(T-1, H, W, 2) of flows t -> t+1");
    if (flows.shape(0) != T - 1 || flows.shape(1) != H || flows.shape(2) != W || flows.shape(3) != 2)
      throw std::invalid_argument("flow must be (T-1, H, W, 2): the flow of each frame to the next");
    given.emplace(planar(flows, 2));
  }
  const std::string flowName = given ? "" : flow.cast<std::string>();
  if (!given && flowName != "dis" && flowName != "raft")
    throw std::invalid_argument("flow must be 'dis', 'raft' or an array of flows, got '" + flowName + "'");
  metrics::MetricSet result;
  {
    py::gil_scoped_release nogil;
    metrics::DisFlowSource dis, disDepth;
    const metrics::Sequence sequence{rgb, prediction, truth, mask, focalBaseline};
    if (flowName == "raft") {
      RuntimeLease lease(device, std::nullopt);
      const auto raft = pipeline::loadNetwork<net::Raft>(
          lease.runtime(), weightChoice("eval", flowWeights, deterministicWeights, false, "--metric-flow-weights"), "raft");
      metrics::RaftFlowSource byRaft(lease.runtime(), *raft);
      result = metrics::evaluateSequence(sequence, byRaft, byRaft);
    } else {
      result = metrics::evaluateSequence(sequence, given ? static_cast<metrics::FlowSource&>(*given) : dis, disDepth);
    }
  }
  py::dict out;
  for (const auto& [name, value] : result.entries()) out[py::str(name)] = value;
  return out;
}

py::list devices() {
  py::list out;
  const auto chosen = ocl::selectDevice();
  for (const auto& d : ocl::listDevices()) {
    py::dict e;
    e["id"] = std::to_string(d.platformIndex) + ":" + std::to_string(d.deviceIndex);
    e["name"] = d.name;
    e["platform"] = d.platform;
    e["type"] = d.type;
    e["compute_units"] = d.computeUnits;
    e["memory_bytes"] = d.globalMemBytes;
    e["max_allocation_bytes"] = d.maxAllocBytes;
    e["local_memory_bytes"] = d.localMemBytes;
    e["opencl_c"] = d.openclC;
    e["fp16"] = d.fp16;
    e["driver"] = d.driver;
    e["selected"] = d.platformIndex == chosen.platformIndex && d.deviceIndex == chosen.deviceIndex;
    out.append(e);
  }
  return out;
}

}  // namespace
}  // namespace bidacl::python

PYBIND11_MODULE(bidacl, m) {
  using namespace bidacl::python;
  using py::arg;
  m.doc() = "bidacl: temporally consistent disparity videos from rectified stereo videos, on any OpenCL device";
  m.attr("__version__") = BIDACL_VERSION;
  m.attr("methods") = bidacl::pipeline::methodNames();
  m.def("run", &run, arg("left"), arg("right"), arg("method") = "sgbm+filter", py::kw_only(),
        arg("weights") = py::none(), arg("stabilizer_weights") = py::none(), arg("iters") = py::none(),
        arg("window") = py::none(), arg("chunk") = py::none(), arg("lookahead") = py::none(), arg("causal") = false,
        arg("confidence") = false, arg("non_strict") = false, arg("deterministic_weights") = false,
        arg("device") = "", arg("max_memory") = py::none(), arg("progress") = py::none(),
        "Disparity video of a rectified stereo video, as `bidacl run`.\n\n"
        "left, right: (T, H, W, 3) RGB frames, uint8 or float on the uint8 scale (0..255).\n"
        "method: one of bidacl.methods. Options as `bidacl run --help` (iters, window, chunk, ...).\n"
        "progress: called as progress(done, total) after each frame.\n"
        "Returns (T, H, W) float32 positive disparities in pixels; with confidence=True\n"
        "(sgbm, sgbm+filter) a pair (disparity, confidence in [0, 1]).");
  m.def("stabilize", &stabilize, arg("left"), arg("disparity"), py::kw_only(), arg("weights") = py::none(),
        arg("window") = 50, arg("non_strict") = false, arg("deterministic_weights") = false, arg("device") = "",
        arg("max_memory") = py::none(), arg("progress") = py::none(),
        "BiDAStabilizer on your own per-frame disparities, as `bidacl stabilize`.\n\n"
        "left: (T, H, W, 3) RGB frames; disparity: (T, H, W) positive disparities (0 = invalid,\n"
        "filled as the command fills them). Returns the stabilized (T, H, W) float32 disparities.");
  m.def("flow", &flow, arg("left"), py::kw_only(), arg("method") = "searaft", arg("weights") = py::none(),
        arg("iters") = py::none(), arg("non_strict") = false, arg("deterministic_weights") = false,
        arg("device") = "", arg("max_memory") = py::none(), arg("progress") = py::none(),
        "Optical flow of consecutive frames in both directions, as `bidacl flow`.\n\n"
        "Returns (forward, backward), each (T-1, H, W, 2) float32 (x, y): forward[i] is the flow\n"
        "from frame i to i+1, backward[i] the flow from frame i+1 to i.");
  m.def("metrics", &metrics, arg("left"), arg("disparity"), arg("ground_truth"), py::kw_only(),
        arg("focal_baseline"), arg("valid") = py::none(), arg("flow") = "dis", arg("flow_weights") = py::none(),
        arg("deterministic_weights") = false, arg("device") = "",
        "The paper's metrics of one sequence, as `bidacl eval` computes them, as a dict.\n\n"
        "left: (T, H, W, 3) frames; disparity, ground_truth, valid: (T, H, W) (valid defaults to\n"
        "ground_truth > 0); focal_baseline: f*B for the depth metrics. flow: the optical flow of\n"
        "OPW/RTC: 'dis' (OpenCV DIS), 'raft' (RAFT, 20 iterations, from flow_weights, as\n"
        "--metric-flow raft) or a (T-1, H, W, 2) array of the flows t -> t+1 (e.g. the ground truth).");
  m.def("devices", &devices, "The OpenCL devices as `bidacl devices` lists them; 'selected' marks the default.");
}
