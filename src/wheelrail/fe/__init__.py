"""Direct finite-element time integration of a long finite track (the cross-check solver).

The same track as the Green's-function solver (physics.md §2), meshed with
exact-interpolation Timoshenko beam elements, bar elements, 3-direction pads,
3-d.o.f. semi-sleepers and 2-direction ballast; its receptance
(:func:`fe_receptance`) and the moving-wheel time history with Hertz contact
(:func:`fe_time_history`) come from the same sparse ``K``, ``C``, ``M``.
"""

from wheelrail.fe._frequency import fe_receptance
from wheelrail.fe._model import FETrack, build_track
from wheelrail.fe._time import fe_time_history

__all__ = ["FETrack", "build_track", "fe_receptance", "fe_time_history"]
