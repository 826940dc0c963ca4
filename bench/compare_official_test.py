"""CTest of bench/compare_official's report: the table and the picture from a small timings JSON
(no bidacl run, no release, no PyTorch), and its refusal of a bad --hw."""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "compare_official")

TIMINGS = {
    "machine": {"date": "2026-12-17 13:00", "cpu": "Test CPU", "device": "test device", "threads": 2,
                "load_before": 0.1, "load_after": 0.2},
    "hw": "256x512", "frames": 4, "fma_peak_gflops": 400.0, "bandwidth_gbs": {"host_triad": 20.0, "opencl_triad": 16.0},
    "flops_source": "test figures", "notes": ["frames: none, a test"],
    "rows": [
        {"case": "raftstereo", "what": "RAFT-Stereo, 32 iterations", "bidacl_by": "bench_networks RAFT-Stereo",
         "release_s": 10.0, "bidacl_s": 4.0, "gflop_per_frame": 1600.0},
        {"case": "igev", "what": "IGEV-Stereo, 32 iterations", "bidacl_by": "bench_networks IGEV-Stereo",
         "release_s": 1.5, "bidacl_s": 3.0, "gflop_per_frame": 300.0},
        {"case": "bidastereo10", "what": "bidastereo --iters 10", "bidacl_by": "bidacl run --method bidastereo",
         "release_s": 20.0, "bidacl_s": None, "gflop_per_frame": None},
    ],
    "roofline": [{"label": "3x3 384->128 @64x128", "kind": "conv", "gflops": 200.0, "intensity": 390.0},
                 {"label": "gruCombine", "kind": "memory", "gflops": 1.5, "intensity": 0.1875}],
}


def rows_of(table):
    """Table cells by the row's first cell."""
    out = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if line.startswith("| ") and len(cells) == 8:
            out[cells[0]] = cells
    return out


def main():
    failures = []

    def check(what, ok):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "t.json")
        with open(src, "w") as f:
            json.dump(TIMINGS, f)
        out = os.path.join(d, "out")
        r = subprocess.run([sys.executable, TOOL, "--report", src, "--out", out], capture_output=True, text=True)
        check("--report exits 0", r.returncode == 0)
        with open(os.path.join(out, "compare_official.md")) as f:
            rows = rows_of(f.read())
        rs, ig, bs = (rows.get(k, [""] * 8) for k in ("RAFT-Stereo, 32 iterations", "IGEV-Stereo, 32 iterations",
                                                      "bidastereo --iters 10"))
        check("ratio release/bidacl 10/4 = 2.50×", rs[4] == "2.50×")
        check("bidacl GFLOP/s 1600/4 = 400, 100 % of the 400 GFLOP/s peak", rs[6] == "400" and rs[7] == "100 %")
        check("a slower case shows its ratio below 1 (0.50×) and 25 % of peak", ig[4] == "0.50×" and ig[7] == "25 %")
        check("a missing bidacl time leaves its ratio and rate empty", bs[3] == "–" and bs[4] == "–" and bs[6] == "–")
        check("the table is also printed", "| RAFT-Stereo, 32 iterations |" in r.stdout)
        png = os.path.join(out, "compare_official.png")
        try:
            import matplotlib  # noqa: F401
            with open(png, "rb") as f:
                check("the picture is a PNG", f.read(8) == b"\x89PNG\r\n\x1a\n")
        except ImportError:
            check("without matplotlib it says there is no picture", "no picture" in r.stdout)
        bad = subprocess.run([sys.executable, TOOL, "--hw", "250x512", "--dry", "--out", os.path.join(d, "bad")],
                             capture_output=True, text=True)
        check("--hw 250x512 is refused naming the option", bad.returncode != 0 and "--hw 250x512" in bad.stderr)
        check("a refused run writes nothing", not os.path.exists(os.path.join(d, "bad")))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
