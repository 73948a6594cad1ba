# metrics from a solution: lct.recover_hessians, hessian_metrics, intersect_metrics, bound_metrics,
# grade_metrics, metric_complexity, scale_metrics_to_complexity, transfer_field, transfer_metrics
# (CGAL/LCT/Hessian_recovery.h, CGAL/LCT/Metric_operations.h), in 2D, 3D and on a planar surface
import math

import numpy as np
import pytest

import lct
from conftest import grid_mesh_2


# ---- meshes and fields ----


def jittered_grid_2(n, seed=0, jitter=0.2):
    """an n x n grid of [0, 1]^2 split into triangles, interior vertices moved by up to jitter * h"""
    P, T = grid_mesh_2(n)
    rng = np.random.default_rng(seed)
    interior = np.all((P > 1e-12) & (P < 1 - 1e-12), axis=1)
    P = P.copy()
    P[interior] += rng.uniform(-jitter, jitter, (interior.sum(), 2)) / n
    return P, T


def jittered_kuhn_3(n, seed=0, jitter=0.15):
    """the n^3 cubes of [0, 1]^3, six Kuhn tetrahedra each, interior vertices moved by up to jitter * h"""
    t = np.linspace(0.0, 1.0, n + 1)
    X, Y, Z = np.meshgrid(t, t, t, indexing="ij")
    P = np.stack([X.ravel(), Y.ravel(), Z.ravel()], axis=1)
    vid = lambda c: (c[:, 0] * (n + 1) + c[:, 1]) * (n + 1) + c[:, 2]  # noqa: E731
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    base = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1)
    unit = np.eye(3, dtype=np.int64)
    tets = []
    for perm in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
        c1 = base + unit[perm[0]]
        c2 = c1 + unit[perm[1]]
        tets.append(np.stack([vid(base), vid(c1), vid(c2), vid(c2 + unit[perm[2]])], axis=1))
    T = np.concatenate(tets)
    rng = np.random.default_rng(seed)
    interior = np.all((P > 1e-12) & (P < 1 - 1e-12), axis=1)
    P[interior] += rng.uniform(-jitter, jitter, (interior.sum(), 3)) / n
    return P, T


def quadratic(P, A, g, c=0.3):
    """c + g.x + x^T A x / 2 at the rows of P: its Hessian is A"""
    return c + P @ g + 0.5 * np.einsum("ni,ij,nj->n", P, A, P)


def random_spd(rng, n, d, spread=2.0):
    """n SPD tensors with eigenvalues exp(U(-spread, spread)) and random eigenvectors"""
    Q, _ = np.linalg.qr(rng.normal(size=(n, d, d)))
    w = np.exp(rng.uniform(-spread, spread, (n, d)))
    return np.einsum("nij,nj,nkj->nik", Q, w, Q)


def majorant(H):
    w, Q = np.linalg.eigh(H)
    return np.einsum("nij,nj,nkj->nik", Q, np.abs(w), Q)


def edges_of(S):
    k = S.shape[1]
    e = np.concatenate([S[:, [a, b]] for a in range(k) for b in range(a + 1, k)])
    return np.unique(np.sort(e, axis=1), axis=0)


def max_excess(A, B):
    """the largest generalised eigenvalue of (A, B), B SPD, per pair: <= 1 iff B >= A"""
    L = np.linalg.cholesky(B)
    Li = np.linalg.inv(L)
    return np.linalg.eigvalsh(Li @ A @ np.swapaxes(Li, 1, 2)).max(axis=1)


# ---- Hessian recovery ----


def test_recover_hessians_exact_on_quadratics_2d():
    P, T = jittered_grid_2(10, seed=1)
    A = np.array([[3.0, -1.25], [-1.25, 0.5]])  # indefinite: no sign assumption
    H = lct.recover_hessians(P, T, quadratic(P, A, np.array([0.7, -2.0])))
    assert H.shape == (len(P), 2, 2)
    assert np.max(np.abs(H - A)) <= 1e-10 * np.abs(A).max()


def test_recover_hessians_exact_on_quadratics_3d():
    P, T = jittered_kuhn_3(4, seed=2)
    A = np.array([[2.0, 0.5, -1.0], [0.5, -3.0, 0.25], [-1.0, 0.25, 1.5]])
    H = lct.recover_hessians(P, T, quadratic(P, A, np.array([1.0, 0.0, -0.5])))
    assert H.shape == (len(P), 3, 3)
    assert np.max(np.abs(H - A)) <= 1e-10 * np.abs(A).max()


