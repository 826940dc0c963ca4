#include "video/eval/methods.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "video/pipeline/classic_pipeline.h"
#include "video/pipeline/network_methods.h"

namespace bidacl::eval {
namespace {

void refuseWeights(const MethodContext& context, const char* method) {
  for (const auto* w : {&context.network.weights, &context.network.stabilizerWeights})
    if (!w->file.empty())
      throw std::invalid_argument(std::string(method) + " is weight-free: it takes no " + w->option + " (got " +
                                  w->file + ")");
}

// A pipeline's frame sink that gathers the whole video: (T,1,H,W), frame f at f.
struct Gathered {
  ref::HostTensor all;
  std::mutex mutex;
  Gathered(const input::StereoSource& source) : all({source.frameCount(), 1, source.height(), source.width()}) {}
  pipeline::FrameSink sink(const MethodContext& context) {
    return [this, &context](int f, const ref::HostTensor&, const ref::HostTensor& d) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        std::copy(d.data.begin(), d.data.end(), all.data.begin() + static_cast<std::ptrdiff_t>(d.count()) * f);
      }
      if (context.frameDone) context.frameDone();
    };
  }
};

ref::HostTensor runClassicMethod(const MethodContext& context, input::StereoSource& source, const char* name,
                                 bool filter, bool fillHoles) {
  refuseWeights(context, name);
  Gathered out(source);
  pipeline::ClassicOptions options;
  options.filter = filter;
  options.fillHoles = fillHoles;
  pipeline::runClassic(context.runtime(), source, options, out.sink(context));
  return std::move(out.all);
}

// A method of bidacl run, with the same options and defaults.
ref::HostTensor runNetworkMethod(const MethodContext& context, input::StereoSource& source,
                                 const pipeline::NetworkMethod& method) {
  pipeline::NetworkSettings settings = context.network;
  if (settings.iters == 0) settings.iters = method.defaultIters;
  const int window = settings.window >= 0 ? settings.window : method.defaultWindow;
  ocl::Runtime& rt = context.runtime();
  const auto built = method.build(rt, settings);
  Gathered out(source);
  pipeline::NetworkRunOptions options;
  options.frames = out.sink(context);
  const int T = source.frameCount(), H = source.height(), W = source.width();
  pipeline::runNetwork(rt, H, W, built->loader(source), built->stages(T, H, W, window), options);
  return std::move(out.all);
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> all = [] {
    std::vector<Method> m = {
        {"sgbm", "OpenCV StereoSGBM per frame, invalid pixels 0 (weight-free)",
         [](const MethodContext& c, input::StereoSource& s) { return runClassicMethod(c, s, "sgbm", false, false); }},
        {"sgbm+fill", "SGBM with its holes filled, the filter's input (weight-free)",
         [](const MethodContext& c, input::StereoSource& s) { return runClassicMethod(c, s, "sgbm+fill", false, true); }},
        {"sgbm+filter", "SGBM with the bidirectional alignment filter (weight-free)",
         [](const MethodContext& c, input::StereoSource& s) { return runClassicMethod(c, s, "sgbm+filter", true, false); }},
    };
    for (const auto& network : pipeline::networkMethods())
      m.push_back({network.name, network.summary, [&network](const MethodContext& c, input::StereoSource& s) {
                     return runNetworkMethod(c, s, network);
                   }});
    return m;
  }();
  return all;
}

const Method& findMethod(const std::string& name) {
  for (const auto& m : methods())
    if (name == m.name) return m;
  std::string known;
  for (const auto& m : methods()) known += (known.empty() ? "" : ", ") + std::string(m.name);
  throw std::invalid_argument("unknown method '" + name + "' (available: " + known + ")");
}

}  // namespace bidacl::eval
