"""FLOPs per frame of each case bench/compare_official times, counted on the authors' release
(the copy given by --release, run through its time_official.py's builders) at one size.

  /usr/bin/python3 bench/compare_official_flops.py --release DIR --hw 256x512 --frames 4 --json OUT
                   [--cases stabilizer,searaft,raft,raftstereo,rs_stab,bidastereo,igev]

2 FLOP per multiply-add. Convolutions (2-D and 3-D, transposed included) are counted exactly
from every conv module's input, weight, output, stride and groups (forward hooks): PyTorch
1.13's profiler counts a conv2d at its input size, ignoring stride and groups. Matrix products
(mm, addmm, bmm, baddbmm: the correlation volumes) and the elementwise mul/add are taken from
the profiler (with_flops); other elementwise ops (sigmoid, tanh, division, ...) are not counted.
A conv2d the profiler saw outside a conv module is reported (`convs_outside_modules`), so a
count that misses one says so. BiDAStereo is counted at 2 and 4 iterations and extrapolated
(an even count n runs n/2 iterations at 1/16, n/2 at 1/8 and n at 1/4, each repeating the
same work), which gives 10 and 20 exactly. The values of the
frames and weights do not change the work; the frames are random.

Also lists the convolution shapes that carry the most FLOPs (`top_convs`), the shapes
bench_conv times for the roofline. Needs Debian's python3-torch (and python3-torchvision for
IGEV-Stereo).
"""
import argparse
import collections
import json
import os
import sys

import torch
import torch.nn as nn

MATMUL = ("aten::mm", "aten::addmm", "aten::bmm", "aten::baddbmm")
ELEMENTWISE = ("aten::mul", "aten::add", "aten::mul_", "aten::add_")
CONVS = (nn.Conv2d, nn.Conv3d, nn.ConvTranspose2d, nn.ConvTranspose3d)


def conv_flops(m, x, y):
    """2 · multiply-adds of one conv call: each output of a conv reduces C/groups · kernel taps;
    each input of a transposed one spreads over O/groups · kernel taps (both weight.shape[1])."""
    taps = m.weight.shape[1] * m.weight.shape[2:].numel()
    return 2 * (x.numel() if m.transposed else y.numel()) * taps


def conv_label(m, x):
    """Like bench_conv's labels: '3x3 s2 64->96 @128x256', 3-D ones 'N1 T4' too."""
    k = "x".join(map(str, m.kernel_size))
    s = "" if max(m.stride) == 1 else f" s{max(m.stride)}"
    dw = "dw" if m.groups > 1 and m.groups == m.in_channels else ""
    t = f" T{x.shape[2]}" if x.dim() == 5 else ""
    n = f" N{x.shape[0]}" if x.shape[0] > 1 else ""
    return f"{'3d ' if x.dim() == 5 else ''}{dw}{k}{s} {m.in_channels}->{m.out_channels}{n}{t} @{x.shape[-2]}x{x.shape[-1]}"


class Counter:
    """Counts one call's FLOPs: conv modules through hooks, the rest through the profiler."""

    def __init__(self, models):
        self.convs = collections.OrderedDict()  # label -> dict(shape, gflop, calls)
        self.conv = 0
        self.hooked2d = 0
        self.handles = []
        for model in models:
            for m in model.modules():
                if isinstance(m, CONVS):
                    self.handles.append(m.register_forward_hook(self.hook))

    def hook(self, m, inputs, y):
        x = inputs[0]
        f = conv_flops(m, x, y)
        self.conv += f
        self.hooked2d += isinstance(m, nn.Conv2d)
        if isinstance(m, (nn.Conv2d, nn.Conv3d)) and max(m.dilation) == 1 and not isinstance(m.padding, str):
            label = conv_label(m, x)
            e = self.convs.setdefault(label, dict(label=label, x=list(x.shape), w=list(m.weight.shape),
                                                  stride=max(m.stride), groups=m.groups,
                                                  padding=list(m.padding), flops=0, calls=0))
            e["flops"] += f
            e["calls"] += 1

    def run(self, fn):
        with torch.profiler.profile(activities=[torch.profiler.ProfilerActivity.CPU], with_flops=True) as prof:
            fn()
        matmul = elementwise = 0
        profiled2d = 0
        for e in prof.key_averages():
            if e.key in MATMUL:
                matmul += e.flops
            elif e.key in ELEMENTWISE:
                elementwise += e.flops
            elif e.key == "aten::conv2d":
                profiled2d += e.count
        for h in self.handles:
            h.remove()
        return dict(conv=self.conv, matmul=matmul, elementwise=elementwise,
                    total=self.conv + matmul + elementwise, convs_outside_modules=profiled2d - self.hooked2d)


def count(models, fn, frames):
    """FLOPs per frame of fn() (which handles `frames` frames), with the conv shapes' share."""
    c = Counter(models)
    r = c.run(fn)
    per_frame = {k: (v / frames if k != "convs_outside_modules" else v) for k, v in r.items()}
    shapes = []
    for e in c.convs.values():
        e = dict(e, gflop_per_frame=e.pop("flops") / frames * 1e-9)
        shapes.append(e)
    return per_frame, shapes