def planar_surface(n=10, seed=3):
    """a jittered grid on a tilted plane of R^3: (points (n, 3), triangles, plane coordinates, basis (3, 2))"""
    Q2, T = jittered_grid_2(n, seed=seed)
    B, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 2)))  # orthonormal columns
    origin = np.array([0.2, -0.4, 1.0])
    return origin + Q2 @ B.T, T, Q2, B


def test_recover_hessians_tangential_on_a_plane():
    P, T, Q2, B = planar_surface()
    A2 = np.array([[1.5, 0.75], [0.75, -2.0]])
    H = lct.recover_hessians(P, T, quadratic(Q2, A2, np.array([0.3, 0.1])))
    assert H.shape == (len(P), 3, 3)
    expected = B @ A2 @ B.T
    assert np.max(np.abs(H - expected)) <= 1e-10 * np.abs(A2).max()
    normal = np.cross(B[:, 0], B[:, 1])
    assert np.max(np.abs(H @ normal)) <= 1e-10 * np.abs(A2).max()


# ---- intersection, bounds ----


@pytest.mark.parametrize("d", [2, 3])
def test_intersect_metrics(d):
    rng = np.random.default_rng(10 + d)
    M1, M2 = random_spd(rng, 40, d), random_spd(rng, 40, d)
    R = lct.intersect_metrics(M1, M2)
    assert R.shape == (40, d, d)
    assert np.allclose(R, np.swapaxes(R, 1, 2))
    x = rng.normal(size=(200, d))
    q = lambda M: np.einsum("ki,nij,kj->nk", x, M, x)  # noqa: E731
    qr, q1, q2 = q(R), q(M1), q(M2)
    assert np.all(qr >= np.maximum(q1, q2) * (1 - 1e-10))  # the unit ball inside both
    assert np.all(qr <= (q1 + q2) * (1 + 1e-10))  # and no smaller than needed: R <= M1 + M2
    # one contains the other: the larger metric
    Big = M1 + random_spd(rng, 40, d)
    assert np.allclose(lct.intersect_metrics(M1, Big), Big, rtol=1e-9, atol=1e-9 * np.abs(Big).max())
    assert np.allclose(lct.intersect_metrics(Big, M1), Big, rtol=1e-9, atol=1e-9 * np.abs(Big).max())
    # single tensors: (d, d) out; a single one paired with each tensor of the other
    r0 = lct.intersect_metrics(M1[0], M2[0])
    assert r0.shape == (d, d) and np.allclose(r0, R[0], rtol=1e-12)
    assert np.allclose(lct.intersect_metrics(M1, M2[0]), lct.intersect_metrics(M1, np.broadcast_to(M2[0], M1.shape)))


def test_intersect_metrics_orthogonal_anisotropies():
    R = lct.intersect_metrics(np.diag([100.0, 1.0]), np.diag([1.0, 25.0]))
    assert np.allclose(R, np.diag([100.0, 25.0]), rtol=1e-12)


@pytest.mark.parametrize("d", [2, 3])
def test_bound_metrics(d):
    rng = np.random.default_rng(20 + d)
    M = random_spd(rng, 200, d, spread=8.0)  # sizes from e^-4 to e^4
    hmin, hmax, aniso = 0.05, 10.0, 4.0
    h_in = 1 / np.sqrt(np.linalg.eigvalsh(M))
    assert h_in.min() < hmin and h_in.max() > hmax  # the bounds bite
    assert (h_in.max(axis=1) / h_in.min(axis=1)).max() > aniso
    R = lct.bound_metrics(M, hmin=hmin, hmax=hmax, max_anisotropy=aniso)
    h = 1 / np.sqrt(np.linalg.eigvalsh(R))
    assert h.min() >= hmin * (1 - 1e-9) and h.max() <= hmax * (1 + 1e-9)
    assert (h.max(axis=1) / h.min(axis=1)).max() <= aniso * (1 + 1e-9)
    # the eigenvectors are kept: R commutes with M
    assert np.max(np.abs(R @ M - M @ R)) <= 1e-8 * np.abs(R).max() * np.abs(M).max()
    # a metric within the bounds is unchanged; no bound by default
    inside = lct.bound_metrics(M, hmin=h_in.min() / 2, hmax=h_in.max() * 2)
    assert np.allclose(inside, M, rtol=1e-10, atol=1e-10 * np.abs(M).max())
    assert np.allclose(lct.bound_metrics(M), M, rtol=1e-10, atol=1e-10 * np.abs(M).max())


