#include "cl/graph.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace bidacl::ocl {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0, Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(t - t0).count();
}

double profiledMs(const ::cl::Event& e, cl_profiling_info what, cl_ulong deviceT0) {
  cl_ulong t = 0;
  if (e.getProfilingInfo(what, &t) != CL_SUCCESS) return 0;
  return (static_cast<double>(t) - static_cast<double>(deviceT0)) / 1e6;
}

}  // namespace

NodeError::NodeError(std::string node, const std::string& cause)
    : std::runtime_error("graph node '" + node + "' failed: " + cause), node_(std::move(node)) {}

// One run of a graph, in the steps Graph::run takes, and the state they share between
// the enqueueing thread, the host workers and the OpenCL completion callbacks. Callbacks
// only count and notify: they make no OpenCL call and release nothing (PoCL has had bugs
// with both).
class Graph::Scheduler {
 public:
  Scheduler(Runtime& rt, const std::vector<Node>& nodes);
  // A marker's completion time ties the device clock to the host clock.
  void syncClocks();
  void startWorkers(int count);
  // Enqueues the device nodes in order, until one fails or a host node has.
  void enqueueDeviceNodes();
  // Waits for every host node and callback, joins the workers, finishes the queues.
  void drain();
  // Throws NodeError, the first failure nested inside, if a node failed.
  void rethrowFailure() const;
  GraphStats stats() const;

 private:
  struct CallbackData {
    Scheduler* scheduler;
    int node;
  };
  static void CL_CALLBACK onDeviceNodeComplete(cl_event, cl_int status, void* user);
  void work(int thread);
  std::exception_ptr runHost(int id, int thread);
  bool enqueue(int id);
  void watch(int id);
  // The rest, with the mutex held.
  void resolved(int id, bool ok);
  void completeUserEvent(int id);
  void fail(int id, std::exception_ptr error);
  void releaseStranded();

  Runtime& rt_;
  const std::vector<Node>& nodes_;
  const std::string& device_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<int> remaining_;                // unfinished dependencies of each host node
  std::vector<std::vector<int>> hostDependents_;
  std::vector<bool> failed_;                  // a node failed or was skipped
  std::vector<bool> userEventSet_;
  std::deque<int> ready_;
  int hostUnresolved_ = 0;
  int callbacksPending_ = 0;
  bool abort_ = false;
  int failedNode_ = -1;
  std::exception_ptr failure_;
  std::vector<::cl::Event> done_;
  std::vector<std::vector<LaunchRecord>> launches_;
  std::vector<CallbackData> callbackData_;
  std::vector<NodeTiming> timing_;
  std::vector<std::thread> workers_;
  cl_ulong deviceT0_ = 0;
  Clock::time_point t0_;
  double wallMs_ = 0;
};

Graph::Scheduler::Scheduler(Runtime& rt, const std::vector<Node>& nodes)
    : rt_(rt), nodes_(nodes), device_(rt.device().name) {
  const int n = static_cast<int>(nodes.size());
  remaining_.assign(n, 0);
  hostDependents_.assign(n, {});
  failed_.assign(n, false);
  userEventSet_.assign(n, false);
  done_.resize(n);
  launches_.resize(n);
  callbackData_.resize(n);
  timing_.resize(n);
  for (int i = 0; i < n; ++i) {
    timing_[i].name = nodes[i].name;
    timing_[i].kind = nodes[i].kind;
    if (nodes[i].device) {
      timing_[i].queue = nodes[i].queue;
      continue;
    }
    cl_int err = CL_SUCCESS;
    done_[i] = ::cl::UserEvent(rt.context(), &err);
    check(err, "clCreateUserEvent", "graph node " + nodes[i].name, device_);
    remaining_[i] = static_cast<int>(nodes[i].deps.size());
    for (int d : nodes[i].deps) hostDependents_[d].push_back(i);
    hostUnresolved_++;
    if (remaining_[i] == 0) ready_.push_back(i);
  }
}

void Graph::Scheduler::syncClocks() {
  ::cl::Event marker;
  check(rt_.queue(0).queue.enqueueMarkerWithWaitList(nullptr, &marker), "clEnqueueMarkerWithWaitList", "", device_);
  check(marker.wait(), "clWaitForEvents", "", device_);
  marker.getProfilingInfo(CL_PROFILING_COMMAND_END, &deviceT0_);
  t0_ = Clock::now();
}

void Graph::Scheduler::startWorkers(int count) {
  for (int t = 0; t < count; ++t) workers_.emplace_back(&Scheduler::work, this, t);
}

void Graph::Scheduler::resolved(int id, bool ok) {
  if (!ok) failed_[id] = true;
  for (int h : hostDependents_[id]) {
    if (!ok) failed_[h] = true;
    if (--remaining_[h] == 0) ready_.push_back(h);
  }
  changed_.notify_all();
}

