#!/usr/bin/python3
"""What a perfect crease detector would score on the ABC models' sampled meshes.

    /usr/bin/python3 scripts/abc_crease_ceiling.py [--data DIR] [--quality CSV] [--angles 21,30]

The benchmark samples each ABC model's triangle mesh and scores the lines against the
model's `sharp: true` curves. The mesh itself turns by more than the minimum crease angle
at edges the YAML calls smooth (faceted small cylinders, coarse fillets). This takes as
"output" every mesh edge whose dihedral is at least the given angle, exactly where it is,
and scores it as the benchmark does (tau from quality.csv's clean rows; P = share of the
output within tau of a sharp curve, R = share of the sharp curves within tau of the
output). Needs Debian's python3-numpy, python3-scipy and python3-yaml.
"""
import argparse
import csv
import os
import sys

import numpy as np
import yaml
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from abc_line_classes import edge_dihedrals, read_obj, sample_edges  # noqa: E402


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default=os.path.join(here, "..", "..", "shared", "data"))
    ap.add_argument("--quality", default=os.path.join(here, "..", "bench", "results", "quality.csv"))
    ap.add_argument("--angles", default="21,30")
    a = ap.parse_args()
    tau = {r["case"]: float(r["tau"]) for r in csv.DictReader(open(a.quality))
           if r["case"].startswith("abc") and r["noise_percent"] == "0"}
    for model in [49, 58, 2300, 3477, 7681, 8053]:
        base = os.path.join(a.data, "abc_%08d_" % model)
        vertices, _, faces = read_obj(base + "trimesh.obj")
        sharp = set()
        for curve in yaml.safe_load(open(base + "features.yml"))["curves"]:
            if curve["sharp"]:
                vi = curve["vert_indices"]
                sharp |= {(min(p, q), max(p, q)) for p, q in zip(vi, vi[1:])}
        dihedral = edge_dihedrals(vertices, faces)
        t = tau["abc%d" % model]
        truth = sample_edges(vertices, sorted(sharp), t / 10)
        for angle in [float(x) for x in a.angles.split(",")]:
            creases = [e for e, d in dihedral.items() if d is not None and d >= angle]
            output = sample_edges(vertices, creases, t / 10)
            p = (cKDTree(truth).query(output)[0] <= t).mean()
            r = (cKDTree(output).query(truth)[0] <= t).mean()
            print("ABC %-5d mesh edges turning >= %g degrees: P %.3f R %.3f F1 %.3f"
                  % (model, angle, p, r, 2 * p * r / (p + r)))


if __name__ == "__main__":
    main()
