// Every network once per size on the chosen device: time per frame and the buffer pool's
// peak device memory, one table row per network and size (read by bench/device_check.sh).
// Deterministic weights and synthetic frames (the work does not depend on their values);
// one untimed call per network and size first (program builds, first allocations).
//   bench_networks [--sizes 256x512,720x1280] [--frames T] [--iters N] [--networks A,B] [--json FILE]
// --frames: the window of the video networks (BiDAStereo, BiDAStabilizer), default 4;
// --iters: every network's iterations instead of the release's (RAFT 20, RAFT-Stereo 32,
// SEA-RAFT-S 4, BiDAStereo 20, IGEV-Stereo 32); --networks: these only, by the names of
// the table (default all but Stabilizer-net: BiDAStabilizer's network alone, its flows
// computed before, untimed, as the release's timing of the network alone gives them);
// --json: the rows, machine-readable (bench/compare_official reads them).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "net/bidastabilizer/bida_stabilizer.h"
#include "net/bidastereo/bida_stereo.h"
#include "net/detweights.h"
#include "net/igev/igev_stereo.h"
#include "net/raft/raft.h"
#include "net/raftstereo/raft_stereo.h"
#include "net/ops/elementwise.h"
#include "net/searaft/sea_raft.h"

#include <nlohmann/json.hpp>

using namespace bidacl;

namespace {

struct Settings {
  std::vector<std::pair<int, int>> sizes = {{256, 512}, {720, 1280}};
  int frames = 4;
  int iters = 0;  // 0: each network's own
  std::vector<std::string> networks;  // empty: all but Stabilizer-net
  std::string json;
};

Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--sizes") {
      s.sizes.clear();
      std::stringstream list(v);
      for (std::string item; std::getline(list, item, ',');) {
        int h = 0, w = 0;
        if (std::sscanf(item.c_str(), "%dx%d", &h, &w) != 2 || h < 64 || w < 64)
          throw std::invalid_argument("--sizes: '" + item + "' is not HxW of at least 64x64");
        s.sizes.push_back({h, w});
      }
    } else if (a == "--frames") {
      s.frames = std::stoi(v);
    } else if (a == "--iters") {
      s.iters = std::stoi(v);
    } else if (a == "--networks") {
      std::stringstream list(v);
      for (std::string item; std::getline(list, item, ',');) s.networks.push_back(item);
    } else if (a == "--json") {
      s.json = v;
    } else {
      throw std::invalid_argument("unknown option " + a + " (--sizes, --frames, --iters, --networks, --json)");
    }
  }
  if (s.frames < 2) throw std::invalid_argument("--frames must be at least 2");
  return s;
}

// T textured RGB frames 0..255 (T,3,h,w), panning by 2 px per frame, shifted by `shift`.
ocl::Tensor frames(ocl::Runtime& rt, int T, int h, int w, float shift) {
  std::vector<float> v(size_t(T) * 3 * h * w);
  for (int t = 0; t < T; ++t)
    for (int c = 0; c < 3; ++c)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const float u = x + shift + 2.f * t;
          v[((size_t(t) * 3 + c) * h + y) * w + x] =
              127.5f + 60.f * std::sin(0.13f * u + 0.07f * y + c) + 60.f * std::sin(0.031f * u - 0.05f * y);
        }
  ocl::Tensor out(rt, {T, 3, h, w});
  out.upload(rt.queue(0), v);
  return out;
}

struct Network {
  std::string name;
  int iters;   // the release's; 0: fixed inside (the stabilizer's SEA-RAFT-S flows, 4)
  bool video;  // one call computes a window of frames
  std::function<ocl::Tensor(ocl::Queue&, const ocl::Tensor& left, const ocl::Tensor& right, int iters)> call;
};

struct Result {
  std::string network;
  int h, w, iters, frames;
  double msPerFrame, peakMb;
};

// One warm-up call, then one timed call (finished on the device).
Result measure(ocl::Runtime& rt, const Network& n, int h, int w, const Settings& s) {
  const int T = n.video ? s.frames : 1, iters = n.iters && s.iters ? s.iters : n.iters;
  const ocl::Tensor left = frames(rt, T, h, w, 0), right = frames(rt, T, h, w, -6);
  auto& q = rt.queue(0);
  rt.pool().trim();
  n.call(q, left, right, iters);
  q.finish();
  rt.pool().resetPeak();
  const auto t0 = std::chrono::steady_clock::now();
  n.call(q, left, right, iters);
  q.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Result r{n.name, h, w, iters, T, 1e3 * seconds / T, rt.pool().stats().peakReserved / 1048576.0};
  std::printf("%-16s %5dx%-5d %5s %6d %12.1f %12.0f\n", n.name.c_str(), h, w,
              iters ? std::to_string(iters).c_str() : "-", T, r.msPerFrame, r.peakMb);
  std::fflush(stdout);
  return r;
}

