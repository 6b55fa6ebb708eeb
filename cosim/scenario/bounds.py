"""A scenario's ``[bounds.CONTROLLER]`` checked against the runs of a batch: which runs break which bound.

``cosim batch`` states the verdict at its end and ``report.md`` lists the broken bounds
(:func:`batch_bound_violations`); the scenario regression suite fails on them.

The metrics are those of a run's summary row (:mod:`cosim.metrics`): ``collisions`` and
``offroad_events`` (counts), ``lat_dev_max_m`` (largest |lateral deviation| [m]) and ``distance_m``
(distance driven [m]). A bound that is not given checks nothing; a NaN value breaks no bound.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from cosim.scenario.schema import Bounds, Scenario

if TYPE_CHECKING:
    import pandas as pd

# (summary column, Bounds field, whether the bound is an upper one)
BOUND_METRICS: tuple[tuple[str, str, bool], ...] = (
    ("collisions", "max_collisions", True),
    ("offroad_events", "max_offroad_events", True),
    ("lat_dev_max_m", "max_lat_dev_m", True),
    ("distance_m", "min_distance_m", False),
)


def bound_violations(bounds: Bounds, run: Mapping[str, Any]) -> list[str]:
    """The bounds one run breaks, each as ``<metric> <value> breaks the bound <bound>``; empty: it keeps them.

    ``run``: the run's summary row (a mapping or a pandas row with the columns of :data:`BOUND_METRICS`).
    """
    out = []
    for metric, field, upper in BOUND_METRICS:
        bound = getattr(bounds, field)
        if bound is None:
            continue
        value = run[metric]
        if (value > bound) if upper else (value < bound):
            out.append(f"{metric} {value:.4g} breaks the bound {bound}")
    return out


def check_bounds(summary: pd.DataFrame, scenario: Scenario) -> list[str]:
    """Every run of a scenario against the bounds its file states for the run's controller.

    ``summary``: the batch summary's rows of this scenario (columns ``controller``, ``seed`` and the
    metrics); runs of controllers the bounds do not name are not checked. One line per broken bound,
    ``<controller> seed <seed>: <metric> <value> breaks the bound <bound>``, controllers in the order of
    the file and seeds ascending; an empty list when every run keeps its bounds.
    """
    problems = []
    for ctrl, b in scenario.bounds.items():
        runs = summary[summary["controller"] == ctrl].sort_values("seed", kind="stable")
        for _, run in runs.iterrows():
            problems += [f"{ctrl} seed {run['seed']}: {v}" for v in bound_violations(b, run)]
    return problems


def batch_bound_violations(summary: pd.DataFrame) -> list[str]:
    """Every run of a batch summary against its scenario's bounds: one line per broken bound,
    ``<scenario>: <controller> seed <seed>: <metric> <value> breaks the bound <bound>``.

    Scenarios are read from the summary's ``scenario_file`` column; a file that no longer loads (or a
    summary without the column) is skipped: the verdict is about the runs, not about files edited since.
    """
    from cosim.scenario.load import load_scenario

    if "scenario_file" not in summary or summary.empty:
        return []
    out: list[str] = []
    for (name, file), rows in summary.groupby(["scenario", "scenario_file"], sort=False):
        try:
            scn = load_scenario(str(file))
        except Exception:  # noqa: BLE001 - see the docstring
            continue
        if scn.bounds:
            out += [f"{name}: {line}" for line in check_bounds(rows, scn)]
    return out
