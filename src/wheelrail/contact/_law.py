"""Nonlinear Hertz law with contact loss (seed paper eq. 2.3, physics.md §2.5, §7).

Both time-domain solvers (Green's functions and finite elements) reduce each
implicit step to one scalar equation in the contact force ``Q``::

    Q = C_H * <delta0 - b*Q>^(3/2),   <y> = max(y, 0),

where ``delta0`` is the contact compression the step would have with ``Q = 0``
and ``b >= 0`` the compliance through which ``Q`` acts back on the
compression in the same step (wheel and rail). The plain-Python function
below is compiled by numba for the Green's-function kernel and called as is
by the finite-element solver: one implementation for both.
"""

from __future__ import annotations

import math


def hertz_force(compression: float, c_h: float) -> float:
    """Hertz contact force ``C_H <δ>^{3/2}`` [N] for compression δ [m] (0 if δ ≤ 0)."""
    if compression <= 0.0:
        return 0.0
    return c_h * compression * math.sqrt(compression)


def solve_contact_force(delta0: float, b: float, c_h: float) -> float:
    """Solve ``Q = C_H <delta0 - b Q>^{3/2}`` for ``Q >= 0`` [N].

    Parameters
    ----------
    delta0 : float
        Compression [m] the step would have with zero contact force.
    b : float
        Compliance [m/N] of the compression with respect to ``Q`` (>= 0).
    c_h : float
        Hertz constant [N/m^1.5].

    Returns
    -------
    float
        The unique non-negative root; 0 when ``delta0 <= 0`` (contact lost).

    Notes
    -----
    ``f(Q) = Q - C_H (delta0 - bQ)^{3/2}`` is increasing, negative at 0 and
    positive at ``Q_max = min(C_H delta0^{3/2}, delta0/b)``: Newton's method is
    run inside that bracket and falls back to bisection when a step leaves it.
    """
    if delta0 <= 0.0:
        return 0.0
    q_hi = c_h * delta0 * math.sqrt(delta0)
    if b <= 0.0:
        return q_hi
    if delta0 / b < q_hi:
        q_hi = delta0 / b
    q_lo = 0.0
    q = 0.5 * q_hi
    for _ in range(100):
        y = delta0 - b * q
        if y <= 0.0:
            f = q
            df = 1.0
        else:
            sy = math.sqrt(y)
            f = q - c_h * y * sy
            df = 1.0 + 1.5 * c_h * b * sy
        if f > 0.0:
            q_hi = q
        else:
            q_lo = q
        q_new = q - f / df
        if not (q_lo < q_new < q_hi):
            q_new = 0.5 * (q_lo + q_hi)
        if abs(q_new - q) <= 1e-13 * q_hi + 1e-300:
            return q_new
        q = q_new
    return q
