#!/usr/bin/env python3
"""The adaptive loop two ways, on the same problems and at equal vertex counts (issue 14, item 4).

  FreeFem's loop: solve, adaptmesh(Th, u, err=E), repeat (adaptmesh_loop.edp); E is tuned until
                  the final mesh has about the vertex count asked.
  ours:           FreeFem solves and saves the mesh and the solution (solve.edp), lct_adapt builds
                  the next mesh with as many vertices as FreeFem's final mesh, FreeFem reads it,
                  repeat.

Both start from the same 20 x 20 mesh and run the same number of iterations. Printed: the L2 and
H1-seminorm errors against the exact solution, the L2 interpolation error of the exact solution,
the vertex count, the metric-space angles of both final meshes under one common metric (the
metric of the exact solution, recovered on a 300 x 300 mesh, evaluated by lct_mesh_2 --evaluate),
and the time of each loop. A table (Markdown) and, with matplotlib, a plot of the L2 error
against the vertex count (PNG).

  python3 run_adapt_loop.py --bin-dir ../../../build/bin [--counts 1000,4000,16000] [--problems 1,2]
          [--iterations 8] [--work /tmp/adapt_loop] [--png adapt_loop.png] [--markdown table.md]
  python3 run_adapt_loop.py --from-json /tmp/adapt_loop/results.json --png adapt_loop.png
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
NAMES = {1: "Poisson, internal front tanh(10(sin 5y - 2x))", 2: "convection-diffusion, boundary layers (eps = 0.01)"}


def run(cmd, cwd, what):
    t0 = time.time()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.exit("%s failed (%s):\n%s" % (what, " ".join(cmd), p.stdout[-3000:]))
    return p.stdout, time.time() - t0


def result(text):
    m = re.findall(r"RESULT (\S+) nv (\d+) nt (\d+) L2 (\S+) H1 (\S+) interpL2 (\S+)", text)
    if not m:
        sys.exit("no RESULT line in:\n" + text[-2000:])
    tag, nv, nt, l2, h1, ei = m[-1]
    return {"nv": int(nv), "nt": int(nt), "L2": float(l2), "H1": float(h1), "interpL2": float(ei)}


def freefem(args, cwd, what):
    return run([args.freefem, "-nw", "-v", "0"] + what, cwd, "FreeFem++ " + what[0])


def adaptmesh_loop(args, pb, target, cwd):
    """FreeFem's loop with err tuned so that the final mesh has about `target` vertices"""
    err = 0.01 * (3000.0 / target)  # the P1 error of adaptmesh falls like 1/N in 2D
    best = None
    for attempt in range(5):
        out, _ = freefem(args, cwd, ["adaptmesh_loop.edp", "-problem", str(pb), "-err", repr(err), "-iterations",
                                     str(args.iterations), "-out", "ff_%d_%d.mesh" % (pb, target)] +
                         (["-anisomax", repr(args.ff_anisomax)] if args.ff_anisomax > 0 else []))
        r = result(out)
        r["seconds"] = float(re.findall(r"SECONDS (\S+)", out)[-1])
        r["err"] = err
        if best is None or abs(r["nv"] - target) < abs(best["nv"] - target):
            best = r
            shutil.copy(os.path.join(cwd, "ff_%d_%d.mesh" % (pb, target)), os.path.join(cwd, "ff_%d_%d_best.mesh" % (pb, target)))
        if abs(r["nv"] / target - 1) < 0.08:
            break
        err *= r["nv"] / target
    return best


def lct_loop(args, pb, vertices, cwd):
    t0 = time.time()
    adapt_seconds = 0.0
    cur = "lct_%d_%d_0.mesh" % (pb, vertices)
    freefem(args, cwd, ["solve.edp", "-problem", str(pb), "-mesh", "init", "-meshout", cur, "-sol", "cur.sol"])
    for it in range(args.iterations):
        nxt = "lct_%d_%d_%d.mesh" % (pb, vertices, it + 1)
        _, s = run([os.path.join(args.bin_dir, "lct_adapt"), "--quiet", "--mesh", cur, "--field", "cur.sol", "--vertices",
                    str(vertices), "-o", nxt] + args.lct_options.split(), cwd, "lct_adapt")
        adapt_seconds += s
        out, _ = freefem(args, cwd, ["solve.edp", "-problem", str(pb), "-mesh", nxt, "-sol", "cur.sol"])
        cur = nxt
    r = result(out)
    r["seconds"] = time.time() - t0
    r["adapt_seconds"] = adapt_seconds
    r["mesh"] = cur
    return r


def reference_metric(args, pb, cwd):
    """the metric of the exact solution on a fine mesh, the yardstick of the metric-space angles"""
    freefem(args, cwd, ["exact.edp", "-problem", str(pb), "-n", "300", "-mesh", "fine_%d.mesh" % pb, "-sol", "fine_%d.sol" % pb])
    run([os.path.join(args.bin_dir, "lct_adapt"), "--quiet", "--mesh", "fine_%d.mesh" % pb, "--field", "fine_%d.sol" % pb,
         "--complexity", "4000", "--metric-only", "--metric-out", "ref_%d.sol" % pb], cwd, "lct_adapt --metric-only")


