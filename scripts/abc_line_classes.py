#!/usr/bin/python3
"""Where our lines on an ABC model lie: on its sharp curves, on its smooth curves, on mesh creases.

    /usr/bin/python3 scripts/abc_line_classes.py ABC_ID LINES.obj TAU [--data DIR]

ABC_ID: the model number (58 for abc_00000058_*); DIR holds its _trimesh.obj and
_features.yml (default ../shared/data). LINES: an OBJ of `v` and `l` lines (a
`featurelines_quality --lines-dir` file); TAU: the scoring distance (the `tau` column of
quality.csv). Our lines, sampled every TAU/10, are sorted into: within TAU of a `sharp: true`
curve (true), else of a `sharp: false` curve (a fillet rim or a seam), else of a mesh edge off
every curve whose dihedral exceeds 15 degrees (a facet crease), else interior; with the
surface types (YAML `surfaces`) nearest to each class, and the recall of the sharp curves.
Then the length of the smooth curves by the mesh's dihedral there: a smooth curve whose mesh
turns by 21 degrees or more is a crease of the sampled surface.
Needs Debian's python3-numpy and python3-yaml.
"""
import argparse
import collections

import numpy as np
import yaml


def read_obj(path):
    vertices, edges, faces = [], [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            vertices.append([float(x) for x in w[1:4]])
        elif w[0] == "l":
            n = len(vertices)
            idx = [int(x) - 1 if int(x) > 0 else n + int(x) for x in w[1:]]
            edges += list(zip(idx, idx[1:]))
        elif w[0] == "f":
            faces.append([int(x.split("/")[0]) - 1 for x in w[1:4]])
    return np.array(vertices), edges, np.array(faces, dtype=int)


def edge_dihedrals(vertices, faces):
    """Each mesh edge (a, b), a < b: the angle in degrees between its two faces' normals,
    None where it has not exactly two faces."""
    normal = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]],
                      vertices[faces[:, 2]] - vertices[faces[:, 0]])
    normal /= np.linalg.norm(normal, axis=1)[:, None] + 1e-300
    faces_of = collections.defaultdict(list)
    for fi, f in enumerate(faces):
        for k in range(3):
            p, q = f[k], f[(k + 1) % 3]
            faces_of[(min(p, q), max(p, q))].append(fi)
    return {e: (np.degrees(np.arccos(np.clip(normal[fs[0]] @ normal[fs[1]], -1, 1)))
                if len(fs) == 2 else None)
            for e, fs in faces_of.items()}


def sample_edges(vertices, edges, step):
    pts = []
    for a, b in edges:
        n = max(1, int(np.ceil(np.linalg.norm(vertices[b] - vertices[a]) / step)))
        t = (np.arange(n) + 0.5) / n
        pts.append(vertices[a] + t[:, None] * (vertices[b] - vertices[a]))
    return np.vstack(pts) if pts else np.zeros((0, 3))


def nearest(queries, points, chunk=2000):
    if len(points) == 0:
        return np.full(len(queries), np.inf), np.zeros(len(queries), int)
    d, idx = np.empty(len(queries)), np.empty(len(queries), int)
    for s in range(0, len(queries), chunk):
        d2 = ((queries[s:s + chunk, None, :] - points[None, :, :]) ** 2).sum(-1)
        idx[s:s + chunk] = d2.argmin(1)
        d[s:s + chunk] = np.sqrt(d2.min(1))
    return d, idx


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("abc_id", type=int)
    ap.add_argument("lines")
    ap.add_argument("tau", type=float)
    ap.add_argument("--data", default="../shared/data")
    a = ap.parse_args()
    base = "%s/abc_%08d_" % (a.data, a.abc_id)
    mv, _, mf = read_obj(base + "trimesh.obj")
    features = yaml.safe_load(open(base + "features.yml"))
    face_type = np.array(["?"] * len(mf), dtype=object)
    for s in features["surfaces"]:
        face_type[np.array(s["face_indices"], dtype=int)] = s["type"]
    on_curve = {}
    for c in features["curves"]:
        vi = c["vert_indices"]
        for p, q in zip(vi, vi[1:]):
            on_curve[(min(p, q), max(p, q))] = c["sharp"]
    sharp, smooth, facet = [], [], []
    smooth_by_dihedral = collections.defaultdict(float)
    for e, dihedral in edge_dihedrals(mv, mf).items():
        if e in on_curve:
            (sharp if on_curve[e] else smooth).append(e)
            if not on_curve[e] and dihedral is not None:
                key = "<10" if dihedral < 10 else "10-21" if dihedral < 21 else \
                      "21-40" if dihedral < 40 else ">=40"
                smooth_by_dihedral[key] += np.linalg.norm(mv[e[0]] - mv[e[1]])
        elif dihedral is not None and dihedral > 15:
            facet.append(e)
    step = a.tau / 10
    lv, le, _ = read_obj(a.lines)
    q = sample_edges(lv, le, step)
    s_sharp = sample_edges(mv, sharp, step)
    d_sharp = nearest(q, s_sharp)[0]
    d_smooth = nearest(q, sample_edges(mv, smooth, step))[0]
    d_facet = nearest(q, sample_edges(mv, facet, step))[0]
    face_idx = nearest(q, mv[mf].mean(1))[1]
    cls = np.where(d_sharp <= a.tau, "true", np.where(d_smooth <= a.tau, "smooth curve",
                   np.where(d_facet <= a.tau, "facet crease", "interior")))
    print("%s: %d samples of our lines" % (a.lines, len(q)))
    for c in ["true", "smooth curve", "facet crease", "interior"]:
        m = cls == c
        types = collections.Counter(face_type[face_idx[m]]).most_common(4)
        print("  %-13s %5.1f%%  nearest surfaces: %s" % (c, 100 * m.mean(), dict(types)))
    print("  recall of the sharp curves %.3f" % (nearest(s_sharp, q)[0] <= a.tau).mean())
    total = sum(smooth_by_dihedral.values())
    if total > 0:
        print("  smooth curves by mesh dihedral (degrees): " + ", ".join(
            "%s %.0f%%" % (k, 100 * v / total) for k, v in sorted(smooth_by_dihedral.items())))


if __name__ == "__main__":
    main()
