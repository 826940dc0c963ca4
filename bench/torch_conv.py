"""PyTorch's CPU time for bench_conv's shapes, on the same machine in the same run.

bench_conv calls this with its shapes as JSON (label, x, w, stride, groups, padding); it
prints one line per shape, "label<TAB>ms per call", for conv + ReLU (padding k//2 where
the shape gives none) in
float32 on all cores (torch's own thread pool), best of the calls made in
--min-seconds. Run with Debian's /usr/bin/python3 (python3-torch).
"""
import json
import os
import sys
import time

import torch
import torch.nn.functional as F


def main():
    shapes = json.loads(sys.argv[1])
    min_seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
    torch.set_num_threads(os.cpu_count() or 1)
    torch.manual_seed(1)
    with torch.no_grad():
        for s in shapes:
            x = torch.rand(s["x"]) * 2 - 1
            w = (torch.rand(s["w"]) * 2 - 1) / (s["w"][1] * max(1, torch.tensor(s["w"][2:]).prod().item())) ** 0.5
            b = torch.rand(s["w"][0]) * 0.2 - 0.1
            pad = s.get("padding") or [k // 2 for k in s["w"][2:]]
            conv = F.conv3d if len(s["w"]) == 5 else F.conv2d
            run = lambda: F.relu(conv(x, w, b, stride=s["stride"], padding=pad, groups=s["groups"]))
            run()
            best, spent = float("inf"), 0.0
            while spent < min_seconds:
                t0 = time.perf_counter()
                run()
                dt = time.perf_counter() - t0
                best, spent = min(best, dt), spent + dt
            print(f"{s['label']}\t{best * 1e3:.3f}", flush=True)


if __name__ == "__main__":
    main()
