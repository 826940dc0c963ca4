#include "net/ops/copy.h"
#include "net/ops/elementwise.h"
#include "net/opcheck/harness.h"
#include "net/opcheck/views.h"
#include "net/reference/copy.h"
#include "net/reference/elementwise.h"

namespace bidacl::opcheck {

std::vector<OpCase> copyCases() {
  std::vector<OpCase> cases;
  cases.push_back({"concatChannels", "(2,{1,3,2},7,5) into a view", [](ocl::Runtime& rt, std::mt19937& rng) {
                     std::vector<HostTensor> parts = {randomHost(rng, {2, 1, 7, 5}), randomHost(rng, {2, 3, 7, 5}),
                                                      randomHost(rng, {2, 2, 7, 5})};
                     std::vector<ocl::Tensor> dparts = {toDevice(rt, parts[0]), toDeviceView(rt, rng, parts[1], 1, 2),
                                                        toDevice(rt, parts[2])};
                     ViewOutput out(rt, rng, {2, 6, 7, 5}, 2, 1);
                     ops::concatChannels(rt.queue(0), dparts, out.view);
                     return out.check(rt.queue(0), ref::concatChannels(parts));
                   }});
  cases.push_back({"concatChannels", "5-D (1,{2,3},3,4,6)", [](ocl::Runtime& rt, std::mt19937& rng) {
                     std::vector<HostTensor> parts = {randomHost(rng, {1, 2, 3, 4, 6}), randomHost(rng, {1, 3, 3, 4, 6})};
                     ocl::Tensor out(rt, {1, 5, 3, 4, 6});
                     ops::concatChannels(rt.queue(0), {toDevice(rt, parts[0]), toDevice(rt, parts[1])}, out);
                     return compare(toHost(rt.queue(0), out), ref::concatChannels(parts));
                   }});
  cases.push_back({"copy", "view to view, batch 3", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {3, 2, 5, 7});
                     ViewOutput out(rt, rng, x.shape, 1, 4);
                     ops::copy(rt.queue(0), toDeviceView(rt, rng, x, 3, 1), out.view);
                     return out.check(rt.queue(0), x);
                   }});
  cases.push_back({"copyItems", "view to view, batch 3", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {3, 2, 5, 7});
                     ViewOutput out(rt, rng, x.shape, 2, 1);
                     ops::copyItems(rt.queue(0), toDeviceView(rt, rng, x, 1, 3), out.view);
                     return out.check(rt.queue(0), x);
                   }});
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1, 1}, {2, 3, 7, 9}})
    cases.push_back({"copyItems", ocl::shapeString(s) + " dense", [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, s);
                       ops::copyItems(rt.queue(0), dx, out);
                       return compare(toHost(rt.queue(0), out), x);
                     }});
  for (const ocl::Shape& s : std::vector<ocl::Shape>{{1, 1, 1}, {3, 5, 7, 9}, {4, 2, 1, 3, 5}})
    cases.push_back({"transposeNC", ocl::shapeString(s), [s](ocl::Runtime& rt, std::mt19937& rng) {
                       auto x = randomHost(rng, s);
                       ocl::Shape os = s;
                       std::swap(os[0], os[1]);
                       ocl::Tensor dx = toDevice(rt, x), out(rt, os);
                       ops::transposeNC(rt.queue(0), dx, out);
                       return compare(toHost(rt.queue(0), out), ref::transposeAdjacent(x, 0));
                     }});
  cases.push_back({"transposeNC", "view in, view out", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {3, 4, 5, 7});
                     ViewOutput out(rt, rng, {4, 3, 5, 7}, 1, 2);
                     ops::transposeNC(rt.queue(0), toDeviceView(rt, rng, x, 2, 3), out.view);
                     return out.check(rt.queue(0), ref::transposeAdjacent(x, 0));
                   }});
  cases.push_back({"transpose12", "(2,3,5,4,7) and back", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 3, 5, 4, 7});
                     ocl::Tensor dx = toDevice(rt, x), mid(rt, {2, 5, 3, 4, 7}), back(rt, x.shape);
                     ops::transpose12(rt.queue(0), dx, mid);
                     auto r = compare(toHost(rt.queue(0), mid), ref::transposeAdjacent(x, 1));
                     ops::transpose12(rt.queue(0), mid, back);
                     auto r2 = compare(toHost(rt.queue(0), back), x);
                     return r2.maxError > r.maxError ? r2 : r;
                   }});
  cases.push_back({"transpose12", "view in, view out", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto x = randomHost(rng, {2, 3, 4, 5, 3});
                     ViewOutput out(rt, rng, {2, 4, 3, 5, 3}, 2, 1);
                     ops::transpose12(rt.queue(0), toDeviceView(rt, rng, x, 1, 1), out.view);
                     return out.check(rt.queue(0), ref::transposeAdjacent(x, 1));
                   }});
  // The context split (docs/release-conventions.md#bidastereo-context-and-tfcl): net = tanh(first
  // half), inp = ReLU(second half), read from channel views of a batch of 2 and written into channel
  // views of other tensors.
  cases.push_back({"activation", "tanh/ReLU context split on views, batch 2", [](ocl::Runtime& rt, std::mt19937& rng) {
                     auto f = randomHost(rng, {2, 8, 7, 5}, -3, 3);
                     ocl::Tensor df = toDevice(rt, f);
                     ViewOutput net(rt, rng, {2, 4, 7, 5}, 0, 3), inp(rt, rng, {2, 4, 7, 5}, 2, 0);
                     ops::activation(rt.queue(0), df.channels(0, 4), net.view, ops::Act::Tanh);
                     ops::activation(rt.queue(0), df.channels(4, 4), inp.view, ops::Act::ReLU);
                     auto a = net.check(rt.queue(0), ref::affine(ref::channelSlice(f, 0, 4), 1, 0, ops::Act::Tanh));
                     auto b = inp.check(rt.queue(0), ref::affine(ref::channelSlice(f, 4, 4), 1, 0, ops::Act::ReLU));
                     return b.maxError > a.maxError ? b : a;
                   }});
  return allSmall(std::move(cases));
}

}  // namespace bidacl::opcheck
