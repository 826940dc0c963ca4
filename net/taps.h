#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cl/runtime.h"

namespace bidacl::net {

// Named intermediate tensors of a forward pass, for a caller that asks for them (the
// parity tests): the forward taps a tensor under a name, the caller extracts it by that
// name afterwards, as with ncnn's Extractor::extract. The names are those of the golden
// files (golden/raft/fnet1.npy is the tap "fnet1"), at the padded size the network
// computes at.
//
// A name tapped more than once holds the concatenation of its parts along dimension 0,
// in the order of their item offsets: the frames of a recurrence, the chunks of a frame
// loop, the iterations of an update loop.
class Taps {
 public:
  Taps() = default;                            // keeps every tap
  explicit Taps(std::set<std::string> names);  // keeps only these

  bool wants(const std::string& name) const;
  // Keeps t, which nothing writes any more, as items [at, at + t.dim(0)) of `name`;
  // at < 0 appends it after the parts there are.
  void keep(const std::string& name, ocl::Tensor t, int64_t at = -1);

  bool has(const std::string& name) const { return parts_.count(name) > 0; }
  // The tensor tapped as `name`; throws std::out_of_range naming it when there is none,
  // std::logic_error when its parts leave a gap or differ in shape.
  ocl::Tensor extract(ocl::Queue& q, const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::optional<std::set<std::string>> wanted_;
  std::map<std::string, std::map<int64_t, ocl::Tensor>> parts_;  // by item offset
};

// What a forward pass is handed: the caller's Taps, or none (every tap is then a no-op
// and computes nothing), and a prefix for the names (a part's taps within the whole).
class Tap {
 public:
  Tap() = default;
  Tap(Taps& taps) : taps_(&taps) {}  // implicit: forward(q, …, taps) attaches them

  // The same taps with `prefix` before (`suffix` after) each name.
  Tap prefixed(const std::string& prefix) const;
  Tap suffixed(const std::string& suffix) const;

  // Keeps a copy of t as `name`.
  void operator()(ocl::Queue& q, const std::string& name, const ocl::Tensor& t) const;
  // Keeps a copy of t as items [at, at + t.dim(0)) of `name`.
  void operator()(ocl::Queue& q, const std::string& name, int64_t at, const ocl::Tensor& t) const;
  // Keeps what `compute` returns as `name`, calling it only when the tap is wanted: for
  // tensors that the forward computes for its taps alone.
  void operator()(const std::string& name, const std::function<ocl::Tensor()>& compute) const;

 private:
  std::string full(const std::string& name) const;
  Taps* wanting(const std::string& name) const;
  Taps* taps_ = nullptr;
  std::string prefix_, suffix_;
};

}  // namespace bidacl::net