def test_bound_metrics_values():
    R = lct.bound_metrics(np.diag([1e6, 1e-6]), hmin=0.01, hmax=10.0)  # sizes 1e-3 and 1e3
    assert R.shape == (2, 2)
    assert np.allclose(R, np.diag([1e4, 1e-2]), rtol=1e-12)
    R = lct.bound_metrics(np.diag([100.0, 1.0]), max_anisotropy=2.0)  # sizes 0.1 and 1: 1 -> 0.2
    assert np.allclose(R, np.diag([100.0, 25.0]), rtol=1e-12)


# ---- gradation ----


@pytest.mark.parametrize("d", [2, 3])
def test_grade_metrics_refines_and_bounds_growth(d):
    P, S = jittered_grid_2(12, seed=4) if d == 2 else jittered_kuhn_3(4, seed=5)
    rng = np.random.default_rng(30 + d)
    M = random_spd(rng, len(P), d, spread=0.5) * (1 / 0.3**2)  # sizes about 0.3
    M[len(P) // 2] = np.diag(1 / np.array([0.005, 0.05, 0.01][:d]) ** 2)  # a tiny anisotropic size
    M0 = M.copy()
    ratio = 1.5
    E = edges_of(S)
    e = P[E[:, 1]] - P[E[:, 0]]

    def growth(G):
        """the largest excess of the spanned metric over the metric at the other end, both ways"""
        worst = 0.0
        for a, b, v in ((E[:, 0], E[:, 1], e), (E[:, 1], E[:, 0], -e)):
            ell = np.sqrt(np.einsum("ni,nij,nj->n", v, G[a], v))
            eta = 1 + ell * math.log(ratio)
            worst = max(worst, max_excess(G[a] / eta[:, None, None] ** 2, G[b]).max())
        return worst

    assert growth(M) > 2  # the input is not graded
    G, sweeps = lct.grade_metrics(P, S, M, ratio)
    assert np.array_equal(M, M0)  # a new array
    assert G.shape == M.shape and sweeps >= 2
    assert growth(G) <= 1 + 1e-6  # graded
    # it only refines: G - M positive semi-definite
    assert np.min(np.linalg.eigvalsh(G - M) / np.linalg.norm(G, axis=(1, 2))[:, None]) >= -1e-9
    assert np.allclose(G[len(P) // 2], M[len(P) // 2])  # the smallest sizes stay
    # a graded metric is left alone
    G2, sweeps2 = lct.grade_metrics(P, S, G, ratio)
    assert sweeps2 == 1 and np.allclose(G2, G, rtol=1e-12)


# ---- metrics from Hessians, complexity ----


def smooth_field(P):
    x = P[:, 0]
    y = P[:, 1]
    z = P[:, 2] if P.shape[1] == 3 else 0.0
    return np.tanh(4 * (x + 0.5 * y - 0.3 * z - 0.6)) + 0.5 * x * y


@pytest.mark.parametrize("d, N", [(2, 300.0), (3, 150.0)])
def test_hessian_metrics_complexity(d, N):
    P, S = jittered_grid_2(16, seed=6) if d == 2 else jittered_kuhn_3(5, seed=7)
    H = lct.recover_hessians(P, S, smooth_field(P))
    M = lct.hessian_metrics(P, S, H, complexity=N)
    assert M.shape == (len(P), d, d)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    assert lct.metric_complexity(P, S, M) == pytest.approx(N, rel=0.01)  # C++: 0.1%, or it throws
    # the options reach the C++ code, and only those given: a size bound, a gradation
    hmax = 0.08 if d == 2 else 0.25
    Mb = lct.hessian_metrics(P, S, H, complexity=N, hmax=hmax, norm=1)
    assert lct.metric_complexity(P, S, Mb) == pytest.approx(N, rel=0.01)
    assert np.linalg.eigvalsh(Mb).min() >= (1 - 1e-9) / hmax**2
    Mg = lct.hessian_metrics(P, S, H, complexity=N, gradation=1.2)
    assert lct.metric_complexity(P, S, Mg) == pytest.approx(N, rel=0.01)
    assert not np.allclose(Mg, M, rtol=1e-3)
    # scaling the metric to another complexity
    M2 = lct.scale_metrics_to_complexity(P, S, M, 2 * N)
    assert lct.metric_complexity(P, S, M2) == pytest.approx(2 * N, rel=0.01)
    assert np.allclose(M2 / M2[:, :1, :1], M / M[:, :1, :1], rtol=1e-9)  # s M: the shape is kept
    M3 = lct.scale_metrics_to_complexity(P, S, M, N, hmax=hmax, gradation=1.3)
    assert lct.metric_complexity(P, S, M3) == pytest.approx(N, rel=0.01)
    assert np.linalg.eigvalsh(M3).min() >= (1 - 1e-9) / hmax**2


def test_metric_complexity_of_a_constant_metric():
    P, T = jittered_grid_2(8, seed=8)
    M = np.tile(np.diag([400.0, 25.0]), (len(P), 1, 1))
    assert lct.metric_complexity(P, T, M) == pytest.approx(100.0, rel=1e-12)  # area 1 * sqrt(det)
    P3, T3 = jittered_kuhn_3(3, seed=9)
    M3 = np.tile(np.diag([4.0, 9.0, 16.0]), (len(P3), 1, 1))
    assert lct.metric_complexity(P3, T3, M3) == pytest.approx(24.0, rel=1e-12)


@pytest.mark.parametrize("d", [2, 3])
def test_hessian_metrics_error_is_proportional_to_abs_hessian(d):
    P, S = jittered_grid_2(10, seed=11) if d == 2 else jittered_kuhn_3(4, seed=12)
    x, y = P[:, 0], P[:, 1]
    if d == 2:  # a cubic (recovered exactly): H = [[6 + 6x, 2y], [2y, 4 + 2x]]
        u = 3 * x**2 + 2 * y**2 + x**3 + x * y**2
        Hx = np.stack([np.stack([6 + 6 * x, 2 * y], -1), np.stack([2 * y, 4 + 2 * x], -1)], -2)
    else:
        z = P[:, 2]
        u = 3 * x**2 + 2 * y**2 + 2.5 * z**2 + x**3 + x * y * z
        Hx = np.stack([np.stack([6 + 6 * x, z, y], -1), np.stack([z, 4 + 0 * x, x], -1),
                       np.stack([y, x, 5 + 0 * x], -1)], -2)
    H = lct.recover_hessians(P, S, u)
    assert np.allclose(H, Hx, rtol=1e-9, atol=1e-9)
    eps = 1e-3
    M = lct.hessian_metrics(P, S, H, error=eps)
    c = 2 / 9 if d == 2 else 9 / 32
    assert np.allclose(M, c / eps * majorant(H), rtol=1e-8, atol=1e-8 * np.abs(M).max())


def test_surface_hessian_metrics_on_a_plane_match_2d():
    P, T, Q2, B = planar_surface(n=12, seed=13)
    u2 = smooth_field(Q2)
    H3 = lct.recover_hessians(P, T, u2)
    H2 = lct.recover_hessians(Q2, T, u2)
    assert np.allclose(H3, B @ H2 @ B.T, rtol=1e-8, atol=1e-8 * np.abs(H2).max())
    # hmax given: the default (bounding-box diagonal) differs between the plane in R^3 and in R^2
    opts = dict(complexity=250.0, hmax=0.5, max_anisotropy=30.0, gradation=1.5)
    M3 = lct.hessian_metrics(P, T, H3, **opts)
    M2 = lct.hessian_metrics(Q2, T, H2, **opts)
    assert M3.shape == (len(P), 3, 3)
    assert np.allclose(M3, B @ M2 @ B.T, rtol=1e-6, atol=1e-6 * np.abs(M2).max())
    normal = np.cross(B[:, 0], B[:, 1])
    assert np.max(np.abs(M3 @ normal)) <= 1e-9 * np.abs(M3).max()


# ---- transfer ----


@pytest.mark.parametrize("d", [2, 3])
def test_transfer_field_exact_on_linear_fields(d):
    P, S = jittered_grid_2(8, seed=14) if d == 2 else jittered_kuhn_3(3, seed=15)
    g = np.array([1.5, -2.0, 0.75][:d])
    u = 0.25 + P @ g
    Q = np.random.default_rng(40 + d).uniform(0, 1, (100, d))
    r = lct.transfer_field(P, S, u, Q)
    assert r.shape == (100,)
    assert np.allclose(r, 0.25 + Q @ g, rtol=0, atol=1e-12)
    # outside: the value at the closest point of the mesh
    out = np.full((1, d), 0.5)
    out[0, 0] = 1.75
    assert lct.transfer_field(P, S, u, out)[0] == pytest.approx(0.25 + g[0] + 0.5 * g[1:].sum(), abs=1e-12)


@pytest.mark.parametrize("d", [2, 3])
def test_transfer_metrics(d):
    P, S = jittered_grid_2(8, seed=16) if d == 2 else jittered_kuhn_3(3, seed=17)
    rng = np.random.default_rng(50 + d)
    C = random_spd(rng, 1, d)[0]
    Q = rng.uniform(-0.2, 1.2, (60, d))  # some outside
    R = lct.transfer_metrics(P, S, np.tile(C, (len(P), 1, 1)), Q)
    assert R.shape == (60, d, d)
    assert np.allclose(R, C, rtol=1e-10, atol=1e-10 * np.abs(C).max())
    # a varying metric: the vertices' tensors at the vertices, SPD between them
    M = random_spd(rng, len(P), d)
    assert np.allclose(lct.transfer_metrics(P, S, M, P), M, rtol=1e-9, atol=1e-9 * np.abs(M).max())
    assert np.all(np.linalg.eigvalsh(lct.transfer_metrics(P, S, M, Q)) > 0)


# ---- bad input: ValueError (lct.InvalidInputError) naming the problem ----


def _bad_cases():
    P, T = grid_mesh_2(4)
    P3, T3 = jittered_kuhn_3(2)
    u = P[:, 0] ** 2
    H = np.tile(np.eye(2), (len(P), 1, 1))
    nan_u = u.copy()
    nan_u[3] = np.nan
    bad_T = T.copy()
    bad_T[2, 1] = len(P)
    neg_T = T.copy()
    neg_T[0, 0] = -1
    non_spd = H.copy()
    non_spd[2] = np.diag([1.0, -1.0])
    nan_H = H.copy()
    nan_H[1, 0, 1] = np.nan
    return [
        ("shapes", lambda: lct.recover_hessians(P, T3, u),
         r"points of shape \(25, 2\) and simplices of shape \(48, 4\) do not match"),
        ("shapes 3d", lambda: lct.metric_complexity(P3, T3[:, :3], np.tile(np.eye(3), (len(P3), 1, 1))),
         "no triangle-surface form"),
        ("1d points", lambda: lct.recover_hessians(u, T, u), r"points of shape \(25,\)"),
        ("values shape", lambda: lct.recover_hessians(P, T, u[:, None]), r"values: expected an \(n,\) array"),
        ("values count", lambda: lct.recover_hessians(P, T, u[:-1]), "24 values for 25 vertices"),
        ("nan value", lambda: lct.recover_hessians(P, T, nan_u), "the value at vertex 3 is not finite"),
        ("index", lambda: lct.recover_hessians(P, bad_T, u), "simplex 2 has a vertex index out of range"),
        ("negative index", lambda: lct.grade_metrics(P, neg_T, H, 1.5), "grade_metrics: simplex 0 has a vertex index"),
        ("float indices", lambda: lct.recover_hessians(P, T + 0.5, u), "indices must be integers"),
        ("empty", lambda: lct.recover_hessians(P, np.zeros((0, 3), int), u), "empty mesh"),
        ("both", lambda: lct.hessian_metrics(P, T, H, complexity=10, error=0.1),
         r"exactly one of complexity and error \(both given\)"),
        ("neither", lambda: lct.hessian_metrics(P, T, H), r"exactly one of complexity and error \(neither given\)"),
        ("hessians shape", lambda: lct.hessian_metrics(P, T, H[:, :1], complexity=10),
         r"hessians: expected an \(n, 2, 2\) array"),
        ("hessians count", lambda: lct.hessian_metrics(P, T, H[:-2], complexity=10), "23 Hessians for 25 vertices"),
        ("nan hessian", lambda: lct.hessian_metrics(P, T, nan_H, complexity=10),
         "the Hessian of vertex 1 is not finite"),
        ("bounds", lambda: lct.hessian_metrics(P, T, H, complexity=10, hmin=0.5, hmax=0.1),
         "0 <= minimum_size < maximum_size"),
        ("gradation", lambda: lct.hessian_metrics(P, T, H, error=0.1, gradation=1.0),
         "gradation must be greater than 1"),
        ("complexity", lambda: lct.hessian_metrics(P, T, H, complexity=-5), "target_complexity must be positive"),
        ("unreachable", lambda: lct.hessian_metrics(P, T, H, complexity=1e4, hmin=0.1), "cannot be reached"),
        ("surface index", lambda: lct.hessian_metrics(P3[:, :3], np.array([[0, 1, 99]]), np.zeros((len(P3), 3, 3)),
                                                      complexity=10),
         "surface_hessian_metrics: simplex 0 has a vertex index out of range"),
        ("ratio", lambda: lct.grade_metrics(P, T, H, 1.0), "the ratio must be greater than 1"),
        ("non spd", lambda: lct.metric_complexity(P, T, non_spd), "the metric of vertex 2 is not symmetric positive"),
        ("metric count", lambda: lct.grade_metrics(P, T, H[:5], 2.0), "5 metrics for 25 vertices"),
        ("scale non spd", lambda: lct.scale_metrics_to_complexity(P, T, non_spd, 10), "the metric of vertex 2"),
        ("intersect count", lambda: lct.intersect_metrics(H[:3], H[:4]), "3 metrics in M1 and 4 in M2"),
        ("intersect dims", lambda: lct.intersect_metrics(np.eye(2), np.eye(3)), r"M1 has \(2, 2\) tensors and M2 \(3, 3\) ones"),
        ("intersect spd", lambda: lct.intersect_metrics(H, non_spd), r"M2\[2\] is not symmetric positive definite"),
        ("intersect nan", lambda: lct.intersect_metrics(nan_H, H), r"M1\[1\] is not finite"),
        ("bound shape", lambda: lct.bound_metrics(np.ones((4, 4))), r"expected a \(d, d\) tensor"),
        ("bound bounds", lambda: lct.bound_metrics(H, hmin=2.0, hmax=1.0), "0 <= hmin <= hmax"),
        ("bound aniso", lambda: lct.bound_metrics(H, max_anisotropy=0.5), "max_anisotropy must be at least 1"),
        ("transfer target", lambda: lct.transfer_field(P, T, u, np.array([[0.5, 0.5], [np.nan, 0]])),
         "target 1 is not finite"),
        ("transfer targets shape", lambda: lct.transfer_field(P, T, u, np.zeros((3, 3))),
         r"targets: expected an \(n, 2\)"),
        ("transfer nan", lambda: lct.transfer_field(P, T, nan_u, P), "the value at vertex 3 is not finite"),
        ("transfer degenerate", lambda: lct.transfer_field(P, np.vstack([T, [[0, 1, 2]]]), u, P),
         "simplex 32 is degenerate"),
        ("transfer metric", lambda: lct.transfer_metrics(P, T, nan_H, P), "the metric of vertex 1 is not finite"),
        ("transfer index", lambda: lct.transfer_metrics(P, bad_T, H, P), "simplex 2 has a vertex index out of range"),
    ]


@pytest.mark.parametrize("case", _bad_cases(), ids=lambda c: c[0])
def test_bad_input(case):
    _, call, message = case
    with pytest.raises(ValueError, match=message) as e:
        call()
    assert isinstance(e.value, lct.InvalidInputError)


def test_bad_option_types():
    P, T = grid_mesh_2(3)
    H = np.tile(np.eye(2), (len(P), 1, 1))
    with pytest.raises(TypeError, match="complexity must be a number"):
        lct.hessian_metrics(P, T, H, complexity="100")
    with pytest.raises(TypeError, match="norm must be a number"):
        lct.hessian_metrics(P, T, H, complexity=100, norm=None)
    with pytest.raises(TypeError, match="ratio must be a number"):
        lct.grade_metrics(P, T, H, True)
    with pytest.raises(TypeError, match="unexpected keyword"):
        lct.hessian_metrics(P, T, H, complexity=100, hgrad=1.3)


# ---- the README's adaptive step ----


def test_readme_adaptive_step(capsys):
    import pathlib
    import re

    text = (pathlib.Path(__file__).resolve().parents[1] / "README.md").read_text()
    section = text.split("## Metrics from a solution", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    env = {}
    exec(compile(code, "README.md", "exec"), env)
    r, a, M = env["r"], env["a"], env["M"]
    assert lct.metric_complexity(r.points, r.triangles, M) == pytest.approx(1000, rel=0.01)
    assert a.return_code_name != "MESH_OPTIMIZATION_UNKNOWN_ERROR" and 1.5 * len(r.points) < len(a.points) < 2000
    # the new mesh is refined along the front (a tenth of the uniform mesh's vertices are near it)
    near = lambda P: np.abs(P[:, 1] - 0.5 - 0.25 * np.sin(2 * np.pi * P[:, 0])) < 0.05  # noqa: E731
    assert near(r.points).mean() < 0.15 and near(a.points).mean() > 0.2
    assert env["u_new"].shape == (len(a.points),) and env["M_new"].shape == (len(a.points), 2, 2)
    assert "vertices, min xi" in capsys.readouterr().out
