#!/usr/bin/env python3
"""How much the paper examples' figures move under a small change of the input.

The worst triangle of a relaxed mesh (xi min, theta min) is decided by a few elements, and the
alternating loop is chaotic: a change of the metric scale by 0.2 % (or of the order in which the
vertices are visited) gives another mesh with another worst triangle.  One run's xi min is one
draw.  This driver runs lct_mesh_2 on each example at K nearby sizes (the metric scale, or the
vertex target, times 1 + 0.002 j for j = -(K-1)/2 .. (K-1)/2) and prints every run and, per
example, the min / median / max of each figure, so that two trees can be compared by their
spreads rather than by one draw each.

usage: quality_spread.py [--tool build/bin/lct_mesh_2] [--runs K] [--examples ex1,ex2a,ex3,ex4]
                         [--step 0.002] [--markdown] [--tool-args "--valence-flip-tolerance 0.5"]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

# name, box, metric scale or None, vertex target or None (as bench_lct_2 runs them)
EXAMPLES = {
    "ex1": ("-5.5,5.5,-5.5,5.5", 5.9, None),
    "ex2a": ("-5.5,5.5,-5.5,5.5", 2.7, None),
    "ex3": ("-100,100,-100,100", None, 20000),
    "ex4": ("-5.5,5.5,-5.5,5.5", None, 2316),
}
FIGURES = [("vertices", "vertices"), ("xi_min", "xi min"), ("xi_avg", "xi avg"), ("theta_min", "theta min"),
           ("below30", "% < 30"), ("r6", "r6"), ("seconds", "s")]


def run_one(tool, name, factor, tmp, extra):
    box, scale, target = EXAMPLES[name]
    report = os.path.join(tmp, "r.json")
    cmd = [tool, "--metric", name, "--box", box, "--quiet", "--report", report, "-o", os.path.join(tmp, "m.mesh")]
    if scale is not None:
        cmd += ["--metric-scale", "%.9g" % (scale * factor)]
    else:
        cmd += ["--vertices", str(int(round(target * factor)))]
    cmd += extra
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        sys.exit("quality_spread.py: %s failed (%d):\n%s" % (" ".join(cmd), p.returncode, p.stderr))
    with open(report) as f:
        d = json.load(f)
    return {"vertices": d["vertices"], "xi_min": d["xi"]["min"], "xi_avg": d["xi"]["avg"],
            "theta_min": d["theta"]["min"], "below30": d["percent_theta_below_30"], "r6": d["r6"],
            "seconds": d["seconds"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tool", default="build/bin/lct_mesh_2")
    ap.add_argument("--runs", type=int, default=11)
    ap.add_argument("--examples", default="ex1,ex2a,ex3,ex4")
    ap.add_argument("--step", type=float, default=0.002)
    ap.add_argument("--markdown", action="store_true", help="summary as a Markdown table")
    ap.add_argument("--tool-args", default="", help="more options for every run of the tool (one string)")
    a = ap.parse_args()
    if a.runs < 1:
        sys.exit("quality_spread.py: --runs must be at least 1")
    names = a.examples.split(",")
    for n in names:
        if n not in EXAMPLES:
            sys.exit("quality_spread.py: unknown example '%s' (%s)" % (n, " ".join(EXAMPLES)))
    summary = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            rows = []
            for j in range(a.runs):
                factor = 1 + a.step * (j - (a.runs - 1) / 2)
                r = run_one(a.tool, n, factor, tmp, a.tool_args.split())
                rows.append(r)
                print("%-5s x%.4f  " % (n, factor) +
                      "  ".join("%s %s" % (lab, ("%d" % r[k]) if k == "vertices" else ("%.3f" % r[k]))
                                for k, lab in FIGURES), flush=True)
            summary.append((n, rows))
    print()
    if a.markdown:
        print("| example | runs | " + " | ".join(lab + " min / median / max" for k, lab in FIGURES[1:6]) + " |")
        print("|---|---|" + "---|" * 5)
    for n, rows in summary:
        cells = []
        for k, lab in FIGURES[1:6]:
            v = [r[k] for r in rows]
            fmt = "%.1f" if k in ("theta_min",) else "%.2f" if k == "below30" else "%.3f"
            cells.append(" / ".join(fmt % x for x in (min(v), statistics.median(v), max(v))))
        if a.markdown:
            print("| %s | %d | %s |" % (n, len(rows), " | ".join(cells)))
        else:
            print("%-5s %d runs: " % (n, len(rows)) +
                  "; ".join("%s %s" % (lab, c) for (k, lab), c in zip(FIGURES[1:6], cells)))


if __name__ == "__main__":
    main()