// A host node's user event is completed even when the node failed or was skipped: PoCL
// 3.1 never completes a command whose wait list holds an event with an error status, so
// its queue would stall for good. The device work downstream then runs on stale data and
// is thrown away; the failure is reported from the scheduler's state.
void Graph::Scheduler::completeUserEvent(int id) {
  if (userEventSet_[id]) return;
  userEventSet_[id] = true;
  clSetUserEventStatus(done_[id](), CL_COMPLETE);
}

void Graph::Scheduler::fail(int id, std::exception_ptr error) {
  if (!failure_) {
    failure_ = std::move(error);
    failedNode_ = id;
  }
  abort_ = true;
  changed_.notify_all();
}

void CL_CALLBACK Graph::Scheduler::onDeviceNodeComplete(cl_event, cl_int status, void* user) {
  auto* data = static_cast<CallbackData*>(user);
  Scheduler& s = *data->scheduler;
  std::lock_guard<std::mutex> lock(s.mutex_);
  s.resolved(data->node, status == CL_COMPLETE);
  s.callbacksPending_--;
  s.changed_.notify_all();
}

std::exception_ptr Graph::Scheduler::runHost(int id, int thread) {
  NodeTiming& t = timing_[id];
  t.hostThread = thread;
  t.startMs = msSince(t0_, Clock::now());
  std::exception_ptr error;
  try {
    nodes_[id].hostFn();
  } catch (...) {
    error = std::current_exception();
  }
  t.endMs = msSince(t0_, Clock::now());
  t.busyMs = t.endMs - t.startMs;
  return error;
}

void Graph::Scheduler::work(int thread) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return !ready_.empty() || hostUnresolved_ == 0; });
    if (ready_.empty()) return;
    const int id = ready_.front();
    ready_.pop_front();
    bool ok = false;
    if (!failed_[id] && !abort_) {
      lock.unlock();
      std::exception_ptr error = runHost(id, thread);
      lock.lock();
      ok = !error;
      if (error) fail(id, std::move(error));
    }
    completeUserEvent(id);
    resolved(id, ok);
    hostUnresolved_--;
    changed_.notify_all();
  }
}

// Host nodes that wait on this node learn of its completion from a callback.
void Graph::Scheduler::watch(int id) {
  if (hostDependents_[id].empty()) return;
  callbackData_[id] = {this, id};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    callbacksPending_++;
  }
  const cl_int err = done_[id].setCallback(CL_COMPLETE, onDeviceNodeComplete, &callbackData_[id]);
  if (err != CL_SUCCESS) {
    std::lock_guard<std::mutex> lock(mutex_);
    callbacksPending_--;
  }
  check(err, "clSetEventCallback", "graph node " + nodes_[id].name, device_);
}

bool Graph::Scheduler::enqueue(int id) {
  const Node& node = nodes_[id];
  Events wait;
  for (int d : node.deps) wait.push_back(done_[d]);
  Queue& q = rt_.queue(node.queue);
  try {
    RecordLaunches record(&launches_[id]);
    done_[id] = node.deviceFn(q, wait);
    if (!done_[id]())
      check(q.queue.enqueueMarkerWithWaitList(wait.empty() ? nullptr : &wait, &done_[id]),
            "clEnqueueMarkerWithWaitList", "graph node " + node.name, device_);
    // Another queue may wait on this node: without a flush PoCL can leave it unsubmitted.
    q.flush();
    watch(id);
    return true;
  } catch (...) {
    // Counted as never enqueued, so that releaseStranded frees the host nodes after it.
    done_[id] = ::cl::Event();
    std::lock_guard<std::mutex> lock(mutex_);
    fail(id, std::current_exception());
    return false;
  }
}

void Graph::Scheduler::enqueueDeviceNodes() {
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
    if (!nodes_[i].device) continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (abort_) return;
    }
    if (!enqueue(i)) return;
  }
}

// Host nodes that can no longer run (a device dependency was never enqueued) are
// released, so that the workers and the queues can drain.
void Graph::Scheduler::releaseStranded() {
  for (int i = 0; i < static_cast<int>(nodes_.size()); ++i) {
    if (nodes_[i].device || userEventSet_[i] || remaining_[i] == 0) continue;
    for (int d : nodes_[i].deps)
      if (nodes_[d].device && !done_[d]()) remaining_[i]--;
    if (remaining_[i] == 0) {
      failed_[i] = true;
      ready_.push_back(i);
    }
  }
  changed_.notify_all();
}

void Graph::Scheduler::drain() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (abort_) releaseStranded();
    changed_.wait(lock, [&] { return hostUnresolved_ == 0 && callbacksPending_ == 0; });
  }
  for (auto& w : workers_) w.join();
  for (int q = 0; q < rt_.queueCount(); ++q) rt_.queue(q).queue.finish();
  wallMs_ = msSince(t0_, Clock::now());
}

