"""A sweep on a real Dask cluster gives the same table as on the local process pool.

Both runs use the real :func:`wheelrail.solve.simulate` on cheap settings
(coarse step, 1 kHz Green-function band, 10 bays): the physics is not under
test here, the identity of the two execution paths is.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from wheelrail.analysis import CSV_COLUMNS, run_sweep, sweep_cases
from wheelrail.io import load_parameters

distributed = pytest.importorskip("distributed")

TINY = {"bays": 10, "step": 5e-3, "fmax": 1000.0}
"""Cheap simulate settings: 120 samples per bay, Green functions up to 1 kHz."""
ROUNDOFF = 1e-12
"""Tolerance between the two executors, as a fraction of the static load Q0: the same
code on the same inputs, but the pool gives each worker one BLAS/numba thread and
the Dask workers their own defaults, which reorders sums. Measured: ≤ 6e-9 N on
Q0 = 1e5 N (6e-14 Q0) — small harmonics are differences of 1e5 N forces."""


def read(out: Path) -> np.ndarray:
    """The table at full precision (from sweep.nc; the CSV text has 10 digits, so a
    round-off difference can flip its last digit)."""
    assert (out / "sweep.csv").read_text().splitlines()[0] == ",".join(CSV_COLUMNS)
    with xr.open_dataset(out / "sweep.nc", engine="h5netcdf") as ds:
        return np.column_stack([ds[c].values for c in CSV_COLUMNS])


@pytest.mark.slow
def test_local_cluster_table_equals_local_pool_table(tmp_path: Path) -> None:
    params = load_parameters()
    cases = sweep_cases([30.0, 60.0], [0.0, 20e-6], 0.08)
    run_sweep(params, cases, out_dir=tmp_path / "pool", workers=2, progress=False,
              simulate_options=TINY)
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        run_sweep(params, cases, out_dir=tmp_path / "dask", executor=client.get_executor(),
                  progress=False, simulate_options=TINY)
        ran_on = client.run(lambda: True)  # the cluster really had its 2 worker processes
    assert len(ran_on) == 2
    pool, dask = read(tmp_path / "pool"), read(tmp_path / "dask")
    assert pool.shape == (4, len(CSV_COLUMNS))
    np.testing.assert_array_equal(pool[:, :3], dask[:, :3])
    np.testing.assert_allclose(dask, pool, rtol=0, atol=ROUNDOFF * params.wheel.Q0)
    # the corrugated cases differ from the smooth ones (a real simulation ran)
    eff = pool[:, CSV_COLUMNS.index("effective_force_n")]
    assert np.all(eff[1::2] > eff[0::2])
