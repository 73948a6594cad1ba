# metric forms and their checks (the C++ messages, ValueError naming the point)
import numpy as np
import pytest

import lct
from conftest import ex1_metric


def test_named_metrics_and_domains():
    P = np.random.default_rng(1).uniform(-5.5, 5.5, (50, 2))
    assert np.allclose(lct.evaluate_metric("ex1", P, metric_scale=5.9), ex1_metric(P), rtol=1e-12)
    assert np.allclose(lct.evaluate_metric("uniform", P, metric_scale=3), 3 * np.eye(2))
    lo, hi, ball = lct.metric_domain("ex3", 2)
    assert lo == (-100, -100) and hi == (100, 100) and not ball
    assert lct.metric_domain("fig16", 3)[2]
    assert lct.metric_domain("fig14", 3)[:2] == ((0.1, 0.1, 0.1), (1.1, 1.1, 1.1))
    X = np.random.default_rng(2).uniform(0.1, 1.1, (20, 3))
    T = lct.evaluate_metric("fig14", X)
    h = 0.0025 + 0.2 * (1 - np.exp(-np.abs(X[:, 0] - 0.6)))
    assert np.allclose(T[:, 0, 0], 1 / h**2) and np.allclose(T[:, 1, 1], 25) and np.allclose(T[:, 0, 1], 0)
    with pytest.raises(ValueError, match="unknown metric name 'fig99'"):
        lct.evaluate_metric("fig99", X)
    with pytest.raises(ValueError, match="unknown metric name 'fig14'"):
        lct.evaluate_metric("fig14", P)  # a 3D name for 2D points


@pytest.mark.parametrize("bad, message", [
    (np.array([[1.0, 2.0], [2.0, 1.0]]), "not symmetric positive definite"),
    (np.array([[1.0, 0.5], [0.0, 1.0]]), "not symmetric positive definite"),
    (np.array([[np.nan, 0.0], [0.0, 1.0]]), "not finite"),
])
def test_bad_constant_tensor(square, bad, message):
    with pytest.raises(ValueError, match=message):
        lct.mesh_2d([square], bad)


@pytest.mark.parametrize("kind", ["nan", "indefinite", "shape", "garbage"])
def test_bad_callable(square, kind):
    def f(p):
        T = np.tile(np.eye(2), (len(p), 1, 1))
        if kind == "nan":
            T[len(p) // 2, 0, 0] = np.nan
        elif kind == "indefinite":
            T[:, 1, 1] = -1
        elif kind == "shape":
            return T[:, :1]
        elif kind == "garbage":
            return "no"
        return T

    with pytest.raises(ValueError, match="metric callable") as e:
        lct.mesh_2d([square], f)
    if kind in ("nan", "indefinite"):
        assert "tensor at point (" in str(e.value)  # the point is named
    if kind == "nan":
        assert "not finite" in str(e.value)


def test_bad_background(square):
    P = np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]])
    T = np.array([[0, 1, 2], [1, 3, 2]])
    M = np.tile(np.eye(2), (4, 1, 1))
    Mbad = M.copy()
    Mbad[2] = -np.eye(2)
    with pytest.raises(ValueError, match="tensor of vertex 3 is not symmetric positive definite"):
        lct.mesh_2d([square], (P, T, Mbad))
    with pytest.raises(ValueError, match="3 tensors for 4 vertices"):
        lct.mesh_2d([square], (P, T, M[:3]))
    with pytest.raises(ValueError, match="degenerate"):
        lct.mesh_2d([square], (P, np.array([[0, 1, 1], [1, 3, 2]]), M))
    with pytest.raises(ValueError, match=r"expected an \(n, 2, 2\) array"):
        lct.mesh_2d([square], (P, T, M[:, :1]))
    with pytest.raises(ValueError, match="a constant tensor must be a"):
        lct.mesh_2d([square], np.eye(3))
    with pytest.raises(TypeError):
        lct.mesh_2d([square], object())
    with pytest.raises(ValueError, match="metric_scale"):
        lct.mesh_2d([square], "uniform", metric_scale=0)
    with pytest.raises(ValueError, match="metric_passes"):
        lct.mesh_2d([square], lambda p: np.tile(np.eye(2), (len(p), 1, 1)), metric_passes=0)