void writeJson(const std::string& path, const std::string& device, const std::vector<Result>& results) {
  nlohmann::json rows = nlohmann::json::array();
  for (const Result& r : results)
    rows.push_back({{"network", r.network}, {"hw", std::to_string(r.h) + "x" + std::to_string(r.w)},
                    {"iters", r.iters}, {"frames", r.frames}, {"ms_per_frame", r.msPerFrame}, {"peak_mb", r.peakMb}});
  std::ofstream f(path);
  if (!(f << nlohmann::json{{"device", device}, {"rows", rows}}.dump(1) << "\n"))
    throw std::runtime_error("--json " + path + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) try {
  const Settings s = parse(argc, argv);
  ocl::Runtime rt;
  std::printf("device: %s (%s), %s plans\n", rt.device().name.c_str(), rt.device().platform.c_str(),
              rt.device().type.c_str());
  detweights::DeterministicWeights weights;
  const checkpoint::ParamScope scope(weights);
  const net::Raft raft(rt, scope);
  const net::RaftStereo raftStereo(rt, scope);
  const net::SeaRaft seaRaft(rt, scope);
  const net::BiDAStabilizer stabilizer(rt, scope);
  const net::BiDAStereo bidaStereo(rt, scope);
  const net::IgevStereo igev(rt, scope);
  std::map<ocl::Shape, net::BiDAStabilizer::Flows> givenFlows;  // Stabilizer-net's, per frames shape
  const std::vector<Network> networks = {
      {"RAFT", 20, false, [&](ocl::Queue& q, const auto& l, const auto& r, int i) { return raft.forward(q, l, r, i); }},
      {"RAFT-Stereo", 32, false, [&](ocl::Queue& q, const auto& l, const auto& r, int i) { return raftStereo.forward(q, l, r, i); }},
      {"SEA-RAFT-S", 4, false, [&](ocl::Queue& q, const auto& l, const auto& r, int i) { return seaRaft.forward(q, l, r, i); }},
      {"BiDAStabilizer", 0, true,
       [&](ocl::Queue& q, const auto& l, const auto&, int) {
         ocl::Tensor disp(*q.runtime, {l.dim(0), 1, l.dim(2), l.dim(3)});
         ops::fill(q, disp, -12.f);
         return stabilizer.forward(q, l, disp);
       }},
      {"Stabilizer-net", 0, true,
       [&](ocl::Queue& q, const auto& l, const auto&, int) {
         auto& flows = givenFlows[l.shape()];
         if (flows.forward.empty()) flows = stabilizer.flows(q, l);  // the warm-up call's, untimed
         ocl::Tensor disp(*q.runtime, {l.dim(0), 1, l.dim(2), l.dim(3)});
         ops::fill(q, disp, -12.f);
         return stabilizer.stabilize(q, disp, flows);
       }},
      {"BiDAStereo", 20, true, [&](ocl::Queue& q, const auto& l, const auto& r, int i) { return bidaStereo.forward(q, l, r, i); }},
      {"IGEV-Stereo", 32, false, [&](ocl::Queue& q, const auto& l, const auto& r, int i) { return igev.forward(q, l, r, i); }},
  };
  for (const std::string& name : s.networks)
    if (std::none_of(networks.begin(), networks.end(), [&](const Network& n) { return n.name == name; }))
      throw std::invalid_argument("--networks: no network '" + name + "'");
  const auto chosen = [&](const Network& n) {
    return s.networks.empty() ? n.name != "Stabilizer-net"
                              : std::find(s.networks.begin(), s.networks.end(), n.name) != s.networks.end();
  };
  std::printf("%-16s %11s %5s %6s %12s %12s\n", "network", "size", "iters", "frames", "ms/frame", "peak MB");
  std::vector<Result> results;
  for (const auto& [h, w] : s.sizes)
    for (const auto& n : networks)
      if (chosen(n)) results.push_back(measure(rt, n, h, w, s));
  if (!s.json.empty()) writeJson(s.json, rt.device().name, results);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_networks: %s\n", e.what());
  return 1;
}
