"""Receptances against independent limits: static, smeared (Winkler), free beam, pinned-pinned.

Both the exact infinite track (:func:`wheelrail.track.receptance`) and the
finite track (:func:`wheelrail.track.finite_receptance`) are checked; each
reference below is derived in this file, by a method different from both.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from wheelrail.analysis import find_resonances
from wheelrail.model import Parameters
from wheelrail.track import finite_receptance, receptance, support_stiffness

STATIC_F_HZ = 1e-3
"""'Static' frequency: inertia terms O((f/73 Hz)²) ~ 1e-10, damping O(ωc/k) ~ 1e-6 (imag.)."""

STATIC_FINITE_RTOL = 1e-6
"""Same 40-bay free-ended track by Green-function superposition: the damping term at
STATIC_F_HZ (ωc_rz/k ≈ 1.5e-6 on the imaginary part, second order on the real part) and the
round-off of the cubic free-beam Green function over 24 m (conditioning ~1e7)."""

STATIC_INFINITE_RTOL = 1e-5
"""Infinite track vs 200 bays by superposition: truncation of the longitudinal coupling
(decay length √(ES d/k_x) ≈ 7 m, e^{-60/7} ~ 2e-4 times a coupling of a few per cent)."""

WINKLER_RTOL_20 = 1e-3
"""Timoshenko rail on supports 20× denser (d = 3 cm, same stiffness and mass per metre)
vs the smeared foundation: discreteness error O((d/ℓ)²) with ℓ the shear length; measured
7.7e-4 at 2 kHz, 2e-5 below 100 Hz."""

WINKLER_ORDER = (3.0, 5.0)
"""Halving d must divide the discreteness error by ≈ 4 (second order)."""

WINKLER_EULER_RTOL = 1e-4
"""Euler rail on dense supports: the discreteness error is far smaller (measured < 1e-5)."""

FREE_BEAM_FACTOR = 10.0
"""Supports scaled by 1e-6: the receptance differs from the free beam by O(s/(mω²)), s the
support stiffness per metre; asserted within 10× that ratio."""

PP_GRID_HZ = 0.5
"""Grid step of the pinned-pinned search."""

PP_TOL_HZ = 0.2 * PP_GRID_HZ
"""Sub-grid refinement of an undamped peak must beat the grid 5× (measured ≤ 0.11 Hz
at a 0.7 Hz step)."""

SIGN_SLACK = 1e-12
"""Round-off allowance on the dissipation sign Im α ≤ 0."""

RECIPROCITY_RTOL = 1e-8
"""Reciprocity of the infinite track: round-off of 6×6 eigen-solves and exponentials."""


def _scaled(p: Parameters, *, n: float = 1.0, support: float = 1.0,
            vertical: float = 1.0) -> Parameters:
    """Supports ``n`` times denser with the same per-metre properties, scaled by ``support``
    (all elements) and ``vertical`` (vertical stiffnesses only)."""
    s = support / n
    pad = p.pad.model_copy(update={
        "k_rz": p.pad.k_rz * s * vertical, "c_rz": p.pad.c_rz * s,
        "k_rx": p.pad.k_rx * s, "c_rx": p.pad.c_rx * s,
        "k_ralpha": p.pad.k_ra * s, "c_ralpha": p.pad.c_ra * s, "half_width": None})
    bal = p.ballast.model_copy(update={
        "k_bz": p.ballast.k_bz * s * vertical, "c_bz": p.ballast.c_bz * s,
        "k_bx": p.ballast.k_bx * s, "c_bx": p.ballast.c_bx * s})
    sl = p.sleeper.model_copy(update={
        "d": p.sleeper.d / n, "M_s": p.sleeper.M_s / n, "J_s": p.sleeper.J_s / n})
    return p.model_copy(update={"pad": pad, "ballast": bal, "sleeper": sl})


# ----------------------------------------------------------------------------- static
def _free_green(x: np.ndarray, p: Parameters) -> np.ndarray:
    """Static (u, w, θ) at x of the free infinite rail per unit (F_u, F_w, F_θ) at 0.

    From N' = −F_u δ, T' = −F_w δ, M' = −T − F_θ δ, EIθ' = M, w' = θ + T/κGS, ES u' = N,
    antisymmetric choice of the jumps; shape (nx, 3, 3)."""
    r = p.rail
    a = np.abs(x)
    G = np.zeros((x.size, 3, 3))
    G[:, 0, 0] = -a / (2 * r.ES)
    G[:, 1, 1] = a**3 / (12 * r.EI) - a / (2 * r.kGS)
    G[:, 2, 1] = x * a / (4 * r.EI)
    G[:, 1, 2] = -x * a / (4 * r.EI)
    G[:, 2, 2] = -a / (2 * r.EI)
    return G


def _static_superposition(p: Parameters, n_bays: int, x_force: float, x_resp: float,
                          model: str = "full") -> float:
    """Static vertical receptance of the rail on n_bays + 1 supports (free ends) by
    superposing free-rail Green functions; the support reactions −K_s(0) q_i and the
    rigid-body motion (u0, a + b x, b) are the unknowns, closed by global equilibrium.
    Reduced models keep the bending DOFs (w, θ) only."""
    dofs = [0, 1, 2] if model == "full" else [1, 2]
    m = len(dofs)
    K = support_stiffness(p, [0.0], model)[0].real[np.ix_(dofs, dofs)]
    d = p.sleeper.d
    xs = d * np.arange(-(n_bays // 2), n_bays - n_bays // 2 + 1, dtype=float)
    ns = xs.size

    def green(x: np.ndarray) -> np.ndarray:
        return _free_green(np.atleast_1d(x), p)[:, dofs][:, :, dofs]

    def rigid(x: float) -> np.ndarray:
        full = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, x], [0.0, 0.0, 1.0]])
        return full[np.ix_(dofs, dofs)]

    e = np.zeros(m)
    e[dofs.index(1)] = 1.0
    A = np.zeros((m * ns + m, m * ns + m))
    rhs = np.zeros(m * ns + m)
    for j in range(ns):
        rows = slice(m * j, m * j + m)
        Gj = green(xs[j] - xs)  # (ns, m, m)
        for i in range(ns):
            A[rows, m * i:m * i + m] = Gj[i] @ K
        A[rows, rows] += np.eye(m)
        A[rows, m * ns:] = -rigid(xs[j])
        rhs[rows] = green(xs[j] - x_force)[0] @ e
        A[m * ns:, rows] = rigid(xs[j]).T @ K
    rhs[m * ns:] = rigid(x_force).T @ e
    sol = np.linalg.solve(A, rhs)
    q, c = sol[:m * ns].reshape(ns, m), sol[m * ns:]
    forces = -(q @ K.T)
    w = sum(green(x_resp - xs[i])[0] @ forces[i] for i in range(ns))
    w = w + green(x_resp - x_force)[0] @ e + rigid(x_resp) @ c
    return float(w[dofs.index(1)])


@pytest.mark.parametrize("model", ["full", "timo_vrot", "timo_v"])
@pytest.mark.parametrize(("xf", "xr"), [(0.0, 0.0), (0.3, 0.3), (0.1, 1.45)])
def test_static_limit_finite(params: Parameters, model: str, xf: float, xr: float) -> None:
    ref = _static_superposition(params, 40, xf, xr, model)
    a = finite_receptance(params, [STATIC_F_HZ], xf, xr, model, n_bays=40)[0]
    assert abs(a.real / ref - 1) <= STATIC_FINITE_RTOL


@pytest.mark.parametrize(("xf", "xr"), [(0.0, 0.0), (0.3, 0.3), (0.1, 1.45)])
def test_static_limit_infinite(params: Parameters, xf: float, xr: float) -> None:
    ref = _static_superposition(params, 200, xf, xr)
    a = receptance(params, [STATIC_F_HZ], xf, xr)[0]
    assert abs(a.real / ref - 1) <= STATIC_INFINITE_RTOL


# ---------------------------------------------------------------------------- Winkler
def _smeared(p: Parameters, f: np.ndarray, s: np.ndarray, euler: bool) -> np.ndarray:
    """Point receptance of an infinite beam on a continuous foundation s(ω) [N/m²].

    Euler: 1/(8EIβ³), β⁴ = (s − mω²)/4EI (principal root). Timoshenko: Fourier transform,
    W = N/D with N = EIk² + κGS − ρIω², D = (κGS k² − mω² + s)N − (κGS k)² = a k⁴ + b k² + c;
    residues at the roots q_j = √r_j with Im q_j > 0: w(0) = i/(2a) Σ_j N(r_j)/((r_j − r_l) q_j).
    """
    r = p.rail
    w2 = (2 * np.pi * f) ** 2
    if euler:
        beta = ((s - r.m * w2) / (4 * r.EI)) ** 0.25
        return 1.0 / (8 * r.EI * beta**3)
    a = r.kGS * r.EI
    b = -r.kGS * r.rhoI * w2 + r.EI * (s - r.m * w2)
    c = (s - r.m * w2) * (r.kGS - r.rhoI * w2)
    disc = np.sqrt(b * b - 4 * a * c + 0j)
    r1, r2 = (-b + disc) / (2 * a), (-b - disc) / (2 * a)

    def up(z: np.ndarray) -> np.ndarray:
        q = np.sqrt(z + 0j)
        return np.where(q.imag < 0, -q, q)

    def N(z: np.ndarray) -> np.ndarray:
        return r.EI * z + r.kGS - r.rhoI * w2

    return 1j / (2 * a) * (N(r1) / ((r1 - r2) * up(r1)) + N(r2) / ((r2 - r1) * up(r2)))


WINKLER_F = np.array([5.0, 20.0, 50.0, 100.0, 200.0, 400.0, 600.0, 1000.0, 2000.0])


def _foundation(p: Parameters, model: str) -> np.ndarray:
    return support_stiffness(p, 2 * np.pi * WINKLER_F, model)[:, 1, 1] / p.sleeper.d


def test_winkler_limit_timoshenko(params: Parameters) -> None:
    errs = []
    for n in (20, 40):
        q = _scaled(params, n=n)
        ref = _smeared(params, WINKLER_F, _foundation(q, "timo_v"), euler=False)
        errs.append(np.abs(receptance(q, WINKLER_F, 0.0, model="timo_v") / ref - 1))
        if n == 20:
            fin = finite_receptance(q, WINKLER_F, 0.0, model="timo_v", n_bays=1600)
            assert np.abs(fin / ref - 1).max() <= WINKLER_RTOL_20
    assert errs[0].max() <= WINKLER_RTOL_20
    ratio = errs[0][WINKLER_F >= 200] / errs[1][WINKLER_F >= 200]
    assert np.all((ratio > WINKLER_ORDER[0]) & (ratio < WINKLER_ORDER[1]))


def test_winkler_limit_euler(params: Parameters) -> None:
    q = _scaled(params, n=20)
    ref = _smeared(params, WINKLER_F, _foundation(q, "euler_v"), euler=True)
    assert np.abs(receptance(q, WINKLER_F, 0.0, model="euler_v") / ref - 1).max() \
        <= WINKLER_EULER_RTOL
    fin = finite_receptance(q, WINKLER_F, 0.0, model="euler_v", n_bays=1600)
    assert np.abs(fin / ref - 1).max() <= WINKLER_EULER_RTOL


# -------------------------------------------------------------------------- free beam
@pytest.mark.parametrize("model", ["full", "timo_v", "euler_v"])
def test_free_beam_limit(params: Parameters, model: str) -> None:
    """Supports → 0: the free infinite beam, i.e. the smeared formula with s → 0 (+i0)."""
    q = _scaled(params, support=1e-6)
    f = WINKLER_F[WINKLER_F >= 50]
    free = _smeared(params, f, np.full(f.size, 1e-300j), euler=model == "euler_v")
    a = receptance(q, f, 0.0, model=model)
    s = np.abs(support_stiffness(q, 2 * np.pi * f, model)[:, 1, 1]) / q.sleeper.d
    tol = FREE_BEAM_FACTOR * s / (params.rail.m * (2 * np.pi * f) ** 2)
    assert np.all(np.abs(a / free - 1) <= tol)


# --------------------------------------------------------------------- pinned-pinned
def _pp_frequency(p: Parameters, euler: bool, n: int = 1) -> float:
    """Simply supported span d, mode n: Euler (nπ/d)²√(EI/m)/2π; Timoshenko: lower root of
    (κGS k² − mω²)(EIk² + κGS − ρIω²) − (κGS k)² = 0 with k = nπ/d."""
    r = p.rail
    k = n * np.pi / p.sleeper.d
    if euler:
        return k**2 * np.sqrt(r.EI / r.m) / (2 * np.pi)
    a = r.m * r.rhoI
    b = -(r.m * (r.EI * k**2 + r.kGS) + r.rhoI * r.kGS * k**2)
    c = r.kGS * r.EI * k**4
    return float(np.sqrt((-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)) / (2 * np.pi))


@pytest.mark.parametrize("model", ["timo_v", "euler_v"])
@pytest.mark.parametrize("method", ["infinite", "finite_pinned"])
def test_pinned_pinned_rigid_supports(params: Parameters, model: str, method: str) -> None:
    f0 = _pp_frequency(params, euler=model == "euler_v")
    q = _scaled(params, vertical=100.0)  # very stiff vertical pads and ballast
    f = np.arange(f0 - 20.3, f0 + 20.0, PP_GRID_HZ)
    d = params.sleeper.d
    a = receptance(q, f, d / 2, model=model) if method == "infinite" \
        else finite_receptance(q, f, d / 2, model=model, n_bays=40, ends="pinned")
    peaks = find_resonances(f, a, band=(f0 - 5, f0 + 5))
    assert len(peaks) == 1
    assert abs(peaks[0].frequency_hz - f0) <= PP_TOL_HZ


def test_timoshenko_pinned_pinned_below_euler(params: Parameters) -> None:
    """Shear and rotary inertia lower the p-p frequency: 1071 Hz vs 1427 Hz (Euler)."""
    assert _pp_frequency(params, euler=False) < 0.8 * _pp_frequency(params, euler=True)


# --------------------------------------------------------- reciprocity and dissipation
@settings(max_examples=12, deadline=None)
@given(x1=st.floats(-1.5, 1.5), x2=st.floats(-1.5, 1.5),
       model=st.sampled_from(["full", "timo_vrot", "timo_v", "euler_v"]))
def test_infinite_reciprocity(params: Parameters, x1: float, x2: float, model: str) -> None:
    f = [30.0, 450.0, 1000.0, 2500.0]
    a12 = receptance(params, f, x1, x2, model)
    a21 = receptance(params, f, x2, x1, model)
    np.testing.assert_allclose(a12, a21, rtol=RECIPROCITY_RTOL,
                               atol=RECIPROCITY_RTOL * np.abs(a12).max())


@pytest.mark.parametrize("model", ["full", "timo_vrot", "timo_v", "euler_v"])
def test_infinite_dissipation_sign(params: Parameters, model: str) -> None:
    f = np.arange(1.0, 3001.0, 5.0)
    for x in (0.0, 0.17, 0.3):
        a = receptance(params, f, x, model=model)
        assert np.all(a.imag <= SIGN_SLACK * np.abs(a))
