"""Rail finite elements: exact-interpolation Timoshenko beam and linear bar.

The beam element uses the *interdependent interpolation* (IIE) of the
Timoshenko beam: ``w`` cubic and ``θ`` quadratic, both taken from the exact
static solution of the unloaded beam (physics.md §2.2),

    T = κGS (w' - θ) = T0,   M = EI θ' = M0 - T0 x,

so the element never locks and its stiffness matrix is the exact static
stiffness of the span (reducing to the Hermite/Euler element when
``1/κGS = 0``). The consistent mass matrix uses the same shape functions with
translational inertia ``m`` and rotary inertia ``ρI``.

Element d.o.f. order: ``(w1, θ1, w2, θ2)``; ``z`` down, ``θ = w'`` in pure
bending (physics.md §1).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(4)
# 4-point Gauss-Legendre is exact to degree 7: products of the cubic w shapes
# (degree 6) and of the quadratic θ shapes / linear moments are integrated exactly.
_NODE_TOL = 1e-9
"""Relative distance to a node below which a point counts as on the node."""


@dataclass(frozen=True)
class BeamSection:
    """Rail section constants of the beam element.

    Attributes
    ----------
    EI : float
        Bending stiffness [N m²].
    kGS : float
        Shear stiffness κGS [N]; ``inf`` for the Euler-Bernoulli limit.
    m : float
        Translational inertia per length [kg/m].
    rhoI : float
        Rotary inertia per length ρI [kg m] (0 for Euler-Bernoulli).
    """

    EI: float
    kGS: float
    m: float
    rhoI: float

    @property
    def shear_flexibility(self) -> float:
        """``1/κGS`` [1/N] (0 in the Euler-Bernoulli limit)."""
        return 0.0 if np.isinf(self.kGS) else 1.0 / self.kGS


@dataclass(frozen=True)
class BeamElement:
    """Exact-interpolation Timoshenko beam element of length ``L`` [m]."""

    section: BeamSection
    L: float

    @cached_property
    def _coefficients(self) -> NDArray[np.float64]:
        """Map nodal d.o.f. ``(w1, θ1, w2, θ2)`` to ``(w0, θ0, M0, T0)``.

        The static solution is ``θ = θ0 + (M0 x - T0 x²/2)/EI`` and
        ``w = w0 + θ0 x + M0 x²/(2EI) - T0 x³/(6EI) + T0 x/κGS``.
        """
        L, EI, f = self.L, self.section.EI, self.section.shear_flexibility
        a = np.array([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [1.0, L, L**2 / (2 * EI), -(L**3) / (6 * EI) + f * L],
            [0.0, 1.0, L / EI, -(L**2) / (2 * EI)],
        ])
        # column scaling keeps the 4x4 solve well conditioned
        scale = np.array([1.0, 1.0 / L, EI / L**2, EI / L**3])
        return scale[:, None] * np.linalg.inv(a * scale[None, :])

    def shape_w(self, xi: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Shape functions of ``w`` at ``ξ = x/L`` (shape ``(..., 4)``)."""
        x = np.asarray(xi, dtype=float) * self.L
        EI, f = self.section.EI, self.section.shear_flexibility
        basis = np.stack(
            [np.ones_like(x), x, x**2 / (2 * EI), -(x**3) / (6 * EI) + f * x], axis=-1)
        return basis @ self._coefficients

    def shape_theta(self, xi: NDArray[np.float64] | float) -> NDArray[np.float64]:
        """Shape functions of ``θ`` at ``ξ = x/L`` (shape ``(..., 4)``)."""
        x = np.asarray(xi, dtype=float) * self.L
        EI = self.section.EI
        basis = np.stack(
            [np.zeros_like(x), np.ones_like(x), x / EI, -(x**2) / (2 * EI)], axis=-1)
        return basis @ self._coefficients

    @cached_property
    def stiffness(self) -> NDArray[np.float64]:
        """Element stiffness [SI] from the complementary energy ``∫ M²/EI + T²/κGS``."""
        xg = 0.5 * (_GAUSS_X + 1.0) * self.L
        wg = 0.5 * _GAUSS_W * self.L
        c = self._coefficients
        moment = c[2][None, :] - xg[:, None] * c[3][None, :]  # M(x) per nodal d.o.f.
        k = (moment.T * wg) @ moment / self.section.EI
        k += self.section.shear_flexibility * self.L * np.outer(c[3], c[3])
        return 0.5 * (k + k.T)

    @cached_property
    def mass(self) -> NDArray[np.float64]:
        """Consistent mass matrix (``m`` on ``w``, ``ρI`` on ``θ``) [SI]."""
        xi = 0.5 * (_GAUSS_X + 1.0)
        wg = 0.5 * _GAUSS_W * self.L
        nw = self.shape_w(xi)
        nt = self.shape_theta(xi)
        mm = self.section.m * (nw.T * wg) @ nw + self.section.rhoI * (nt.T * wg) @ nt
        return 0.5 * (mm + mm.T)

    def local_compliance(self, xi_a: float, xi_b: float) -> float:
        """Static compliance [m/N] of the element clamped at both nodes.

        Vertical displacement at ``ξ_b`` per unit vertical force at ``ξ_a`` in
        the element whose end nodes are held fixed. Added to the nodal
        (shape-function) response it gives the exact static response inside
        the element (physics.md §12: the in-series local deflection that
        removes the spurious excitation at ``V/L_e``).
        """
        a, b = float(xi_a), float(xi_b)
        if min(a, b) <= _NODE_TOL or max(a, b) >= 1.0 - _NODE_TOL:
            return 0.0  # a point on a clamped node: no local deflection there
        interior = [a] if abs(a - b) <= _NODE_TOL else sorted((a, b))
        cuts = [0.0, *interior, 1.0]
        n_in = len(interior)
        k = np.zeros((2 * n_in, 2 * n_in))
        for s in range(n_in + 1):  # segment s joins interior nodes s-1 and s
            ke = BeamElement(self.section, (cuts[s + 1] - cuts[s]) * self.L).stiffness
            for i_loc in (0, 1):
                for j_loc in (0, 1):
                    ni, nj = s - 1 + i_loc, s - 1 + j_loc
                    if 0 <= ni < n_in and 0 <= nj < n_in:
                        k[2 * ni:2 * ni + 2, 2 * nj:2 * nj + 2] += \
                            ke[2 * i_loc:2 * i_loc + 2, 2 * j_loc:2 * j_loc + 2]
        flex = np.linalg.inv(k)
        ia = 0 if n_in == 1 else 2 * interior.index(a)
        ib = 0 if n_in == 1 else 2 * interior.index(b)
        return float(flex[ib, ia])


