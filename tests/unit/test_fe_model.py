"""Unit tests of the finite-element track assembly (wheelrail.fe.build_track)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as la
import scipy.sparse.linalg as sla

from wheelrail.errors import ParameterError
from wheelrail.fe import build_track
from wheelrail.fe._model import upper_banded
from wheelrail.model import Parameters, TrackModel

ROUND_OFF = 1e-10
"""Relative tolerance for identities that hold up to floating-point round-off."""


@pytest.mark.parametrize("model", list(TrackModel))
def test_matrices_symmetric_definite(params: Parameters, model: TrackModel) -> None:
    tr = build_track(params, model, first_sleeper=-3, n_bays=6, elements_per_bay=4)
    for mat in (tr.K, tr.C, tr.M):
        assert abs(mat - mat.T).max() <= ROUND_OFF * abs(mat).max()
    la.cholesky_banded(upper_banded(tr.K))  # K and M positive definite (raises otherwise)
    la.cholesky_banded(upper_banded(tr.M))
    c = tr.C.toarray()
    # dissipation q̇ᵀ C q̇ >= 0 for every velocity (passivity)
    assert np.linalg.eigvalsh(c).min() >= -ROUND_OFF * np.abs(c).max()


def test_support_damping_matches_physics_strain_vectors(params: Parameters) -> None:
    # the rail has no damping, so C is the support alone: Σ c_e e eᵀ over (u, w, θ, x, z, α)
    tr = build_track(params, "full", first_sleeper=0, n_bays=2, elements_per_bay=2)
    pad, bal, sl, h = params.pad, params.ballast, params.sleeper, params.rail.h
    strain = {  # physics.md §3.1
        "x": (pad.c_rx, [1, 0, -h, -1, 0, -sl.h1]),
        "z": (pad.c_rz, [0, 1, 0, 0, -1, 0]),
        "a": (pad.c_ra, [0, 0, 1, 0, 0, -1]),
        "bx": (bal.c_bx, [0, 0, 0, 1, 0, -sl.h2]),
        "bz": (bal.c_bz, [0, 0, 0, 0, 1, 0]),
    }
    expected = sum(c * np.outer(e, e) for c, e in strain.values())
    node = 2  # the middle sleeper (sleeper 1) sits on rail node 2
    w = int(tr.w_dof(node))
    dofs = [w - 1, w, w + 1] + [tr.sleeper_dof(n, 1) for n in ("x", "z", "alpha")]
    block = tr.C.toarray()[np.ix_(dofs, dofs)]
    assert np.allclose(block, expected, rtol=ROUND_OFF, atol=ROUND_OFF * np.abs(expected).max())


@pytest.mark.parametrize("model", list(TrackModel))
def test_static_equilibrium_ballast_carries_the_load(params: Parameters, model: str) -> None:
    tr = build_track(params, model, first_sleeper=-10, n_bays=20, elements_per_bay=4)
    dofs, vals = tr.vertical_load(0.17)
    f = np.zeros(tr.n_dof)
    f[dofs] = vals
    q = sla.spsolve(tr.K.tocsc(), f)
    z = np.array([q[tr.sleeper_dof("z", i)] for i in range(tr.n_bays + 1)])
    # vertical equilibrium: the ballast springs carry the unit load
    assert params.ballast.k_bz * z.sum() == pytest.approx(1.0, rel=1e-9)
    if model == "full":
        x = np.array([q[tr.sleeper_dof("x", i)] for i in range(tr.n_bays + 1)])
        a = np.array([q[tr.sleeper_dof("alpha", i)] for i in range(tr.n_bays + 1)])
        bx = params.ballast.k_bx * (x - params.sleeper.h2 * a)
        assert abs(bx.sum()) <= 1e-9  # no longitudinal load, no net longitudinal reaction


def test_positions_and_bad_input(params: Parameters) -> None:
    tr = build_track(params, "full", first_sleeper=-2, n_bays=4, elements_per_bay=4)
    assert tr.locate(0.0) == (8, 0.0)  # x = 0 is the node above sleeper 0
    assert tr.x_start == pytest.approx(-1.2)
    with pytest.raises(ParameterError, match="within the model"):
        tr.locate(1.3)
    with pytest.raises(ParameterError, match="elements_per_bay"):
        build_track(params, "full", first_sleeper=0, n_bays=4, elements_per_bay=3)
    with pytest.raises(ParameterError, match="n_bays"):
        build_track(params, "full", first_sleeper=0, n_bays=0, elements_per_bay=4)
