// Throughput of the weight-free pipelines on rendered stereo sequences: frames/s,
// per-stage busy time, overlap factor, peak device and host memory; the filter with
// one device queue against three, so the executor's gain is a measured ratio.
// Usage: bench_pipeline [HxW[,HxW…]] [T[,T…]] [--json FILE]
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "cl/host_memory.h"
#include "cl/runtime.h"
#include "video/pipeline/classic_pipeline.h"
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
  std::vector<std::string> sizes = {"256x512", "720x1280"}, lengths = {"10", "50"};
  std::string jsonPath;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) jsonPath = argv[++i];
    else if (a.find('x') != std::string::npos) sizes = split(a);
    else lengths = split(a);
  }
  ocl::Runtime three("", 3), one("", 1);
  std::printf("device: %s\n\n", three.device().name.c_str());
  std::printf("%-10s %4s %-12s %6s %8s %8s %9s %9s  %s\n", "size", "T", "method", "queues", "fps", "overlap",
              "dev MB", "host MB", "busy ms per stage");
  std::ostringstream json;
  json << "[";
  bool firstRow = true;
  for (const auto& size : sizes) {
    const int h = std::stoi(size.substr(0, size.find('x'))), w = std::stoi(size.substr(size.find('x') + 1));
    for (const auto& length : lengths) {
      const int T = std::stoi(length);
      synth::RenderedSource source(h, w, T);
      struct Variant {
        const char* method;
        ocl::Runtime* rt;
        bool filter;
      };
      for (const Variant v : {Variant{"sgbm", &three, false}, Variant{"sgbm+filter", &three, true},
                              Variant{"sgbm+filter", &one, true}}) {
        pipeline::ClassicOptions o;
        o.filter = v.filter;
        const auto r = pipeline::runClassic(*v.rt, source, o, [](int, const ref::HostTensor&, const ref::HostTensor&) {});
        std::string stages;
        for (const auto& [kind, k] : r.byKind) stages += kind + " " + std::to_string(static_cast<int>(k.busyMs)) + "  ";
        const double fps = r.frames * 1000.0 / r.wallMs;
        std::printf("%-10s %4d %-12s %6d %8.2f %8.2f %9.1f %9.1f  %s\n", size.c_str(), T, v.method, v.rt->queueCount(), fps,
                    r.overlap(), r.peakDeviceBytes / 1e6, ocl::peakHostBytes() / 1e6, stages.c_str());
        json << (firstRow ? "" : ",") << "\n  {\"size\": \"" << size << "\", \"frames\": " << T << ", \"method\": \""
             << v.method << "\", \"queues\": " << v.rt->queueCount() << ", \"fps\": " << fps
             << ", \"overlap\": " << r.overlap() << ", \"peak_device_bytes\": " << r.peakDeviceBytes
             << ", \"peak_host_bytes\": " << ocl::peakHostBytes() << "}";
        firstRow = false;
      }
    }
  }
  json << "\n]\n";
  if (!jsonPath.empty()) std::ofstream(jsonPath) << json.str();
  std::printf("\n(peak host memory is the process's high-water mark so far, rendered frames included)\n");
  return 0;
}
