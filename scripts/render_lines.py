#!/usr/bin/python3
"""Renders a point cloud and its feature lines from several views into one PNG.

    /usr/bin/python3 scripts/render_lines.py CLOUD LINES OUT.png [--title T] [--views N]
        [--max-points M] [--lines2 OTHER.obj]

CLOUD: PLY (ASCII or binary, x y z of any numeric type), OBJ (`v` lines) or text `x y z`.
LINES: OBJ with `v` and `l` lines (one `l` may list many vertices), or a PLY with `vertex`
and `edge` elements. `--lines2` draws a second set (e.g. border lines) in blue.
Needs Debian's python3-matplotlib (a tool for looking at results, not a build dependency).
"""
import argparse
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection  # noqa: E402

PLY_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}


def read_ply(path):
    """Returns {element: structured array or list of rows}; lists are read for ASCII only."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header") + len(b"end_header")
    while data[end:end + 1] in (b"\r", b"\n"):
        end += 1
        if data[end - 1:end] == b"\n":
            break
    header = data[:end].decode("ascii", "replace").splitlines()
    fmt = "ascii"
    elements = []
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append([w[1], int(w[2]), []])
        elif w[0] == "property":
            if w[1] == "list":
                elements[-1][2].append((w[4], ("list", PLY_TYPES[w[2]], PLY_TYPES[w[3]])))
            else:
                elements[-1][2].append((w[2], PLY_TYPES[w[1]]))
    body = data[end:]
    out = {}
    if fmt == "ascii":
        tokens = body.split()
        pos = 0
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = {}
                for pname, ptype in props:
                    if isinstance(ptype, tuple):
                        n = int(tokens[pos]); pos += 1
                        row[pname] = [float(t) for t in tokens[pos:pos + n]]; pos += n
                    else:
                        row[pname] = float(tokens[pos]); pos += 1
                rows.append(row)
            out[name] = rows
        return out
    order = "<" if fmt == "binary_little_endian" else ">"
    pos = 0
    for name, count, props in elements:
        if any(isinstance(t, tuple) for _, t in props):
            break  # a list property (faces): the elements after it are not needed here
        dtype = np.dtype([(p, order + t) for p, t in props])
        arr = np.frombuffer(body, dtype=dtype, count=count, offset=pos)
        pos += count * dtype.itemsize
        out[name] = arr
    return out


def ply_columns(element, names):
    if isinstance(element, list):
        return np.array([[row[n] for n in names] for row in element], dtype=float)
    return np.stack([element[n].astype(float) for n in names], axis=1)


def read_points(path):
    if path.endswith(".ply"):
        return ply_columns(read_ply(path)["vertex"], ["x", "y", "z"])
    pts = []
    with open(path) as f:
        for line in f:
            w = line.replace(",", " ").split()
            if path.endswith(".obj"):
                if w and w[0] == "v":
                    pts.append([float(t) for t in w[1:4]])
            elif len(w) >= 3:
                try:
                    pts.append([float(t) for t in w[:3]])
                except ValueError:
                    pass
    return np.array(pts, dtype=float).reshape(-1, 3)


def read_lines(path):
    """Returns (vertices, segments as an (m, 2) index array)."""
    if path.endswith(".ply"):
        ply = read_ply(path)
        v = ply_columns(ply["vertex"], ["x", "y", "z"])
        e = ply.get("edge")
        if e is None or len(e) == 0:
            return v, np.zeros((0, 2), dtype=int)
        return v, ply_columns(e, ["vertex1", "vertex2"]).astype(int)
    verts, segs = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                verts.append([float(t) for t in w[1:4]])
            elif w[0] == "l":
                # OBJ indices are 1-based; negative ones count back from the last vertex.
                idx = [i - 1 if i > 0 else len(verts) + i
                       for i in (int(t.split("/")[0]) for t in w[1:])]
                segs.extend(zip(idx[:-1], idx[1:]))
    return np.array(verts, dtype=float).reshape(-1, 3), np.array(segs, dtype=int).reshape(-1, 2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cloud")
    ap.add_argument("lines")
    ap.add_argument("out")
    ap.add_argument("--title", default="")
    ap.add_argument("--views", type=int, default=3)
    ap.add_argument("--max-points", type=int, default=60000)
    ap.add_argument("--lines2", "--truth", dest="lines2", default=None,
                    help="a second set of lines (the truth, or border lines), drawn in blue")
    a = ap.parse_args()

    pts = read_points(a.cloud)
    if len(pts) > a.max_points:  # a fixed subsample keeps the picture readable and quick
        pts = pts[np.random.default_rng(1).choice(len(pts), a.max_points, replace=False)]
    lv, ls = read_lines(a.lines)
    sets = [(lv, ls, "red")]
    if a.lines2:
        v2, s2 = read_lines(a.lines2)
        sets.append((v2, s2, "blue"))

    lo, hi = pts.min(axis=0), pts.max(axis=0)
    center, half = (lo + hi) / 2, (hi - lo).max() / 2
    views = [(25, -60), (25, 120), (80, -90), (5, 0)][:max(1, min(4, a.views))]
    fig = plt.figure(figsize=(5 * len(views), 5.2), dpi=110)
    for i, (elev, azim) in enumerate(views):
        ax = fig.add_subplot(1, len(views), i + 1, projection="3d")
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=0.3, c="0.6", alpha=0.35,
                   depthshade=False, linewidths=0)
        for v, s, colour in sets:
            if len(s):
                ax.add_collection3d(Line3DCollection(v[s], colors=colour, linewidths=1.2))
        for set_axis, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), center):
            set_axis(c - half, c + half)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=elev, azim=azim)
        ax.set_axis_off()
    n_edges = sum(len(s) for _, s, _ in sets)
    fig.suptitle(f"{a.title}  ({len(lv)} line vertices, {n_edges} edges)".strip())
    fig.tight_layout()
    fig.savefig(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