def bar_matrices(ES: float, m: float, L: float) -> tuple[NDArray[np.float64],
                                                          NDArray[np.float64]]:
    """Linear bar element (d.o.f. ``u1, u2``): stiffness and consistent mass."""
    k = ES / L * np.array([[1.0, -1.0], [-1.0, 1.0]])
    mm = m * L / 6.0 * np.array([[2.0, 1.0], [1.0, 2.0]])
    return k, mm


def clamped_point_compliance(section: BeamSection, L: float,
                             xi: NDArray[np.float64]) -> NDArray[np.float64]:
    """Vectorised :meth:`BeamElement.local_compliance` for coincident points [m/N].

    Closed form: the loaded point splits the clamped element into segments
    ``a = ξL`` and ``b = (1-ξ)L`` whose exact stiffness matrices (IIE, with
    ``Φ = 12 EI/(κGS l²)``) add up at the loaded node; the compliance is the
    ``w`` entry of the inverse of that 2x2 matrix. Euler limit:
    ``a³b³/(3 EI L³)``.
    """
    xi = np.asarray(xi, dtype=float)
    inside = (xi > _NODE_TOL) & (xi < 1.0 - _NODE_TOL)
    a = np.where(inside, xi, 0.5) * L
    b = L - a
    EI, f = section.EI, section.shear_flexibility

    def node_block(l: NDArray[np.float64], sign: float) -> tuple[NDArray[np.float64], ...]:
        phi = 12.0 * EI * f / l**2
        c = EI / ((1.0 + phi) * l**3)
        return 12.0 * c, sign * 6.0 * l * c, (4.0 + phi) * l**2 * c

    kw_a, kc_a, kt_a = node_block(a, -1.0)  # end node of the left segment
    kw_b, kc_b, kt_b = node_block(b, +1.0)  # start node of the right segment
    kww, kwt, ktt = kw_a + kw_b, kc_a + kc_b, kt_a + kt_b
    return np.where(inside, ktt / (kww * ktt - kwt**2), 0.0)
