#pragma once
#include <pybind11/pybind11.h>

#include <mutex>
#include <optional>
#include <string>

namespace bidacl::python {

namespace py = pybind11;

// The library's per-frame progress and its notes, relayed to an optional Python callable
// progress(done, total) from the library's worker threads. Each frame takes the GIL
// briefly, also to check for signals, so Ctrl+C stops a long run. An exception the
// callable raises (KeyboardInterrupt included) stops the run and is re-raised, as it
// was, by `call` once the library has returned.
class ProgressRelay {
 public:
  ProgressRelay(py::object callback, int total) : callback_(std::move(callback)), total_(total) {}
  // A new attempt (after an out-of-memory retry) counts from 0 again.
  void start();
  // From any thread, without the GIL.
  void advance();
  // What the run tells its caller (an out-of-memory retry), as a RuntimeWarning.
  void warn(const std::string& note);

  // Runs f without the GIL; when it fails because of the callable, re-raises the
  // callable's exception instead of the library's.
  template <class F>
  auto call(F&& f) {
    try {
      py::gil_scoped_release nogil;
      return f();
    } catch (...) {
      if (raised_) throw py::error_already_set(*raised_);
      throw;
    }
  }

 private:
  py::object callback_;
  int total_, count_ = 0;
  std::mutex mutex_;
  std::optional<py::error_already_set> raised_;
};

}  // namespace bidacl::python