def angles(args, pb, mesh, cwd):
    rep = "q_%s.json" % os.path.splitext(mesh)[0]
    run([os.path.join(args.bin_dir, "lct_mesh_2"), "--quiet", "--evaluate", mesh, "--metric-sol", "ref_%d.sol" % pb,
         "--metric-mesh", "fine_%d.mesh" % pb, "--report", rep], cwd, "lct_mesh_2 --evaluate")
    with open(os.path.join(cwd, rep)) as f:
        q = json.load(f)
    return q["theta"]["min"], q["theta"]["avg"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin-dir", required=True, help="the directory of lct_adapt and lct_mesh_2")
    ap.add_argument("--freefem", default="FreeFem++")
    ap.add_argument("--counts", default="1000,4000,16000")
    ap.add_argument("--problems", default="1,2")
    ap.add_argument("--iterations", type=int, default=8)
    ap.add_argument("--lct-options", default="", help="more options for lct_adapt (e.g. '--gradation 2')")
    ap.add_argument("--ff-anisomax", type=float, default=0, help="adaptmesh's anisomax (default: its own default)")
    ap.add_argument("--work", default="/tmp/lct_adapt_loop")
    ap.add_argument("--png", default="")
    ap.add_argument("--markdown", default="")
    ap.add_argument("--from-json", default="", help="no run: the table and the plot of a previous run's results.json")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            rows = [tuple(r) for r in json.load(f)]
        report(args, rows)
        return
    if shutil.which(args.freefem) is None:
        sys.exit("%s not found (Debian: apt-get install freefem++)" % args.freefem)
    os.makedirs(args.work, exist_ok=True)
    for f in ("problems.idp", "args.idp", "solve.edp", "adaptmesh_loop.edp", "exact.edp"):
        shutil.copy(os.path.join(HERE, f), args.work)
    rows = []
    for pb in [int(x) for x in args.problems.split(",")]:
        reference_metric(args, pb, args.work)
        for n in [int(x) for x in args.counts.split(",")]:
            ff = adaptmesh_loop(args, pb, n, args.work)
            ff["theta"] = angles(args, pb, "ff_%d_%d_best.mesh" % (pb, n), args.work)
            ours = lct_loop(args, pb, ff["nv"], args.work)
            ours["theta"] = angles(args, pb, ours["mesh"], args.work)
            rows.append((pb, n, ff, ours))
            print("problem %d, target %d: adaptmesh %d v L2 %.3e H1 %.3e, ours %d v L2 %.3e H1 %.3e" %
                  (pb, n, ff["nv"], ff["L2"], ff["H1"], ours["nv"], ours["L2"], ours["H1"]), flush=True)
            with open(os.path.join(args.work, "results.json"), "w") as f:
                json.dump(rows, f, indent=1)
    print("results in", os.path.join(args.work, "results.json"))
    report(args, rows)


def report(args, rows):
    lines = ["| problem | loop | vertices | L2 error | H1 error | interp. L2 | theta min/avg (metric) | time |",
             "|:--|:--|--:|--:|--:|--:|--:|--:|"]
    for pb, n, ff, ours in rows:
        lines.append("| %d | adaptmesh (err %.2g) | %d | %.3e | %.3e | %.3e | %.1f / %.1f | %.1f s |" %
                     (pb, ff["err"], ff["nv"], ff["L2"], ff["H1"], ff["interpL2"], ff["theta"][0], ff["theta"][1], ff["seconds"]))
        lines.append("| %d | lct_adapt | %d | %.3e | %.3e | %.3e | %.1f / %.1f | %.1f s (lct_adapt %.1f s) |" %
                     (pb, ours["nv"], ours["L2"], ours["H1"], ours["interpL2"], ours["theta"][0], ours["theta"][1],
                      ours["seconds"], ours["adapt_seconds"]))
    table = "\n".join(lines)
    print(table)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table + "\n")
    if args.png:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib not found: no plot (Debian: python3-matplotlib, then --from-json with /usr/bin/python3)")
            return
        fig, axes = plt.subplots(1, 2, figsize=(10, 4))
        for ax, pb in zip(axes, sorted(set(r[0] for r in rows))):
            rs = [r for r in rows if r[0] == pb]
            ax.loglog([r[2]["nv"] for r in rs], [r[2]["L2"] for r in rs], "o-", label="FreeFem adaptmesh loop")
            ax.loglog([r[3]["nv"] for r in rs], [r[3]["L2"] for r in rs], "s-", label="lct_adapt loop")
            ax.set_title("problem %d: %s" % (pb, NAMES[pb]), fontsize=8)
            ax.set_xlabel("vertices")
            ax.set_ylabel("L2 error")
            ax.legend(fontsize=8)
            ax.grid(True, which="both", alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print("wrote", args.png)


if __name__ == "__main__":
    main()
