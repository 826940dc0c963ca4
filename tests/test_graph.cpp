// The graph executor: host and device nodes over several queues, against a serial run.
#include <doctest/doctest.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "cl/graph.h"
#include "cl/opencl.h"
#include "net/ops/elementwise.h"
#include "tests/support.h"

using namespace bidacl;
using ocl::Graph;
using ocl::Tensor;

namespace {

// Runs g, which must fail in `node`, and hands the NodeError it throws to `check`.
void checkNodeError(Graph& g, const std::string& node, const std::function<void(const ocl::NodeError&)>& check) {
  bool thrown = false;
  try {
    g.run(2);
  } catch (const ocl::NodeError& e) {
    thrown = true;
    CHECK(e.node() == node);
    check(e);
  }
  CHECK_MESSAGE(thrown, "run() threw no NodeError");
}

constexpr int kFrames = 6;
constexpr int kSize = 4096;

std::vector<float> frameData(int i) {
  std::vector<float> v(kSize);
  for (int j = 0; j < kSize; ++j) v[j] = static_cast<float>((i * 7 + j) % 13) - 6.f;
  return v;
}

// What the graph computes, serially on the host: b_i = 2·a_i + 1, c_i = b_i·b_{i−1}
// (c_0 = b_0·b_0).
std::vector<std::vector<float>> serial() {
  std::vector<std::vector<float>> b(kFrames), c(kFrames);
  for (int i = 0; i < kFrames; ++i) {
    auto a = frameData(i);
    b[i].resize(kSize);
    for (int j = 0; j < kSize; ++j) b[i][j] = 2.f * a[j] + 1.f;
  }
  for (int i = 0; i < kFrames; ++i) {
    c[i].resize(kSize);
    for (int j = 0; j < kSize; ++j) c[i][j] = b[i][j] * b[i == 0 ? 0 : i - 1][j];
  }
  return c;
}

// A small video-like pipeline: a host node reads (uploads) each frame, device nodes on
// alternating queues process it and combine it with the previous frame, a host node
// writes (downloads) each result. Host nodes sleep for random times when asked, to
// shake the order in which things become ready.
struct Pipeline {
  std::vector<Tensor> a, b, c;
  std::vector<std::vector<float>> out;
  std::mutex logMutex;
  std::vector<int> hostOrder;

  void build(Graph& g, ocl::Runtime& rt, unsigned seed, int failingNode = -1) {
    std::mt19937 rng(seed);
    a.clear();
    b.clear();
    c.clear();
    out.assign(kFrames, {});
    for (int i = 0; i < kFrames; ++i) {
      a.emplace_back(rt, ocl::Shape{kSize});
      b.emplace_back(rt, ocl::Shape{kSize});
      c.emplace_back(rt, ocl::Shape{kSize});
    }
    std::vector<int> processed(kFrames);
    for (int i = 0; i < kFrames; ++i) {
      const int delay = seed ? static_cast<int>(rng() % 15) : 0;
      const int read = g.addHost("read " + std::to_string(i), "read", {}, [this, &rt, i, delay, failingNode] {
        std::this_thread::sleep_for(std::chrono::milliseconds(delay));
        if (i == failingNode) throw std::runtime_error("frame file unreadable");
        a[i].upload(rt.transfer(), frameData(i));
        std::lock_guard<std::mutex> lock(logMutex);
        hostOrder.push_back(i);
      });
      processed[i] = g.addDevice("scale " + std::to_string(i), "scale", i % 2, {read},
                                 [this, i](ocl::Queue& q, const ocl::Events& wait) {
                                   return ops::affine(q, a[i], b[i], 2.f, 1.f, ops::Act::None, wait);
                                 });
    }
    for (int i = 0; i < kFrames; ++i) {
      const int prev = processed[i == 0 ? 0 : i - 1];
      const int combine = g.addDevice("combine " + std::to_string(i), "combine", (i + 1) % 2, {processed[i], prev},
                                      [this, i](ocl::Queue& q, const ocl::Events& wait) {
                                        return ops::mul(q, b[i], b[i == 0 ? 0 : i - 1], c[i], wait);
                                      });
      const int delay = seed ? static_cast<int>(rng() % 15) : 0;
      g.addHost("write " + std::to_string(i), "write", {combine}, [this, &rt, i, delay] {
        std::this_thread::sleep_for(std::chrono::milliseconds(delay));
        out[i] = c[i].download(rt.transfer());
        std::lock_guard<std::mutex> lock(logMutex);
        hostOrder.push_back(100 + i);
      });
    }
  }
};

}  // namespace

