// Throughput of the pipelines on rendered stereo sequences: frames/s, per-stage busy
// time, overlap factor, peak device and host memory; every method with a device stage
// on one device queue against three, so the executor's gain is a measured ratio.
// Usage: bench_pipeline [HxW[,HxW…]] [T[,T…]] [--methods M[,M…]] [--iters N] [--json FILE]
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "cl/host_memory.h"
#include "cl/runtime.h"
#include "video/pipeline/classic_pipeline.h"
#include "video/pipeline/network_methods.h"
#include "video/synth/rendered_source.h"

using namespace bidacl;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> sizes = {"256x512", "720x1280"}, lengths = {"10", "50"}, methods;
  std::string jsonPath;
  int iters = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) jsonPath = argv[++i];
    else if (a == "--methods" && i + 1 < argc) methods = split(argv[++i]);
    else if (a == "--iters" && i + 1 < argc) iters = std::stoi(argv[++i]);
    else if (a.find('x') != std::string::npos) sizes = split(a);
    else lengths = split(a);
  }
  if (methods.empty()) {
    methods = {"sgbm", "sgbm+filter"};
    for (const auto& m : pipeline::networkMethods()) methods.push_back(m.name);
  }
  ocl::Runtime three("", 3), one("", 1);
  std::printf("device: %s\n\n", three.device().name.c_str());
  std::printf("%-10s %4s %-22s %6s %8s %8s %9s %9s  %s\n", "size", "T", "method", "queues", "fps", "overlap",
              "dev MB", "host MB", "busy ms per stage");
  std::ostringstream json;
  json << "[";
  bool firstRow = true;
  // The networks are built once per runtime (deterministic weights), then run at every size.
  std::map<std::pair<std::string, ocl::Runtime*>, std::unique_ptr<pipeline::NetworkMethodRun>> built;
  for (const auto& size : sizes) {
    const int h = std::stoi(size.substr(0, size.find('x'))), w = std::stoi(size.substr(size.find('x') + 1));
    for (const auto& length : lengths) {
      const int T = std::stoi(length);
      synth::RenderedSource source(h, w, T);
      for (const auto& method : methods) {
        const auto* network = pipeline::findNetworkMethod(method);
        if (!network && method != "sgbm" && method != "sgbm+filter") {
          std::fprintf(stderr, "bench_pipeline: no method '%s'\n", method.c_str());
          return 2;
        }
        // The weight-free sgbm has no device stage worth a one-queue comparison.
        for (ocl::Runtime* rt : method == "sgbm" ? std::vector<ocl::Runtime*>{&three} : std::vector<ocl::Runtime*>{&three, &one}) {
          pipeline::RunReport r;
          if (network) {
            auto& run = built[{method, rt}];
            if (!run) {
              pipeline::NetworkSettings settings;
              settings.weights.deterministic = settings.stabilizerWeights.deterministic = true;
              settings.iters = iters > 0 ? iters : network->defaultIters;
              run = network->build(*rt, settings);
            }
            pipeline::NetworkRunOptions o;
            o.frames = [](int, const ref::HostTensor&, const ref::HostTensor&) {};
            r = pipeline::runNetwork(*rt, h, w, run->loader(source), run->stages(T, h, w, network->defaultWindow), o);
          } else {
            pipeline::ClassicOptions o;
            o.filter = method == "sgbm+filter";
            r = pipeline::runClassic(*rt, source, o, [](int, const ref::HostTensor&, const ref::HostTensor&) {});
          }
          std::string stages;
          for (const auto& [kind, k] : r.byKind) stages += kind + " " + std::to_string(static_cast<int>(k.busyMs)) + "  ";
          const double fps = r.frames * 1000.0 / r.wallMs;
          std::printf("%-10s %4d %-22s %6d %8.2f %8.2f %9.1f %9.1f  %s\n", size.c_str(), T, method.c_str(), rt->queueCount(),
                      fps, r.overlap(), r.peakDeviceBytes / 1e6, ocl::peakHostBytes() / 1e6, stages.c_str());
          std::fflush(stdout);
          json << (firstRow ? "" : ",") << "\n  {\"size\": \"" << size << "\", \"frames\": " << T << ", \"method\": \""
               << method << "\", \"queues\": " << rt->queueCount() << ", \"fps\": " << fps
               << ", \"overlap\": " << r.overlap() << ", \"peak_device_bytes\": " << r.peakDeviceBytes
               << ", \"peak_host_bytes\": " << ocl::peakHostBytes() << ", \"busy_ms\": {";
          bool firstKind = true;
          for (const auto& [kind, k] : r.byKind) {
            json << (firstKind ? "" : ", ") << "\"" << kind << "\": " << k.busyMs;
            firstKind = false;
          }
          json << "}}";
          firstRow = false;
        }
      }
    }
  }
  json << "\n]\n";
  if (!jsonPath.empty()) std::ofstream(jsonPath) << json.str();
  std::printf("\n(peak host memory is the process's high-water mark so far, rendered frames included;\n"
              " network methods run with deterministic weights, --iters overrides their iterations)\n");
  return 0;
}
