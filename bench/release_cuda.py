"""The authors' release (PyTorch) timed on the frames bench_networks times bidacl on: the
same synthetic frames, sizes, window and iterations, one warm-up call then one timed call
per network and size. Used by bench/device_check.sh where PyTorch with CUDA is importable.

  python3 release_cuda.py BASELINE_DIR [--device cuda] [--sizes 256x512,720x1280] [--frames 4] [--iters N]

BASELINE_DIR holds the release and its environment (../shared/baseline: refenv.py,
time_official.py, bidavideo/). Prints one row per network and size:
network HxW ms/frame peak-MB (CUDA's peak allocated), or the reason it could not run.
"""
import argparse
import math
import sys
import time


def frames(torch, T, h, w, shift):
    """bench_networks' frames: (T,3,h,w) RGB 0..255 panning by 2 px per frame."""
    t = torch.arange(T, dtype=torch.float32).view(T, 1, 1, 1)
    c = torch.arange(3, dtype=torch.float32).view(1, 3, 1, 1)
    y = torch.arange(h, dtype=torch.float32).view(1, 1, h, 1)
    x = torch.arange(w, dtype=torch.float32).view(1, 1, 1, w)
    u = x + shift + 2.0 * t
    return 127.5 + 60.0 * torch.sin(0.13 * u + 0.07 * y + c) + 60.0 * torch.sin(0.031 * u - 0.05 * y)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("baseline")
    ap.add_argument("--device", default="cuda")
    ap.add_argument("--sizes", default="256x512,720x1280")
    ap.add_argument("--frames", type=int, default=4)
    ap.add_argument("--iters", type=int, default=0)
    a = ap.parse_args()
    import torch
    real_cuda = (torch.Tensor.cuda, torch.nn.Module.cuda)
    sys.path.insert(0, a.baseline)
    import refenv  # noqa: F401  (imports the release; makes .cuda() the identity for CPU runs)
    import time_official
    if a.device != "cpu":  # the release calls .cuda() itself: give it back
        torch.Tensor.cuda, torch.nn.Module.cuda = real_cuda
    dev = torch.device(a.device)

    def sync():
        if dev.type == "cuda":
            torch.cuda.synchronize()

    def it(n):
        return a.iters or n

    def raft(L, R):
        m = refenv.build_raft(0).to(dev).eval()
        return lambda: m(L[0:1], R[0:1], iters=it(20), test_mode=True)

    def searaft(L, R):
        m = refenv.build_searaft(0).to(dev).eval()
        return lambda: m(L[0:1], R[0:1], iters=it(4), test_mode=True)

    def padded(builder, iters, pick):
        def make(L, R):
            m, Padder = builder()
            m = m.to(dev).eval()
            pd = Padder(L[0:1].shape, divis_by=32)
            l, r = pd.pad(L[0:1], R[0:1])
            return lambda: pick(m(l, r, iters=it(iters), test_mode=True))
        return make

    def stabilizer(L, R):
        m = refenv.build_bidastabilizer(0).to(dev)
        disp = torch.full((1, L.shape[0], 1, L.shape[2], L.shape[3]), -12.0, device=dev)
        return lambda: m(L[None], disp)

    def bidastereo(L, R):
        m = refenv.build_bidastereo(0).to(dev)
        return lambda: m.forward_batch_test({"stereo_video": torch.stack([L, R], 1)}, kernel_size=20, iters=it(20))

    networks = [("RAFT", raft, False), ("RAFT-Stereo", padded(time_official.raft_stereo, 32, lambda o: o[1]), False),
                ("SEA-RAFT-S", searaft, False), ("BiDAStabilizer", stabilizer, True),
                ("BiDAStereo", bidastereo, True), ("IGEV-Stereo", padded(time_official.igev_stereo, 32, lambda o: o), False)]
    print(f"release on {dev} (torch {torch.__version__})", flush=True)
    with torch.no_grad():
        for size in a.sizes.split(","):
            h, w = map(int, size.split("x"))
            for name, make, video in networks:
                T = a.frames if video else 1
                try:
                    L = frames(torch, T, h, w, 0.0).to(dev)
                    R = frames(torch, T, h, w, -6.0).to(dev)
                    call = make(L, R)
                    call()
                    sync()
                    if dev.type == "cuda":
                        torch.cuda.reset_peak_memory_stats()
                    t0 = time.perf_counter()
                    call()
                    sync()
                    ms = 1e3 * (time.perf_counter() - t0) / T
                    peak = torch.cuda.max_memory_allocated() / 1048576.0 if dev.type == "cuda" else math.nan
                    print(f"{name} {h}x{w} {ms:.1f} {peak:.0f}", flush=True)
                except Exception as e:  # one network that cannot run must not hide the others
                    print(f"{name} {h}x{w} n/a {type(e).__name__}: {str(e).splitlines()[0][:80] if str(e) else ''}",
                          flush=True)
                finally:
                    if dev.type == "cuda":
                        torch.cuda.empty_cache()


if __name__ == "__main__":
    main()
