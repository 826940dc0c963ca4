#pragma once
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "cl/runtime.h"

namespace bidacl::ocl {

// What one node cost: device time is the sum of its kernels' profiled durations, host
// time the wall time of its function on a worker thread.
struct NodeTiming {
  std::string name;
  std::string kind;
  int queue = -1;        // device nodes: the queue; host nodes: -1
  int hostThread = -1;   // host nodes: the worker that ran it
  double startMs = 0;    // relative to the start of the run
  double endMs = 0;
  double busyMs = 0;     // device: sum of kernel durations; host: endMs − startMs
  std::vector<std::pair<std::string, std::pair<double, double>>> kernels;  // name, (start, end) ms
};

struct KindStats {
  int count = 0;
  double busyMs = 0;
};

struct GraphStats {
  double wallMs = 0;
  double busyMs = 0;         // sum over nodes
  double overlap() const { return wallMs > 0 ? busyMs / wallMs : 0; }
  std::map<std::string, KindStats> byKind;
  std::vector<NodeTiming> nodes;
};

// A dependency graph of device and host work.
//
// A device node's function enqueues kernels on the queue it is given, waiting for the
// events it is handed, and returns the event of its last command (in-order queues make
// that the completion of the node). A host node's function runs on a worker thread
// once every dependency has completed; device work that depends on it waits on an
// OpenCL user event that the worker sets; its transfers go through Runtime::transfer(),
// never through a queue that device nodes use. So the whole graph is enqueued up front, the
// queues run concurrently and only events order them: there is no clFinish inside.
//
// A graph node failed. what() names the node and repeats the original message; the
// original exception (a ClError, std::bad_alloc, an invalid_argument, …) is nested inside
// (std::throw_with_nested), so callers decide on its type and code, never on the text.
class NodeError : public std::runtime_error {
 public:
  NodeError(std::string node, const std::string& cause);
  const std::string& node() const { return node_; }

 private:
  std::string node_;
};

// An exception in any node (at enqueue time or on a worker) fails the run: nothing more
// is enqueued, host nodes downstream are skipped, every queue drains, and run() throws
// a NodeError for the first failing node with the node's exception nested inside.
class Graph {
 public:
  using DeviceFn = std::function<::cl::Event(Queue& q, const Events& wait)>;
  using HostFn = std::function<void()>;

  explicit Graph(Runtime& rt) : rt_(rt) {}

  // Returns the node's id, to be named as a dependency of later nodes (ids only refer
  // backwards, so the insertion order is a topological order).
  int addDevice(std::string name, std::string kind, int queue, std::vector<int> deps, DeviceFn fn);
  int addHost(std::string name, std::string kind, std::vector<int> deps, HostFn fn);

  // Runs every node; with hostThreads workers for host nodes. Returns the timings.
  GraphStats run(int hostThreads = 2);

  size_t size() const { return nodes_.size(); }

 private:
  struct Node {
    std::string name, kind;
    bool device = false;
    int queue = 0;
    std::vector<int> deps;
    DeviceFn deviceFn;
    HostFn hostFn;
  };
  class Scheduler;
  int add(Node n);
  Runtime& rt_;
  std::vector<Node> nodes_;
};

// Writes a Chrome trace (chrome://tracing, Perfetto): one row per queue and per host
// worker, one slice per kernel and per host node.
void writeChromeTrace(const GraphStats& stats, const std::string& path);

}  // namespace bidacl::ocl
