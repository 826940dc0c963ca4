"""The table and the picture of bench/compare_official, from its timings JSON (compare_official.json).

The JSON holds: machine (device, cpu, date, threads, load averages), hw, frames, fma_peak_gflops,
bandwidth_gbs ({"host_triad", "opencl_triad"}), flops_source, notes (list of lines), rows (each:
case, what, bidacl_by, release_s, bidacl_s: seconds per frame or null, gflop_per_frame or null)
and roofline (bench_conv's rows: label, kind, gflops, intensity). Only the standard library is
needed for the table; the picture needs matplotlib (Debian's python3-matplotlib).
"""
def ratio(row):
    """The release's time over bidacl's (> 1: bidacl is faster), or None."""
    r, b = row.get("release_s"), row.get("bidacl_s")
    return r / b if r and b else None


def bidacl_gflops(row):
    g, b = row.get("gflop_per_frame"), row.get("bidacl_s")
    return g / b if g and b else None


def _num(v, fmt):
    return "–" if v is None else format(v, fmt)


def table(d):
    """The markdown table: one row per case, with the ratio and bidacl's share of the FMA peak."""
    peak = d.get("fma_peak_gflops")
    lines = ["| network / method | bidacl timed by | release s/frame | bidacl s/frame | ratio | GFLOP/frame | "
             "bidacl GFLOP/s | % of FMA peak |",
             "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for row in d["rows"]:
        g = bidacl_gflops(row)
        r = ratio(row)
        lines.append("| {} | {} | {} | {} | {} | {} | {} | {} |".format(
            row["what"], row["bidacl_by"], _num(row.get("release_s"), ".3f"), _num(row.get("bidacl_s"), ".3f"),
            "–" if r is None else f"{r:.2f}×", _num(row.get("gflop_per_frame"), ".1f"), _num(g, ".0f"),
            "–" if g is None or not peak else f"{100 * g / peak:.0f} %"))
    return "\n".join(lines)


def header(d):
    m = d.get("machine", {})
    bw = d.get("bandwidth_gbs", {})
    out = [f"{m.get('date', '')}, {m.get('cpu', '?')}, {m.get('threads', '?')} threads (bidacl on {m.get('device', '?')}); "
           f"{d.get('hw', '?')} frames, {d.get('frames', '?')} of them; load average {m.get('load_before', '?')} before, "
           f"{m.get('load_after', '?')} after",
           "measured FMA peak {} GFLOP/s; bandwidth (triad) {} GB/s host, {} GB/s OpenCL".format(
               _num(d.get("fma_peak_gflops"), ".0f"), _num(bw.get("host_triad"), ".1f"), _num(bw.get("opencl_triad"), ".1f")),
           f"FLOPs: {d.get('flops_source', 'not counted')}"]
    return out + list(d.get("notes", []))


def _short(what):
    return what.split(" (")[0] if len(what) > 34 else what


def plot(d, path):
    """Left: seconds per frame, the release beside bidacl, per method; right: the roofline."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right, key) = plt.subplots(1, 3, figsize=(20, 8), gridspec_kw=dict(width_ratios=[1.1, 1, 0.42]))
    _bars(left, d)
    _key(key, _roofline(right, d), d.get("fma_peak_gflops"))
    m = d.get("machine", {})
    against = ("bidacl against the authors' release (PyTorch), same frames" if any(r.get("release_s") for r in d["rows"])
               else "bidacl alone (dry run: the release was not run), frames")
    fig.suptitle(f"{against} {d.get('hw', '?')}, "
                 f"{m.get('threads', '?')} threads — {m.get('cpu', '?')}, {m.get('date', '')}", fontsize=13)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _bars(ax, d):
    rows = [r for r in d["rows"] if r.get("release_s") or r.get("bidacl_s")]
    y = list(range(len(rows)))[::-1]
    h = 0.38
    rel = [r.get("release_s") or 0 for r in rows]
    bid = [r.get("bidacl_s") or 0 for r in rows]
    ax.barh([v + h / 2 for v in y], rel, h, color="#9e9e9e", label="release (PyTorch)")
    ax.barh([v - h / 2 for v in y], bid, h, color="#1f77b4", label="bidacl")
    values = [v for v in rel + bid if v > 0]
    log = values and max(values) / min(values) > 30
    if log:
        ax.set_xscale("log")
    top = max(values) if values else 1
    for v, r in zip(y, rows):
        q = ratio(r)
        end = max(r.get("release_s") or 0, r.get("bidacl_s") or 0)
        missing = "no bidacl time" if r.get("release_s") else "no release time"
        text = f"{q:.1f}× faster" if q and q >= 1 else (f"{1 / q:.1f}× slower" if q else missing)
        ax.text(end * (1.08 if log else 1) + (0 if log else 0.01 * top), v, text, va="center", fontsize=10,
                fontweight="bold", color="#1f77b4" if q and q >= 1 else "#c62828")
    ax.set_yticks(y)
    ax.set_yticklabels([f"{r['what']}\n(bidacl: {r['bidacl_by_short']})" if r.get("bidacl_by_short") else r["what"]
                        for r in rows], fontsize=9)
    ax.set_xlim(right=top * (4 if log else 1.3))
    ax.set_xlabel("seconds per frame" + (" (log scale)" if log else "") + " — shorter is faster")
    ax.legend(loc="best")
    ax.grid(axis="x", alpha=0.3, which="both")
    ax.set_title("Seconds per frame (ratio: release / bidacl)")


def _roofline(ax, d):
    peak = d.get("fma_peak_gflops")
    bw = d.get("bandwidth_gbs", {})
    points = [p for p in d.get("roofline", []) if p.get("gflops") and p.get("intensity")]
    xs = [p["intensity"] for p in points] or [1]
    lo, hi = min(xs + [0.1]) / 2, max(xs + [peak / bw["opencl_triad"] if peak and bw.get("opencl_triad") else 10]) * 3
    grid = [lo * (hi / lo) ** (i / 200) for i in range(201)]
    for key, style, name in (("opencl_triad", "-", "OpenCL triad"), ("host_triad", "--", "host triad")):
        if peak and bw.get(key):
            ax.plot(grid, [min(peak, bw[key] * x) for x in grid], style, color="black" if style == "-" else "#777",
                    lw=1.5, label=f"roof: {name} {bw[key]:.1f} GB/s")
    if peak:
        ax.text(hi / 1.1, peak * 1.12, f"measured FMA peak {peak:.0f} GFLOP/s", ha="right", fontsize=9)
    colours = {"conv": "#1f77b4", "memory": "#ff7f0e"}
    for kind, name in (("conv", "convolution (bidacl's plan)"), ("memory", "memory-bound op")):
        sel = [p for p in points if p.get("kind") == kind]
        ax.scatter([p["intensity"] for p in sel], [p["gflops"] for p in sel], s=45, color=colours[kind], label=name,
                   zorder=3)
    # Numbers beside the points, their names in the key panel: the shapes cluster near the roof.
    ordered = sorted(points, key=lambda p: -p["gflops"])
    for i, p in enumerate(ordered, 1):
        ax.annotate(str(i), (p["intensity"], p["gflops"]), textcoords="offset points", xytext=(5, 3), fontsize=8,
                    fontweight="bold")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ys = [p["gflops"] for p in points]
    ax.set_ylim(min(ys + [peak or 1]) / 3, max(ys + [peak or 1]) * 2)
    ax.set_xlabel("arithmetic intensity (FLOP per compulsory byte: inputs, weights, output once)")
    ax.set_ylabel("GFLOP/s (a direct convolution's FLOPs over the time: a Winograd plan can pass the peak)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Roofline of bidacl's top kernels")
    return ordered


def _key(ax, ordered, peak):
    """The roofline's points by number: name, rate and share of the peak."""
    ax.axis("off")
    lines = []
    for i, p in enumerate(ordered, 1):
        lines.append(f"{i:2d}  {p['label']}")
        lines.append(f"    {p['gflops']:.0f} GFLOP/s" + (f", {100 * p['gflops'] / peak:.0f} % of peak" if peak else "") +
                     f", {p['intensity']:.1f} FLOP/B")
    ax.text(0, 1, "\n".join(lines), transform=ax.transAxes, va="top", fontsize=8, family="monospace")
    ax.set_title("Roofline points", loc="left")


def short_source(by):
    """A few words for the bar labels: which bidacl measurement a row is."""
    return "bidacl run" if by.startswith("bidacl run") else by.split(" ")[0]


def report(d, png=None):
    """Prints the header lines and the table; writes the picture if asked. Returns the table."""
    for row in d["rows"]:
        row.setdefault("bidacl_by_short", short_source(row["bidacl_by"]))
    for line in header(d):
        print(line)
    t = table(d)
    print()
    print(t)
    if png:
        try:
            plot(d, png)
            print(f"\npicture: {png}")
        except ImportError:
            print("\nno picture: matplotlib is not installed (Debian's python3-matplotlib)")
    return t

