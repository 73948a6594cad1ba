# Shared fixtures of the lct test suite. Run from a build tree:
#   PYTHONPATH=<build>/python LCT_BIN_DIR=<build>/bin /usr/bin/python3 -m pytest -q python/tests
# (ctest -R Python.pytest sets both). Comparisons with the command-line tools are skipped when
# LCT_BIN_DIR is unset or a tool is missing there.
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import lct

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("LCT_DATA_DIR", REPO / "data"))


def tool(name):
    """the path of a command-line tool of the main build, or skip"""
    bin_dir = os.environ.get("LCT_BIN_DIR")
    if not bin_dir:
        pytest.skip("LCT_BIN_DIR is not set: no comparison with the command-line tools")
    path = pathlib.Path(bin_dir) / name
    if not path.is_file():
        pytest.skip(f"{path} is not built")
    return str(path)


def run_tool(name, args, tmp_path):
    """runs a tool with --report into tmp_path, returns the parsed JSON report"""
    report = tmp_path / f"{name}.json"
    cmd = [tool(name)] + [str(a) for a in args] + ["--report", str(report), "--quiet"]
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"{cmd}: {proc.stderr}"
    return json.loads(report.read_text())


def printed(x):
    """a value as the C++ reports print it (std::ostream precision 6)"""
    return float(f"{x:.6g}")


def assert_same_report(py, tool_report, keys):
    for key in keys:
        if isinstance(tool_report[key], dict):
            for s in ("min", "avg", "dev", "max"):
                assert printed(py[key][s]) == pytest.approx(tool_report[key][s], rel=1e-12, abs=1e-300), (key, s)
        else:
            assert printed(py[key]) == pytest.approx(tool_report[key], rel=1e-12, abs=1e-300), key


@pytest.fixture
def square():
    return np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


@pytest.fixture
def example_1_square():
    return np.array([[-5.5, -5.5], [5.5, -5.5], [5.5, 5.5], [-5.5, 5.5]])


def ex1_metric(points, scale=5.9):
    """Example I's metric in numpy: scale det(|H|)^(-1/4) |H| of u = exp((x^2 + y^2) / 10)
    (the C++ Hessian_metric_field with delta = 1e-8, p = 1)"""
    x, y = points[:, 0], points[:, 1]
    u = np.exp((x * x + y * y) / 10)
    H = np.empty((len(points), 2, 2))
    H[:, 0, 0] = (0.2 + x * x / 25) * u
    H[:, 1, 1] = (0.2 + y * y / 25) * u
    H[:, 0, 1] = H[:, 1, 0] = x * y / 25 * u
    w, Q = np.linalg.eigh(H)
    M = np.einsum("nij,nj,nkj->nik", Q, np.abs(w) + 1e-8, Q)
    return scale * np.linalg.det(M)[:, None, None] ** -0.25 * M


class CountingMetric:
    """a callable metric that records how it is called"""

    def __init__(self, f):
        self.f = f
        self.sizes = []

    def __call__(self, points):
        assert isinstance(points, np.ndarray) and points.ndim == 2
        self.sizes.append(len(points))
        return self.f(points)


def grid_mesh_2(n, lo=0.0, hi=1.0):
    """an n x n grid of squares split into triangles"""
    t = np.linspace(lo, hi, n + 1)
    X, Y = np.meshgrid(t, t, indexing="ij")
    P = np.stack([X.ravel(), Y.ravel()], axis=1)
    idx = lambda i, j: i * (n + 1) + j  # noqa: E731
    T = []
    for i in range(n):
        for j in range(n):
            T.append([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)])
            T.append([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)])
    return P, np.array(T)


def read_off(path):
    """vertices and faces of an OFF file (file order, as CGAL reads it)"""
    m = lct.read(path, dimension=3)
    return m.points, m.triangles