void Graph::Scheduler::rethrowFailure() const {
  if (!failure_) return;
  const std::string& name = nodes_[failedNode_].name;
  try {
    std::rethrow_exception(failure_);
  } catch (const std::exception& e) {
    std::throw_with_nested(NodeError(name, e.what()));
  } catch (...) {
    std::throw_with_nested(NodeError(name, "an exception of unknown type"));
  }
}

GraphStats Graph::Scheduler::stats() const {
  GraphStats stats;
  stats.wallMs = wallMs_;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    NodeTiming t = timing_[i];
    if (nodes_[i].device) {
      t.startMs = 1e300;
      t.endMs = -1e300;
      for (const auto& l : launches_[i]) {
        const double a = profiledMs(l.event, CL_PROFILING_COMMAND_START, deviceT0_);
        const double b = profiledMs(l.event, CL_PROFILING_COMMAND_END, deviceT0_);
        t.kernels.push_back({l.kernel, {a, b}});
        t.busyMs += b - a;
        t.startMs = std::min(t.startMs, a);
        t.endMs = std::max(t.endMs, b);
      }
      if (launches_[i].empty()) t.startMs = t.endMs = 0;
    }
    stats.busyMs += t.busyMs;
    stats.byKind[t.kind].count++;
    stats.byKind[t.kind].busyMs += t.busyMs;
    stats.nodes.push_back(std::move(t));
  }
  return stats;
}

int Graph::add(Node n) {
  if (n.device && (n.queue < 0 || n.queue >= rt_.queueCount()))
    throw std::invalid_argument("graph node '" + n.name + "': queue " + std::to_string(n.queue) + " of " +
                                std::to_string(rt_.queueCount()));
  for (int d : n.deps)
    if (d < 0 || d >= static_cast<int>(nodes_.size()))
      throw std::invalid_argument("graph node '" + n.name + "': dependency " + std::to_string(d) + " is not an earlier node");
  nodes_.push_back(std::move(n));
  return static_cast<int>(nodes_.size()) - 1;
}

int Graph::addDevice(std::string name, std::string kind, int queue, std::vector<int> deps, DeviceFn fn) {
  Node n;
  n.name = std::move(name);
  n.kind = std::move(kind);
  n.device = true;
  n.queue = queue;
  n.deps = std::move(deps);
  n.deviceFn = std::move(fn);
  return add(std::move(n));
}

int Graph::addHost(std::string name, std::string kind, std::vector<int> deps, HostFn fn) {
  Node n;
  n.name = std::move(name);
  n.kind = std::move(kind);
  n.deps = std::move(deps);
  n.hostFn = std::move(fn);
  return add(std::move(n));
}

GraphStats Graph::run(int hostThreads) {
  Scheduler s(rt_, nodes_);
  s.syncClocks();
  s.startWorkers(std::max(1, hostThreads));
  s.enqueueDeviceNodes();
  s.drain();
  s.rethrowFailure();
  return s.stats();
}

void writeChromeTrace(const GraphStats& stats, const std::string& path) {
  std::ofstream out(path + ".tmp");
  if (!out) throw std::runtime_error("cannot write trace file " + path);
  auto quoted = [](const std::string& s) {
    std::string r = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') r += '\\';
      r += c;
    }
    return r + "\"";
  };
  out << "{\"traceEvents\":[\n";
  bool first = true;
  auto slice = [&](const std::string& name, const std::string& cat, int tid, double startMs, double endMs) {
    out << (first ? "" : ",\n") << "{\"name\":" << quoted(name) << ",\"cat\":" << quoted(cat)
        << ",\"ph\":\"X\",\"pid\":1,\"tid\":" << tid << ",\"ts\":" << startMs * 1000.0
        << ",\"dur\":" << std::max(0.0, endMs - startMs) * 1000.0 << "}";
    first = false;
  };
  int maxQueue = -1, maxThread = -1;
  for (const auto& node : stats.nodes) {
    if (node.queue >= 0) {
      maxQueue = std::max(maxQueue, node.queue);
      for (const auto& k : node.kernels) slice(node.name + ": " + k.first, node.kind, node.queue, k.second.first, k.second.second);
    } else {
      maxThread = std::max(maxThread, node.hostThread);
      slice(node.name, node.kind, 100 + node.hostThread, node.startMs, node.endMs);
    }
  }
  for (int q = 0; q <= maxQueue; ++q)
    out << ",\n{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":" << q << ",\"args\":{\"name\":\"queue " << q
        << "\"}}";
  for (int t = 0; t <= maxThread; ++t)
    out << ",\n{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":" << 100 + t
        << ",\"args\":{\"name\":\"host worker " << t << "\"}}";
  out << "\n]}\n";
  out.close();
  if (!out || std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write trace file " + path);
}

}  // namespace bidacl::ocl
