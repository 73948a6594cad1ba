#!/usr/bin/env python3
# Copyright (c) 2026 LCT_mesh_optimization contributors. All rights reserved.
# This file is part of the LCT_mesh_optimization package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's Example I with the Python module: the square [-5.5, 5.5]^2, the Hessian metric of
u = exp((x^2 + y^2) / 10) times 5.9 (``lct_mesh_2 --metric ex1 --metric-scale 5.9``), plotted with
matplotlib, triangles coloured by the area quality chi (the metric area relative to the mean), and
saved as a PNG.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/mesh_example_1.py -o ex1.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import lct  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-o", "--output", default="mesh_example_1.png", help="PNG file (default: %(default)s)")
    parser.add_argument("--metric-scale", type=float, default=5.9, help="metric scale (default: %(default)s)")
    parser.add_argument("--dpi", type=int, default=150)
    args = parser.parse_args()

    square = [[-5.5, -5.5], [5.5, -5.5], [5.5, 5.5], [-5.5, 5.5]]
    result = lct.mesh_2d([square], "ex1", metric_scale=args.metric_scale)
    q = result.report
    print(f"Example I: {q['vertices']} vertices, {q['triangles']} triangles in {result.seconds:.2f} s "
          f"({result.return_code_name})")
    print(f"  xi    min/avg/dev {q['xi']['min']:.6g} / {q['xi']['avg']:.6g} / {q['xi']['dev']:.6g}")
    print(f"  theta min/avg/dev {q['theta']['min']:.6g} / {q['theta']['avg']:.6g} / {q['theta']['dev']:.6g} deg, "
          f"{q['percent_theta_below_30']:.3g}% below 30 deg")
    print(f"  chi   min/avg/dev {q['chi']['min']:.6g} / {q['chi']['avg']:.6g} / {q['chi']['dev']:.6g}")
    print(f"  r6 {q['r6']:.6g}, E_LCT {q['lct_energy']:.6g}, ODT error {q['odt_error']:.6g}")

    chi = q["triangle_chi"]
    fig, ax = plt.subplots(figsize=(8, 7.2))
    polys = PolyCollection(result.points[result.triangles], array=chi, cmap="coolwarm",
                           edgecolors="k", linewidths=0.15)
    polys.set_clim(0.5, 1.5)  # chi = 1: the mean metric area
    ax.add_collection(polys)
    ax.set_xlim(-5.6, 5.6)
    ax.set_ylim(-5.6, 5.6)
    ax.set_aspect("equal")
    ax.set_title(f"Example I (metric scale {args.metric_scale:g}): {q['vertices']} vertices, "
                 f"xi {q['xi']['min']:.3f}/{q['xi']['avg']:.3f}, theta {q['theta']['min']:.1f}/{q['theta']['avg']:.1f} deg",
                 fontsize=10)
    fig.colorbar(polys, ax=ax, label="area quality chi (metric area / mean)", shrink=0.85)
    fig.tight_layout()
    fig.savefig(args.output, dpi=args.dpi)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
