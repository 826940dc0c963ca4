#pragma once
#include <string>

namespace bidacl::io {

// SIGINT, SIGTERM and SIGHUP end the process with 130, 143 and 129 after removing every
// path that a live InterruptCleanup names (the partial output directories and temporary files), so
// an interrupted run leaves nothing half-written. A signal handler may not remove
// directories, so the signals are blocked and one thread waits for them (SIGPIPE is
// blocked too: a write to a closed pipe then fails instead of killing the run): call this
// first in main, before any other thread starts (threads inherit the blocked mask).
void handleInterrupts();

// Registers `path` for removal on an interrupt while this object lives.
class InterruptCleanup {
 public:
  explicit InterruptCleanup(std::string path);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

 private:
  std::string path_;
};

}  // namespace bidacl::io