TEST_CASE("a graph over three queues and host workers computes what the serial run computes") {
  auto& rt = test::runtime();
  const auto expect = serial();
  for (unsigned seed : {0u, 1u, 2u, 3u}) {
    CAPTURE(seed);
    Graph g(rt);
    Pipeline p;
    p.build(g, rt, seed);
    const auto stats = g.run(2);
    for (int i = 0; i < kFrames; ++i) {
      REQUIRE(p.out[i].size() == static_cast<size_t>(kSize));
      for (int j = 0; j < kSize; j += 97) CHECK(p.out[i][j] == expect[i][j]);
    }
    // Each frame is written after it was read (the write depends on it through device work).
    for (int i = 0; i < kFrames; ++i) {
      const auto r = std::find(p.hostOrder.begin(), p.hostOrder.end(), i);
      const auto w = std::find(p.hostOrder.begin(), p.hostOrder.end(), 100 + i);
      REQUIRE(r != p.hostOrder.end());
      REQUIRE(w != p.hostOrder.end());
      CHECK(r < w);
    }
    CHECK(stats.byKind.at("read").count == kFrames);
    CHECK(stats.byKind.at("combine").count == kFrames);
    CHECK(stats.byKind.at("scale").busyMs > 0);
    CHECK(stats.wallMs > 0);
    CHECK(stats.overlap() > 0);
  }
}

TEST_CASE("a failing host node fails the run with its name, and the runtime stays usable") {
  auto& rt = test::runtime();
  const size_t before = rt.pool().stats().inUse;
  {
    Graph g(rt);
    Pipeline p;
    p.build(g, rt, 5, 3);
    checkNodeError(g, "read 3", [](const ocl::NodeError& e) {
      CHECK(std::string(e.what()) == "graph node 'read 3' failed: frame file unreadable");
      CHECK_THROWS_WITH_AS(std::rethrow_if_nested(e), "frame file unreadable", std::runtime_error);
    });
  }
  CHECK(rt.pool().stats().inUse == before);
  Graph g(rt);
  Pipeline p;
  p.build(g, rt, 0);
  g.run(1);
  CHECK(p.out[kFrames - 1][0] == serial()[kFrames - 1][0]);
}

TEST_CASE("a device node that fails at enqueue names itself") {
  auto& rt = test::runtime();
  Graph g(rt);
  Tensor x(rt, {16}), y(rt, {17});
  const int fill = g.addDevice("fill x", "fill", 0, {}, [&](ocl::Queue& q, const ocl::Events& w) {
    return ops::fill(q, x, 1.f, w);
  });
  bool hostRan = false;
  const int bad = g.addDevice("mismatched add", "add", 1, {fill}, [&](ocl::Queue& q, const ocl::Events& w) {
    return ops::axpby(q, x, y, y, 1.f, 1.f, ops::Act::None, w);
  });
  g.addHost("after", "host", {bad}, [&] { hostRan = true; });
  checkNodeError(g, "mismatched add", [](const ocl::NodeError& e) {
    CHECK(std::string(e.what()).find("graph node 'mismatched add' failed: axpby: shape mismatch") == 0);
    CHECK_THROWS_WITH_AS(std::rethrow_if_nested(e), doctest::Contains("axpby: shape mismatch"), std::invalid_argument);
  });
  CHECK_FALSE(hostRan);
}

TEST_CASE("a device node out of memory nests the ClError and its code") {
  auto& rt = test::runtime();
  Graph g(rt);
  std::vector<Tensor> kept;
  g.addDevice("allocate", "alloc", 0, {}, [&](ocl::Queue& q, const ocl::Events& w) {
    kept.emplace_back(rt, ocl::Shape{1 << 16});
    return ops::fill(q, kept.back(), 1.f, w);
  });
  rt.pool().setLimit(4096);
  checkNodeError(g, "allocate", [](const ocl::NodeError& e) {
    bool nested = false;
    try {
      std::rethrow_if_nested(e);
    } catch (const ocl::ClError& cl) {
      nested = true;
      CHECK(cl.code() == CL_MEM_OBJECT_ALLOCATION_FAILURE);
    }
    CHECK(nested);
    CHECK(ocl::anyInChain(e, [](const std::exception& x) { return dynamic_cast<const ocl::ClError*>(&x) != nullptr; }));
  });
  rt.pool().setLimit(0);
}

TEST_CASE("dependencies must name earlier nodes and queues must exist") {
  auto& rt = test::runtime();
  Graph g(rt);
  auto nop = [](ocl::Queue&, const ocl::Events&) { return ::cl::Event(); };
  CHECK_THROWS_AS(g.addDevice("a", "k", 0, {0}, nop), std::invalid_argument);
  CHECK_THROWS_AS(g.addDevice("a", "k", rt.queueCount(), {}, nop), std::invalid_argument);
  CHECK_THROWS_AS(g.addHost("h", "k", {3}, [] {}), std::invalid_argument);
}

TEST_CASE("the Chrome trace names every node on its queue or worker") {
  auto& rt = test::runtime();
  Graph g(rt);
  Pipeline p;
  p.build(g, rt, 0);
  const auto stats = g.run(2);
  const std::string path = "test_graph_trace.json";
  ocl::writeChromeTrace(stats, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  CHECK(t.rfind("{\"traceEvents\":[", 0) == 0);
  CHECK(t.find("\"scale 0: affine\"") != std::string::npos);
  CHECK(t.find("\"write 5\"") != std::string::npos);
  CHECK(t.find("\"queue 1\"") != std::string::npos);
  CHECK(t.find("\"host worker 0\"") != std::string::npos);
  std::remove(path.c_str());
}