def gflop(r):
    return {k: (v * 1e-9 if k != "convs_outside_modules" else v) for k, v in r.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--release", required=True, help="the release's copy holding time_official.py")
    ap.add_argument("--hw", default="256x512")
    ap.add_argument("--frames", type=int, default=4)
    ap.add_argument("--cases", default="stabilizer,searaft,raft,raftstereo,rs_stab,bidastereo,igev")
    ap.add_argument("--json", required=True)
    ap.add_argument("--top", type=int, default=3, help="dominant conv shapes kept per case")
    a = ap.parse_args()
    if not os.path.isfile(os.path.join(a.release, "time_official.py")):
        raise SystemExit(f"compare_official_flops: no time_official.py in --release {a.release}")
    sys.path.insert(0, os.path.abspath(a.release))
    import time_official as t  # noqa: E402  (the release's builders, patched for the CPU by its refenv)
    H, W = map(int, a.hw.split("x"))
    T = a.frames
    torch.set_num_threads(2)
    torch.manual_seed(0)
    L = torch.rand(T, 3, H, W) * 255
    R = torch.rand(T, 3, H, W) * 255
    cases = a.cases.split(",")
    out = dict(hw=a.hw, frames=T, torch=torch.__version__, how=__doc__.split("\n\n")[2].replace("\n", " "),
               cases={}, top_convs=[])
    top = {}

    def keep(name, per_frame, shapes):
        out["cases"][name] = gflop(per_frame)
        print(f"{name:14s} {per_frame['total'] * 1e-9:9.2f} GFLOP/frame", flush=True)
        for s in sorted(shapes, key=lambda s: -s["gflop_per_frame"])[:a.top]:
            e = top.setdefault(s["label"], dict(s, cases=[]))
            e["cases"].append(name)
        out["top_convs"] = sorted(top.values(), key=lambda s: -s["gflop_per_frame"])
        with open(a.json, "w") as f:  # after every case: a failure later keeps the counts made
            json.dump(out, f, indent=1)

    with torch.no_grad():
        if "stabilizer" in cases:
            disp = -(5.0 + 10.0 * torch.rand(1, T, 1, H, W))
            ff, fb = t.smooth_flow(T - 1, H, W, 1)[None], t.smooth_flow(T - 1, H, W, 2)[None]
            m = t.build_bidastabilizer(0)
            m.compute_flow = lambda seq: (ff, fb)
            keep("stabilizer", *count([m], lambda: m(L[None], disp), T))
        if "searaft" in cases:
            m = t.build_searaft(0)
            keep("searaft", *count([m], lambda: m(L[0:1], L[1:2], iters=4, test_mode=True), 1))
        if "raft" in cases:
            m = t.build_raft(0)
            keep("raft", *count([m], lambda: m(L[0:1], L[1:2], iters=20, test_mode=True), 1))
        if "raftstereo" in cases or "rs_stab" in cases:
            m, Padder = t.raft_stereo()

            def one():
                pd = Padder(L[0:1].shape, divis_by=32)
                return m(*pd.pad(L[0:1], R[0:1]), iters=32, test_mode=True)

            rs, rs_shapes = count([m], one, 1)
            if "raftstereo" in cases:
                keep("raftstereo", rs, rs_shapes)
            if "rs_stab" in cases:
                s = t.build_bidastabilizer(0)
                s.train()  # as time_official's rs_stab: the release never calls eval()
                D = -(5.0 + 10.0 * torch.rand(T, 1, H, W))
                st, st_shapes = count([s], lambda: s.forward_batch(L, D, kernel_size=50), T)
                keep("rs_stab", {k: rs[k] + st[k] for k in rs}, rs_shapes + st_shapes)
        if "bidastereo" in cases:
            b = t.build_bidastereo(0)
            video = {"stereo_video": torch.stack([L, R], 1)}
            two, s2 = count([b], lambda: b.forward_batch_test(video, kernel_size=20, iters=2), T)
            four, s4 = count([b], lambda: b.forward_batch_test(video, kernel_size=20, iters=4), T)
            g2 = {e["label"]: e["gflop_per_frame"] for e in s2}
            for n in (10, 20):
                steps = (n - 2) / 2  # 2-iteration steps past 2
                r = {k: two[k] + steps * (four[k] - two[k]) for k in two}
                r["convs_outside_modules"] = max(two["convs_outside_modules"], four["convs_outside_modules"])
                shapes = [dict(e, gflop_per_frame=g2.get(e["label"], 0) +
                               steps * (e["gflop_per_frame"] - g2.get(e["label"], 0))) for e in s4]
                keep(f"bidastereo{n}", r, shapes)
        if "igev" in cases:
            m, Padder = t.igev_stereo()

            def igev_one():
                pd = Padder(L[0:1].shape, divis_by=32)
                return m(*pd.pad(L[0:1], R[0:1]), iters=32, test_mode=True)

            keep("igev", *count([m], igev_one, 1))


if __name__ == "__main__":
    main()
