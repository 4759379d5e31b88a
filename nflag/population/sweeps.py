"""Sweeps over random cells and parameters: joblib locally, or a Dask cluster.

One code path: :func:`run` hands a list of independent tasks to :class:`joblib.Parallel`.
Without a scheduler it uses joblib's default process backend (loky) on the local cores;
with ``scheduler="tcp://host:8786"`` (or any address :class:`dask.distributed.Client`
accepts, such as a :class:`~dask.distributed.LocalCluster`'s ``scheduler_address``) it
connects a client and runs the *same* calls through joblib's ``"dask"`` backend.  Every
task is a pure function of its arguments (random cells are seeded per cell, see
:func:`nflag.population.random_cells.draw`), so the results do not depend on where or in which
order they ran, and they come back in the order of the tasks.

``dask.distributed`` is an optional dependency (extra ``dask`` of the package); it is
imported only when a scheduler is given.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from statistics import NormalDist
from typing import Any

import numpy as np
from joblib import Parallel, delayed, parallel_config

from nflag.population.random_cells import OUTCOME_FIELDS, Population, outcome
from nflag.validation import ParameterError, require_integer

__all__ = ["random_cell_sweep", "run", "summarise"]


def run(
    function: Callable[..., Any],
    tasks: Iterable[tuple],
    *,
    n_jobs: int = -1,
    scheduler: str | None = None,
) -> list[Any]:
    """``[function(*task) for task in tasks]``, in parallel.

    Parameters
    ----------
    function : callable
        A module-level function (it is pickled to the workers).
    tasks : iterable of tuples
        Positional arguments of each call.
    n_jobs : int, optional
        Local worker processes (-1, the default: one per core; 1: run in this
        process).  Ignored with a scheduler, where the cluster's workers are used.
    scheduler : str or None, optional
        Address of a Dask scheduler; run on that cluster through joblib's Dask backend.
        ``None`` (default): joblib's local process backend.

    Returns
    -------
    list
        The results, in the order of ``tasks`` wherever they ran.

    Raises
    ------
    ParameterError
        If a scheduler is given but :mod:`dask.distributed` is not installed.
    """
    tasks = list(tasks)
    calls = (delayed(function)(*task) for task in tasks)
    if scheduler is None:
        return list(Parallel(n_jobs=n_jobs)(calls))
    try:
        from dask.distributed import Client
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ParameterError(
            "a Dask scheduler was given but dask.distributed is not installed "
            "(pip install 'nflag[dask]')"
        ) from exc
    with Client(scheduler), parallel_config(backend="dask"):
        return list(Parallel()(calls))


def random_cell_sweep(
    population: Population,
    Ns: Sequence[int],
    n_cells: int,
    *,
    seed: int = 0,
    n_jobs: int = -1,
    scheduler: str | None = None,
) -> dict[str, np.ndarray]:
    r"""Run ``n_cells`` random cells for each ``N`` (:func:`nflag.population.random_cells.outcome`).

    Parameters
    ----------
    population : ~nflag.population.random_cells.Population
        How the cells are drawn.
    Ns : sequence of int
        Numbers of flagella (each :math:`\ge 1`).
    n_cells : int
        Cells per ``N`` (:math:`\ge 1`), indices ``0 .. n_cells - 1``.
    seed : int, optional
        Seed of the sweep (default 0).
    n_jobs, scheduler :
        As in :func:`run`.

    Returns
    -------
    dict of str to numpy.ndarray
        One array per key of :data:`~nflag.population.random_cells.OUTCOME_FIELDS`, of
        length ``len(Ns) * n_cells``, ordered by N and then by cell index.
    """
    n_cells = require_integer("n_cells", n_cells, 1)
    Ns = [require_integer("N", N, 1) for N in Ns]
    tasks = [(population, N, i, seed) for N in Ns for i in range(n_cells)]
    rows = run(outcome, tasks, n_jobs=n_jobs, scheduler=scheduler)
    return {key: np.array([row[key] for row in rows]) for key in OUTCOME_FIELDS}


def summarise(
    results: dict[str, np.ndarray], key: str, *, level: float = 0.95
) -> dict[str, np.ndarray]:
    r"""Mean of ``results[key]`` for each N with a normal-approximation confidence band.

    Parameters
    ----------
    results : dict of str to numpy.ndarray
        A sweep (:func:`random_cell_sweep`), with an ``"N"`` array.
    key : str
        The outcome to summarise (numeric or boolean).
    level : float, optional
        Confidence level, :math:`0 < \text{level} < 1` (default 0.95).

    Returns
    -------
    dict of str to numpy.ndarray
        One entry per distinct N, ascending: ``N``, ``mean``, ``lo``, ``hi`` (the band
        :math:`\bar x \pm z\,s/\sqrt n`, with :math:`z` the two-sided normal quantile of
        ``level``), ``sd`` (sample standard deviation, 0 for a single cell) and
        ``count``.

    Raises
    ------
    ParameterError
        If ``level`` is not in (0, 1).
    """
    if not 0.0 < level < 1.0:
        raise ParameterError(f"level must be in (0, 1), got {level!r}")
    z = NormalDist().inv_cdf(0.5 + level / 2.0)
    Ns = np.unique(results["N"])
    out: dict[str, list[float]] = {k: [] for k in ("N", "mean", "lo", "hi", "sd", "count")}
    for N in Ns:
        x = np.asarray(results[key][results["N"] == N], dtype=float)
        sd = float(x.std(ddof=1)) if x.size > 1 else 0.0
        half = z * sd / math.sqrt(x.size)
        for k, v in (("N", N), ("mean", x.mean()), ("lo", x.mean() - half),
                     ("hi", x.mean() + half), ("sd", sd), ("count", x.size)):
            out[k].append(float(v))
    return {k: np.array(v) for k, v in out.items()}
