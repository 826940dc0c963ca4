#include "video/pipeline/network_methods.h"

namespace bidacl::pipeline {

const std::vector<NetworkMethod>& networkMethods() {
  static const std::vector<NetworkMethod> all = {};
  return all;
}

const NetworkMethod* findNetworkMethod(const std::string& name) {
  for (const auto& m : networkMethods())
    if (name == m.name) return &m;
  return nullptr;
}

int smallerWindow(int window, int frames, int minimum) {
  const int half = (window == 0 || window > frames ? frames : window) / 2;
  return half >= minimum ? half : 0;
}

}  // namespace bidacl::pipeline
