"""Assembly of the finite-element model of a long finite track (physics.md §2, §12).

The rail is meshed with ``elements_per_bay`` exact-interpolation Timoshenko
beam elements per sleeper bay (plus linear bar elements for ``u`` in the full
model), so there is a node above every sleeper and -- ``elements_per_bay``
being even -- one at mid-span. At each sleeper the pad, the semi-sleeper and
the ballast are assembled from the strain vectors of physics.md §3.1:

* pad, longitudinal ``Δx = (u - hθ) - (x_i + h1 α_i)`` (acts at the rail foot),
* pad, vertical ``Δz = w - z_i``, pad, rotation ``Δα = θ - α_i``,
* ballast ``Δbx = x_i - h2 α_i``, ``Δbz = z_i``,

each a Kelvin-Voigt element contributing ``k e eᵀ`` to ``K`` and ``c e eᵀ``
to ``C``; the semi-sleeper has the masses ``(M_s, M_s, J_s)``.

Reduced models (:class:`wheelrail.model.TrackModel`): ``timo_vrot`` keeps
the pad vertical and rotational elements and the ballast vertical element
(sleeper d.o.f. ``z_i, α_i``; the sleeper rotation is restrained only by the
pad); ``timo_v`` and ``euler_v`` keep only the vertical chain (sleeper
``z_i``), ``euler_v`` with ``1/κGS = 0`` and ``ρI = 0``.

The rail has no damping (damping only in pads and ballast) and free ends.
No absorbing end zones are used: the full model's own support damping
attenuates the waves so that with 40 bays between the load and each end the
point receptance differs from that of a 400-bay model by < 0.2 % even in the
pinned-pinned band (graded Rayleigh damping in the end bays was tried and
*added* reflection at equal model length). The lengthening check is
tests/validation/test_fe_receptance.py.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from wheelrail.errors import ParameterError
from wheelrail.fe._element import BeamElement, BeamSection, bar_matrices
from wheelrail.model import Parameters, TrackModel

_RAIL_DOFS: dict[TrackModel, tuple[str, ...]] = {
    TrackModel.FULL: ("u", "w", "theta"),
    TrackModel.TIMO_VROT: ("w", "theta"),
    TrackModel.TIMO_V: ("w", "theta"),
    TrackModel.EULER_V: ("w", "theta"),
}
_SLEEPER_DOFS: dict[TrackModel, tuple[str, ...]] = {
    TrackModel.FULL: ("x", "z", "alpha"),
    TrackModel.TIMO_VROT: ("z", "alpha"),
    TrackModel.TIMO_V: ("z",),
    TrackModel.EULER_V: ("z",),
}


def _support_elements(params: Parameters, model: TrackModel
                      ) -> list[tuple[float, float, dict[str, float]]]:
    """Kelvin-Voigt elements at one support: ``(k, c, strain vector)`` (physics.md §3.1).

    Strain-vector keys are rail d.o.f. (``u``, ``w``, ``theta`` at the sleeper
    node) and sleeper d.o.f. (``x``, ``z``, ``alpha``).
    """
    pad, bal, sl, h = params.pad, params.ballast, params.sleeper, params.rail.h
    pad_z = (pad.k_rz, pad.c_rz, {"w": 1.0, "z": -1.0})
    bal_z = (bal.k_bz, bal.c_bz, {"z": 1.0})
    pad_a = (pad.k_ra, pad.c_ra, {"theta": 1.0, "alpha": -1.0})
    if model is TrackModel.FULL:
        pad_x = (pad.k_rx, pad.c_rx, {"u": 1.0, "theta": -h, "x": -1.0, "alpha": -sl.h1})
        bal_x = (bal.k_bx, bal.c_bx, {"x": 1.0, "alpha": -sl.h2})
        return [pad_x, pad_z, pad_a, bal_x, bal_z]
    if model is TrackModel.TIMO_VROT:
        return [pad_z, pad_a, bal_z]
    return [pad_z, bal_z]


def beam_section(params: Parameters, model: TrackModel) -> BeamSection:
    """Beam-element section of the rail for ``model`` (Euler limit for ``euler_v``)."""
    r = params.rail
    if model is TrackModel.EULER_V:
        return BeamSection(EI=r.EI, kGS=np.inf, m=r.m, rhoI=0.0)
    return BeamSection(EI=r.EI, kGS=r.kGS, m=r.m, rhoI=r.rhoI)


@dataclass(frozen=True)
class FETrack:
    """Assembled finite-element track (sparse ``K``, ``C``, ``M``, SI units).

    Sleepers ``first_sleeper ... first_sleeper + n_bays`` sit at ``x = i d``;
    the rail runs from the first to the last sleeper with free ends.
    """

    model: TrackModel
    d: float
    first_sleeper: int
    n_bays: int
    elements_per_bay: int
    element: BeamElement
    K: sp.csc_matrix
    C: sp.csc_matrix
    M: sp.csc_matrix
    node_dof_start: NDArray[np.int64]
    rail_dofs_per_node: int
    w_offset: int
    sleeper_dofs: tuple[str, ...]

    @property
    def n_dof(self) -> int:
        """Total number of d.o.f."""
        return int(self.K.shape[0])

    @property
    def element_length(self) -> float:
        """Beam element length ``L_e = d / elements_per_bay`` [m]."""
        return self.d / self.elements_per_bay

    @property
    def x_start(self) -> float:
        """Abscissa of the first rail node (a sleeper) [m]."""
        return self.first_sleeper * self.d

    @property
    def x_end(self) -> float:
        """Abscissa of the last rail node (a sleeper) [m]."""
        return (self.first_sleeper + self.n_bays) * self.d

    def w_dof(self, node: NDArray[np.int64] | int) -> NDArray[np.int64]:
        """Global index of the vertical d.o.f. ``w`` of rail node(s) ``node`` (``θ`` follows)."""
        return self.node_dof_start[node] + self.w_offset

    def sleeper_dof(self, name: str, sleeper: int) -> int:
        """Global index of d.o.f. ``name`` of the ``sleeper``-th sleeper of the model.

        Sleeper d.o.f. follow the rail d.o.f. of the node above them, which
        keeps the matrices banded (half-bandwidth ~ 2 nodes' d.o.f.).
        """
        start = int(self.node_dof_start[sleeper * self.elements_per_bay])
        return start + self.rail_dofs_per_node + self.sleeper_dofs.index(name)

    def locate(self, x: float) -> tuple[int, float]:
        """Element index and local coordinate ``ξ ∈ [0, 1]`` of abscissa ``x`` [m]."""
        s = (x - self.x_start) / self.element_length
        n_el = self.n_bays * self.elements_per_bay
        if not -1e-9 <= s <= n_el + 1e-9:
            raise ParameterError(
                f"position x must be within the model [{self.x_start:g}, {self.x_end:g}] m, "
                f"got {x:g}")
        e = min(max(int(np.floor(s)), 0), n_el - 1)
        return e, min(max(s - e, 0.0), 1.0)

    def vertical_load(self, x: float) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """Consistent nodal load of a unit vertical force at ``x`` [m].

        Returns the 4 global d.o.f. ``(w1, θ1, w2, θ2)`` of the loaded element
        and the ``w`` shape-function values there; the same vector
        interpolates ``w(x)`` from the nodal solution.
        """
        e, xi = self.locate(x)
        wd = self.w_dof(np.array([e, e + 1]))
        dofs = np.array([wd[0], wd[0] + 1, wd[1], wd[1] + 1])
        return dofs, self.element.shape_w(xi)

    def local_compliance(self, x_force: float, x_response: float) -> float:
        """In-element static compliance [m/N] between two abscissae (0 if in different elements).

        See :meth:`BeamElement.local_compliance` (physics.md §12).
        """
        ef, xif = self.locate(x_force)
        er, xir = self.locate(x_response)
        if ef != er:
            return 0.0
        return self.element.local_compliance(xif, xir)


def build_track(params: Parameters, model: TrackModel | str, *, first_sleeper: int,
                n_bays: int, elements_per_bay: int) -> FETrack:
    """Assemble ``K``, ``C``, ``M`` of a finite track (physics.md §2, §3.1, §12).

    Parameters
    ----------
    params : Parameters
        Track parameters.
    model : TrackModel or str
        ``full``, ``timo_vrot``, ``timo_v`` or ``euler_v`` (physics.md §3.5).
    first_sleeper : int
        Index ``i`` of the first sleeper (at ``x = i d``).
    n_bays : int
        Number of sleeper bays (``n_bays + 1`` sleepers).
    elements_per_bay : int
        Beam elements per bay; even, so that mid-span is a node.

    Returns
    -------
    FETrack
    """
    model = TrackModel(model)
    if elements_per_bay < 2 or elements_per_bay % 2:
        raise ParameterError(
            f"elements_per_bay must be an even integer >= 2, got {elements_per_bay}")
    if n_bays < 1:
        raise ParameterError(f"n_bays must be >= 1, got {n_bays}")
    d = params.sleeper.d
    le = d / elements_per_bay
    element = BeamElement(beam_section(params, model), le)
    rail_names = _RAIL_DOFS[model]
    nr = len(rail_names)
    w_off = rail_names.index("w")
    n_el = n_bays * elements_per_bay
    n_nodes = n_el + 1
    sl_names = _SLEEPER_DOFS[model]
    ns = len(sl_names)
    n_dof = n_nodes * nr + (n_bays + 1) * ns
    # node-major numbering, a sleeper's d.o.f. right after those of its rail node
    nodes = np.arange(n_nodes)
    n_sleepers_before = -(-nodes // elements_per_bay)  # ceil(j / elements_per_bay)
    node_start = nodes * nr + n_sleepers_before * ns
    sleeper_node = np.arange(n_bays + 1) * elements_per_bay
    sleeper_base = node_start[sleeper_node] + nr

    # --- rail elements (all identical)
    ke_b, me_b = element.stiffness, element.mass
    left, right = node_start[:-1] + w_off, node_start[1:] + w_off
    beam_dofs = np.stack([left, left + 1, right, right + 1], axis=1)  # (n_el, 4)
    blocks: list[tuple[NDArray[np.int64], NDArray[np.float64], NDArray[np.float64]]] = [
        (beam_dofs, ke_b, me_b)]
    if model is TrackModel.FULL:
        ke_u, me_u = bar_matrices(params.rail.ES, params.rail.m, le)
        iu = rail_names.index("u")
        blocks.append((np.stack([node_start[:-1] + iu, node_start[1:] + iu], axis=1),
                       ke_u, me_u))

    rows: dict[str, list[NDArray[np.int64]]] = {"K": [], "C": [], "M": []}
    cols: dict[str, list[NDArray[np.int64]]] = {"K": [], "C": [], "M": []}
    vals: dict[str, list[NDArray[np.float64]]] = {"K": [], "C": [], "M": []}

    def add(name: str, dofs: NDArray[np.int64], local: NDArray[np.float64]) -> None:
        n = dofs.shape[1]
        rows[name].append(np.repeat(dofs, n, axis=1).ravel())
        cols[name].append(np.tile(dofs, (1, n)).ravel())
        vals[name].append(np.tile(local.ravel(), dofs.shape[0]))

    for dofs, ke, me in blocks:
        add("K", dofs, ke)
        add("M", dofs, me)

    # --- supports
    sl = params.sleeper
    inertia = {"x": sl.M_s, "z": sl.M_s, "alpha": sl.J_s}
    for k_el, c_el, strain in _support_elements(params, model):
        names = list(strain)
        coef = np.array([strain[n] for n in names])
        dofs = np.stack([
            node_start[sleeper_node] + rail_names.index(n) if n in rail_names
            else sleeper_base + sl_names.index(n) for n in names], axis=1)
        outer = np.outer(coef, coef)
        add("K", dofs, k_el * outer)
        add("C", dofs, c_el * outer)
    for j, n in enumerate(sl_names):
        dofs = (sleeper_base + j)[:, None]
        add("M", dofs, np.array([[inertia[n]]]))

    def assemble(name: str) -> sp.csc_matrix:
        if not rows[name]:
            return sp.csc_matrix((n_dof, n_dof))
        mat = sp.coo_matrix((np.concatenate(vals[name]),
                             (np.concatenate(rows[name]), np.concatenate(cols[name]))),
                            shape=(n_dof, n_dof))
        return sp.csc_matrix(mat)

    return FETrack(model=model, d=d, first_sleeper=first_sleeper, n_bays=n_bays,
                   elements_per_bay=elements_per_bay,
                   element=element, K=assemble("K"), C=assemble("C"), M=assemble("M"),
                   node_dof_start=node_start, rail_dofs_per_node=nr, w_offset=w_off,
                   sleeper_dofs=sl_names)


def upper_banded(matrix: sp.spmatrix) -> NDArray[np.float64]:
    """Symmetric sparse matrix in LAPACK upper band storage (``scipy.linalg.cholesky_banded``).

    ``ab[u + i - j, j] = A[i, j]`` for ``i <= j``, ``u`` the upper bandwidth.
    """
    coo = sp.triu(matrix, format="coo")
    u = int((coo.col - coo.row).max()) if coo.nnz else 0
    ab = np.zeros((u + 1, matrix.shape[0]), dtype=coo.dtype)
    np.add.at(ab, (u + coo.row - coo.col, coo.col), coo.data)
    return ab
