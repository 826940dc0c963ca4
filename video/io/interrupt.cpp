#include "video/io/interrupt.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unistd.h>

namespace bidacl::io {
namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
// Path → how many live registrations name it.
std::map<std::string, int>& registry() {
  static std::map<std::string, int> paths;
  return paths;
}

// Writers may still be creating files in a directory while it is removed, so a removal
// that finds it not empty is tried again.
void removeNow(const std::string& path) {
  std::error_code ec;
  for (int attempt = 0; attempt < 10; ++attempt) {
    std::filesystem::remove_all(path, ec);
    if (!std::filesystem::exists(path, ec)) return;
  }
  std::fprintf(stderr, "bidacl: could not remove %s\n", path.c_str());
}

[[noreturn]] void waitForSignals(sigset_t signals) {
  int signal = 0;
  while (sigwait(&signals, &signal) != 0) {
  }
  std::lock_guard<std::mutex> lock(registryMutex());
  for (const auto& [path, count] : registry()) {
    std::fprintf(stderr, "bidacl: %s: removing %s\n", signal == SIGINT ? "interrupted" : "terminated", path.c_str());
    removeNow(path);
  }
  std::fflush(stderr);
  _exit(128 + signal);
}

}  // namespace

void handleInterrupts() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  sigset_t blocked = signals;
  // A closed pipe (bidacl … | head) then fails the write instead of killing the run midway.
  sigaddset(&blocked, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &blocked, nullptr);
  std::thread(waitForSignals, signals).detach();
}

InterruptCleanup::InterruptCleanup(std::string path) : path_(std::move(path)) {
  std::lock_guard<std::mutex> lock(registryMutex());
  ++registry()[path_];
}

InterruptCleanup::~InterruptCleanup() {
  std::lock_guard<std::mutex> lock(registryMutex());
  auto it = registry().find(path_);
  if (it != registry().end() && --it->second == 0) registry().erase(it);
}

}  // namespace bidacl::io
