"""Time-domain simulation of the wheel rolling on the rail (Green's-function kernel, driver)."""

from wheelrail.solve._kernel import run_kernel, run_kernel_numpy
from wheelrail.solve._simulate import (
    Simulation,
    critical_speed,
    default_step,
    simulate,
    validate_run,
)

__all__ = [
    "Simulation",
    "critical_speed",
    "default_step",
    "run_kernel",
    "run_kernel_numpy",
    "simulate",
    "validate_run",
]
