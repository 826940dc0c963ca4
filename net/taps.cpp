#include "net/taps.h"

#include <stdexcept>

#include "net/ops/copy.h"

namespace bidacl::net {

Taps::Taps(std::set<std::string> names) : wanted_(std::move(names)) {}

bool Taps::wants(const std::string& name) const { return !wanted_ || wanted_->count(name) > 0; }

void Taps::keep(const std::string& name, ocl::Tensor t, int64_t at) {
  if (t.empty()) return;
  auto& parts = parts_[name];
  if (at < 0) at = parts.empty() ? 0 : parts.rbegin()->first + parts.rbegin()->second.dim(0);
  if (!parts.emplace(at, std::move(t)).second)
    throw std::logic_error("tap '" + name + "': item " + std::to_string(at) + " tapped twice");
}

ocl::Tensor Taps::extract(ocl::Queue& q, const std::string& name) const {
  const auto it = parts_.find(name);
  if (it == parts_.end()) throw std::out_of_range("no tensor was tapped as '" + name + "'");
  const auto& parts = it->second;
  const ocl::Tensor& first = parts.begin()->second;
  if (parts.size() == 1 && parts.begin()->first == 0) return first;
  ocl::Shape shape = first.shape();
  shape[0] = 0;
  for (const auto& [at, t] : parts) {
    ocl::Shape s = t.shape();
    s[0] = shape[0];
    if (at != shape[0] || s != shape)
      throw std::logic_error("tap '" + name + "': a part " + ocl::shapeString(t.shape()) + " at item " +
                             std::to_string(at) + " does not continue " + ocl::shapeString(shape));
    shape[0] += t.dim(0);
  }
  ocl::Tensor all(*q.runtime, shape);
  for (const auto& [at, t] : parts) ops::copy(q, t, all.items(at, t.dim(0)));
  return all;
}

std::vector<std::string> Taps::names() const {
  std::vector<std::string> names;
  for (const auto& entry : parts_) names.push_back(entry.first);
  return names;
}

Tap Tap::prefixed(const std::string& prefix) const {
  Tap t = *this;
  t.prefix_ += prefix;
  return t;
}

Tap Tap::suffixed(const std::string& suffix) const {
  Tap t = *this;
  t.suffix_ = suffix + t.suffix_;
  return t;
}

std::string Tap::full(const std::string& name) const { return prefix_ + name + suffix_; }

Taps* Tap::wanting(const std::string& name) const { return taps_ && taps_->wants(full(name)) ? taps_ : nullptr; }

void Tap::operator()(ocl::Queue& q, const std::string& name, int64_t at, const ocl::Tensor& t) const {
  Taps* taps = wanting(name);
  if (!taps || t.empty()) return;
  ocl::Tensor copy(*q.runtime, t.shape());
  ops::copy(q, t, copy);
  taps->keep(full(name), copy, at);
}

void Tap::operator()(ocl::Queue& q, const std::string& name, const ocl::Tensor& t) const { (*this)(q, name, -1, t); }

void Tap::operator()(const std::string& name, const std::function<ocl::Tensor()>& compute) const {
  if (Taps* taps = wanting(name)) taps->keep(full(name), compute());
}

}  // namespace bidacl::net
