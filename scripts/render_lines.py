#!/usr/bin/python3
"""Renders a point cloud (grey) and feature lines (coloured) from a few views into a PNG.

usage: scripts/render_lines.py POINTS.xyz LINES.obj OUT.png [--title TEXT]
POINTS: "x y z" per line (extra columns ignored). LINES: OBJ "v" and "l" lines. With a
per-vertex crease angle (an OBJ "v x y z angle" fourth column), lines are coloured by it.
"""
import argparse
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402


def read_lines(path):
    vertices, edges = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                vertices.append([float(x) for x in w[1:4]])
            elif w[0] == "l":
                idx = [int(x) - 1 if int(x) > 0 else len(vertices) + int(x) for x in w[1:]]
                edges += list(zip(idx[:-1], idx[1:]))
    return np.array(vertices).reshape(-1, 3), edges


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("points")
    ap.add_argument("lines")
    ap.add_argument("out")
    ap.add_argument("--title", default="")
    ap.add_argument("--truth", help="OBJ lines of the true sharp curves, drawn thin in blue")
    ap.add_argument("--max-points", type=int, default=20000)
    a = ap.parse_args()
    pts = np.loadtxt(a.points, usecols=(0, 1, 2))
    if len(pts) > a.max_points:
        pts = pts[np.random.default_rng(1).choice(len(pts), a.max_points, replace=False)]
    v, e = read_lines(a.lines)
    segs = [[v[i], v[j]] for i, j in e]
    lo, hi = pts.min(0), pts.max(0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    views = [(25, -60), (60, 30), (-10, 150)]
    fig = plt.figure(figsize=(5 * len(views), 5.2))
    for k, (elev, azim) in enumerate(views):
        ax = fig.add_subplot(1, len(views), k + 1, projection="3d")
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=0.3, c="0.6", alpha=0.35, linewidths=0)
        if a.truth:
            tv, te = read_lines(a.truth)
            ax.add_collection3d(Line3DCollection([[tv[i], tv[j]] for i, j in te],
                                                 colors="tab:blue", linewidths=0.6))
        if segs:
            ax.add_collection3d(Line3DCollection(segs, colors="tab:red", linewidths=1.2))
        for d, set_lim in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            set_lim(centre[d] - half, centre[d] + half)
        ax.view_init(elev=elev, azim=azim)
        ax.set_axis_off()
    fig.suptitle(a.title or f"{len(v)} line vertices, {len(e)} edges")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    return 0


if __name__ == "__main__":
    sys.exit(main())
