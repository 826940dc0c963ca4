#include "video/pipeline/run_method.h"

#include <algorithm>
#include <stdexcept>

#include "video/pipeline/classic_pipeline.h"
#include "video/pipeline/network_methods.h"

namespace bidacl::pipeline {
namespace {

// The first network option the settings give, as the command line names it, or "".
std::string givenNetworkOption(const NetworkSettings& n) {
  if (!n.weights.file.empty()) return "weights";
  if (!n.stabilizerWeights.file.empty()) return "stabilizer-weights";
  if (n.iters != 0) return "iters";
  if (n.window != -1) return "window";
  if (!n.weights.strict || !n.stabilizerWeights.strict) return "non-strict";
  if (n.weights.deterministic || n.stabilizerWeights.deterministic) return "deterministic-weights";
  return "";
}

RunReport runWeightFree(ocl::Runtime& rt, input::StereoSource& source, const RunSettings& s, const RunCallbacks& c) {
  ClassicOptions o;
  o.filter = s.method == "sgbm+filter";
  o.chunk = s.chunk.value_or(o.chunk);
  o.lookahead = s.lookahead.value_or(o.lookahead);
  o.causal = s.causal;
  // A device that runs out of memory gets the run again with half the chunk, down to one
  // frame; the outputs start over, so nothing of the failed attempt is kept.
  while (true) {
    const RunAttempt attempt = c.start();
    o.confidence = attempt.confidence;
    try {
      return runClassic(rt, source, o, attempt.frames);
    } catch (const std::exception& e) {
      if (!isOutOfMemory(e) || o.chunk <= 1 || !o.filter) throw;
      o.chunk /= 2;
      o.lookahead = std::min(o.lookahead, o.chunk);
      if (c.retrying)
        c.retrying("the device ran out of memory; retrying with --chunk " + std::to_string(o.chunk) + " --lookahead " +
                   std::to_string(o.lookahead));
      rt.pool().trim();
    }
  }
}

RunReport runNetworkMethod(ocl::Runtime& rt, input::StereoSource& source, const NetworkMethod& method,
                           const RunSettings& s, const RunCallbacks& c) {
  NetworkSettings network = s.network;
  if (network.iters == 0) network.iters = method.defaultIters;
  const int window = network.window >= 0 ? network.window : method.defaultWindow;
  const auto built = method.build(rt, network);
  const auto load = built->loader(source);
  const int T = source.frameCount(), H = source.height(), W = source.width();
  RunReport report;
  retryWithSmallerWindows(
      rt, window, T, method.minimumWindow,
      [&](int w) {
        NetworkRunOptions o;
        o.frames = c.start().frames;
        report = runNetwork(rt, H, W, load, built->stages(T, H, W, w), o);
      },
      c.retrying);
  return report;
}

}  // namespace

std::string methodNames() {
  std::string list = "sgbm, sgbm+filter";
  for (const auto& m : networkMethods()) list += std::string(", ") + m.name;
  return list;
}

void checkMethod(const std::string& method) {
  if (method != "sgbm" && method != "sgbm+filter" && !findNetworkMethod(method))
    throw std::invalid_argument("--method '" + method + "' is not available (" + methodNames() + ")");
}

void checkSettings(const RunSettings& s) {
  checkMethod(s.method);
  const NetworkMethod* network = findNetworkMethod(s.method);
  if (s.method != "sgbm+filter" && (s.chunk || s.lookahead || s.causal)) {
    const char* given = s.chunk ? "chunk" : s.lookahead ? "lookahead" : "causal";
    throw std::invalid_argument(std::string("--") + given + " is for sgbm+filter" +
                                (network ? "; " + s.method + " takes --window" : std::string()));
  }
  if (!network) {
    const std::string given = givenNetworkOption(s.network);
    if (!given.empty()) throw std::invalid_argument(s.method + " is weight-free: --" + given + " is for the network methods");
    return;
  }
  if (s.confidence) throw std::invalid_argument("--confidence is available for sgbm and sgbm+filter only");
  const int iters = s.network.iters;
  if (iters != 0 && network->defaultIters == 0)
    throw std::invalid_argument("--iters does nothing for " + s.method + " (it has no refinement iterations)");
  if (iters != 0 && iters < network->minimumIters)
    throw std::invalid_argument("--iters " + std::to_string(iters) + ": " + s.method + " needs at least " +
                                std::to_string(network->minimumIters) + " iterations");
  if (!s.network.stabilizerWeights.file.empty() && s.method.find("+stabilizer") == std::string::npos)
    throw std::invalid_argument("--stabilizer-weights is for the +stabilizer methods, not " + s.method);
}

RunReport runMethod(ocl::Runtime& rt, input::StereoSource& source, const RunSettings& settings,
                    const RunCallbacks& callbacks) {
  checkSettings(settings);
  if (const auto* network = findNetworkMethod(settings.method))
    return runNetworkMethod(rt, source, *network, settings, callbacks);
  return runWeightFree(rt, source, settings, callbacks);
}

void retryWithSmallerWindows(ocl::Runtime& rt, int window, int frames, int minimum,
                             const std::function<void(int window)>& attempt,
                             const std::function<void(const std::string& note)>& retrying) {
  while (true) {
    try {
      attempt(window);
      return;
    } catch (const std::exception& e) {
      if (!isOutOfMemory(e)) throw;
      const int smaller = smallerWindow(window, frames, minimum);
      if (smaller == 0)
        std::throw_with_nested(std::runtime_error("out of device memory with a window of " +
                                                  std::to_string(window == 0 ? frames : std::min(window, frames)) +
                                                  " frames, and smaller windows do not help: " + e.what()));
      if (retrying) retrying("the device ran out of memory; retrying with --window " + std::to_string(smaller));
      window = smaller;
      rt.pool().trim();
    }
  }
}

}  // namespace bidacl::pipeline
