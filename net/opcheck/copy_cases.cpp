#include "net/ops/copy.h"
#include "net/ops/elementwise.h"
#include "net/opcheck/harness.h"
#include "net/reference/copy.h"
#include "net/reference/elementwise.h"

namespace bidacl::opcheck {
namespace {
Hosts same(const Hosts& h) { return {h[0]}; }

OpCase copyItems(std::string name, Arg x, Arg out) {
  return {"copyItems", std::move(name), {std::move(x)}, {std::move(out)},
          [](DeviceIo& io) { ops::copyItems(io.q, io.in[0], io.out[0]); }, same};
}

OpCase transposeNC(std::string name, Arg x, Arg out) {
  return {"transposeNC", std::move(name), {std::move(x)}, {std::move(out)},
          [](DeviceIo& io) { ops::transposeNC(io.q, io.in[0], io.out[0]); },
          [](const Hosts& h) { return Hosts{ref::transposeAdjacent(h[0], 0)}; }};
}

ocl::Shape swapped(ocl::Shape s) {
  std::swap(s[0], s[1]);
  return s;
}
}  // namespace

std::vector<OpCase> copyCases() {
  std::vector<OpCase> cases;
  cases.push_back({"concatChannels", "(2,{1,3,2},7,5) into a view",
                   {input({2, 1, 7, 5}), input({2, 3, 7, 5}).view(1, 2), input({2, 2, 7, 5})}, {output({2, 6, 7, 5}).view(2, 1)},
                   [](DeviceIo& io) { ops::concatChannels(io.q, io.in, io.out[0]); },
                   [](const Hosts& h) { return Hosts{ref::concatChannels(h)}; }});
  cases.push_back({"concatChannels", "5-D (1,{2,3},3,4,6)", {input({1, 2, 3, 4, 6}), input({1, 3, 3, 4, 6})},
                   {output({1, 5, 3, 4, 6})}, [](DeviceIo& io) { ops::concatChannels(io.q, io.in, io.out[0]); },
                   [](const Hosts& h) { return Hosts{ref::concatChannels(h)}; }});
  cases.push_back({"copy", "view to view, batch 3", {input({3, 2, 5, 7}).view(3, 1)}, {output({3, 2, 5, 7}).view(1, 4)},
                   [](DeviceIo& io) { ops::copy(io.q, io.in[0], io.out[0]); }, same});
  cases.push_back(copyItems("view to view, batch 3", input({3, 2, 5, 7}).view(1, 3), output({3, 2, 5, 7}).view(2, 1)));
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1, 1}, {2, 3, 7, 9}})
    cases.push_back(copyItems(ocl::shapeString(s) + " dense", input(s), output(s)));
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1}, {3, 5, 7, 9}, {4, 2, 1, 3, 5}})
    cases.push_back(transposeNC(ocl::shapeString(s), input(s), output(swapped(s))));
  cases.push_back(transposeNC("view in, view out", input({3, 4, 5, 7}).view(2, 3), output({4, 3, 5, 7}).view(1, 2)));
  cases.push_back({"transpose12", "(2,3,5,4,7) and back", {input({2, 3, 5, 4, 7})}, {output({2, 5, 3, 4, 7}), output({2, 3, 5, 4, 7})},
                   [](DeviceIo& io) {
                     ops::transpose12(io.q, io.in[0], io.out[0]);
                     ops::transpose12(io.q, io.out[0], io.out[1]);
                   },
                   [](const Hosts& h) { return Hosts{ref::transposeAdjacent(h[0], 1), h[0]}; }});
  cases.push_back({"transpose12", "view in, view out", {input({2, 3, 4, 5, 3}).view(1, 1)}, {output({2, 4, 3, 5, 3}).view(2, 1)},
                   [](DeviceIo& io) { ops::transpose12(io.q, io.in[0], io.out[0]); },
                   [](const Hosts& h) { return Hosts{ref::transposeAdjacent(h[0], 1)}; }});
  // The context split (docs/release-conventions.md#bidastereo-context-and-tfcl): net = tanh(first
  // half), inp = ReLU(second half), read from channel views of a batch of 2 and written into channel
  // views of other tensors.
  cases.push_back({"activation", "tanh/ReLU context split on views, batch 2", {input({2, 8, 7, 5}, -3, 3)},
                   {output({2, 4, 7, 5}).view(0, 3), output({2, 4, 7, 5}).view(2, 0)},
                   [](DeviceIo& io) {
                     ops::activation(io.q, io.in[0].channels(0, 4), io.out[0], ops::Act::Tanh);
                     ops::activation(io.q, io.in[0].channels(4, 4), io.out[1], ops::Act::ReLU);
                   },
                   [](const Hosts& h) {
                     return Hosts{ref::affine(ref::channelSlice(h[0], 0, 4), 1, 0, ops::Act::Tanh),
                                  ref::affine(ref::channelSlice(h[0], 4, 4), 1, 0, ops::Act::ReLU)};
                   }});
  cases = allSmall(std::move(cases));
  // The networks' sizes (perf mode): the device's copy bandwidth on 256 MiB (the yardstick
  // of the gathers), a 1/4 feature map into a channel view (the concatenations), a
  // transpose of 8 frames' features.
  cases.push_back(atNetworkSize({"copy", "(1,64,1024,1024) dense", {input({1, 64, 1024, 1024})}, {output({1, 64, 1024, 1024})},
                                 [](DeviceIo& io) { ops::copy(io.q, io.in[0], io.out[0]); }, same}));
  const ocl::Shape features = {4, 128, 136, 240};
  cases.push_back(atNetworkSize({"copy", ocl::shapeString(features) + " into a channel view", {input(features)},
                                 {output(features).view(128, 0)},
                                 [](DeviceIo& io) { ops::copy(io.q, io.in[0], io.out[0]); }, same}));
  cases.push_back(atNetworkSize(copyItems(ocl::shapeString(features) + " into a channel view", input(features),
                                          output(features).view(128, 0))));
  cases.push_back(atNetworkSize(transposeNC("(8,128,68,120)", input({8, 128, 68, 120}), output({128, 8, 68, 120}))));
  return cases;
}

}  // namespace bidacl::opcheck
