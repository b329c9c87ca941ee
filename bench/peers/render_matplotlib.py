#!/usr/bin/python3
"""Peer for dvp_bench_render: draw one step of a run.json in the same figure style with
matplotlib (Agg, Debian's python3-matplotlib) and time it.

    render_matplotlib.py RUN.json --step N --view x0,x1,y0,y1 [--size 1600x600]
                         [--repeat N] [--png OUT.png]

Timed per repetition: building the figure (road, boxes, planned circles, desired
crosses, labels, ticks, legend) and rendering it into an RGBA buffer, as
dvp_bench_render times compose + draw into an Image. Reading the JSON and Python start-up
are not timed. Prints one tab-separated line:  tool  what  median_ms  min_ms  repeats
"""
import argparse
import json
import math
import statistics
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
import matplotlib.transforms as mtransforms  # noqa: E402

OKABE_ITO = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"]


def draw(run, step, view, width_px, height_px):
    dpi = 100
    fig = Figure(figsize=(width_px / dpi, height_px / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes([0.03, 0.06, 0.955, 0.89])
    ax.set_aspect("equal", adjustable="datalim")
    road = run["road"]
    lanes, lane_w = road["lanes"], road["lane_width_m"]
    x0, x1, y0, y1 = view
    ax.axhspan(0.0, lanes * lane_w, color="#ececec", zorder=0)
    for k in range(1, lanes):
        ax.plot([x0 - 10, x1 + 10], [k * lane_w] * 2, color="#787878", lw=1.3, dashes=(3, 3), zorder=1)
    for y in (0.0, lanes * lane_w):
        ax.axhline(y, color="#1e1e1e", lw=2.0, zorder=1)
    rec = run["steps"][step]
    stationary = {}
    for s in run["steps"]:
        for v in s["vehicles"]:
            if v["kind"] == "hdv":
                stationary[v["id"]] = stationary.get(v["id"], True) and abs(v.get("speed", 0.0)) <= 0.01
    mev = 0
    for v in rec["vehicles"]:
        L, W, h = v["length_m"], v["width_m"], v["heading"]
        if v["kind"] == "mev":
            c = OKABE_ITO[mev % len(OKABE_ITO)]
            mev += 1
            face, edge = matplotlib.colors.to_rgba(c, 0.3), c
        elif stationary.get(v["id"], False):
            c, face, edge = "#4d4d4d", "#4d4d4d", "black"
        else:
            c, face, edge = "#555555", "#bebebe", "#555555"
        rect = Rectangle((-L / 2, -W / 2), L, W, facecolor=face, edgecolor=edge, lw=2.0, zorder=2)
        rect.set_transform(mtransforms.Affine2D().rotate(h).translate(v["x"], v["y"]) + ax.transData)
        ax.add_patch(rect)
        if v.get("collided"):
            mark = Rectangle((-L / 2 - 0.4, -W / 2 - 0.4), L + 0.8, W + 0.8, fill=False, edgecolor="black",
                             lw=3.0, ls="--", zorder=3)
            mark.set_transform(mtransforms.Affine2D().rotate(h).translate(v["x"], v["y"]) + ax.transData)
            ax.add_patch(mark)
        for key, marker in (("desired", "x"), ("planned", "o")):
            t = v.get(key)
            if t:
                pts = t["points"]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], ls="none", marker=marker, ms=8,
                        mfc="none", mec=c, mew=1.5, zorder=4)
        ax.text(v["x"], v["y"], v["id"], ha="center", va="center", fontsize=10,
                color="white" if c == "#4d4d4d" else "black", zorder=5)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("{}   step {}   t = {:.2f} s".format(run["scenario"].get("title", ""), rec["step"], rec["t_s"]),
                 loc="left", fontsize=11)
    ax.plot([], [], "o", mfc="none", mec="#282828", label="planned")
    ax.plot([], [], "x", mec="#282828", label="desired")
    ax.legend(loc="upper right", ncol=2, fontsize=9, frameon=False)
    canvas.draw()
    return canvas.buffer_rgba()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--step", type=int, required=True)
    ap.add_argument("--view", required=True)
    ap.add_argument("--size", default="1600x600")
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--png")
    a = ap.parse_args()
    with open(a.run) as f:
        run = json.load(f)
    view = [float(v) for v in a.view.split(",")]
    w, h = (int(v) for v in a.size.split("x"))
    buf = draw(run, a.step, view, w, h)  # warm-up (font cache, imports)
    if a.png:
        matplotlib.image.imsave(a.png, buf)
    ms = []
    for _ in range(a.repeat):
        t0 = time.perf_counter()
        draw(run, a.step, view, w, h)
        ms.append((time.perf_counter() - t0) * 1000.0)
    print("matplotlib-{}\tcompose+draw\t{:.3f}\t{:.3f}\t{}".format(matplotlib.__version__, statistics.median(ms),
                                                                  min(ms), a.repeat))


if __name__ == "__main__":
    main()
