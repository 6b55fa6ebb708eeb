"""Episode metrics, defined once: the registry the summary, the aggregates and the report all read.

A :class:`Metric` says how one run gives its value (``of_trace``: from the per-step trace, a summary column
of that name; or ``per_run``: from a run's summary row, e.g. collisions per km) and in which table of the
report it appears (``report``: ``"safety"``, ``"tracking"`` or None). :func:`register_metric` adds one:

* :func:`summarize` writes every metric with ``of_trace`` as a summary column;
* :func:`cosim.results.aggregate` averages every metric with ``aggregate=True`` over seeds
  (``<name>_mean``, ``<name>_ci95``);
* :func:`analysis.report.write_report` shows every aggregated metric with a ``report`` table.

A batch's workers compute the summaries: register a metric in a module they import (the module of your
controller, or an entry point of the group ``cosim.metrics`` whose target registers it on import).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from importlib.metadata import entry_points

import numpy as np
import pandas as pd

ENTRY_POINT_GROUP = "cosim.metrics"
NO_TTC = 1e8  # the trace stores 1e9 where no vehicle closes in; min_ttc_s at or above this means "none"


@dataclass(frozen=True)
class Metric:
    """One metric: its name, unit, how a run gives it, whether it is averaged over seeds and where it is shown.

    ``of_trace(trace) -> float``: the run's value from its trace (an empty trace gives ``empty``); a summary
    column. ``per_run(summary) -> Series``: the per-run value aggregated over seeds, from summary rows
    (default: the summary column ``name``). ``report``: the report table it appears in.
    """

    name: str
    description: str
    of_trace: Callable[[pd.DataFrame], float] | None = None
    per_run: Callable[[pd.DataFrame], pd.Series] | None = None
    aggregate: bool = True
    report: str | None = None
    empty: float = float("nan")

    def summary_value(self, trace: pd.DataFrame) -> float:
        assert self.of_trace is not None
        return self.of_trace(trace) if len(trace) else self.empty

    def run_values(self, summary: pd.DataFrame) -> pd.Series:
        if self.per_run is not None:
            return self.per_run(summary)
        return pd.to_numeric(summary[self.name], errors="coerce") if self.name in summary else \
            pd.Series(np.nan, index=summary.index)


_METRICS: dict[str, Metric] = {}


def register_metric(metric: Metric) -> Metric:
    """Add (or replace, by name) a metric; it then appears in summaries, aggregates and reports."""
    _METRICS[metric.name] = metric
    return metric


_plugins_loaded = False


def metrics() -> tuple[Metric, ...]:
    """Every registered metric in registration order (entry points of ``cosim.metrics`` loaded first)."""
    global _plugins_loaded
    if not _plugins_loaded:
        _plugins_loaded = True
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            ep.load()
    return tuple(_METRICS.values())


def aggregated() -> tuple[Metric, ...]:
    """The metrics averaged over seeds in the aggregates (``by_scenario``), in registration order."""
    return tuple(m for m in metrics() if m.aggregate)


def _num(col: str) -> Callable[[pd.DataFrame], pd.Series]:
    return lambda s: pd.to_numeric(s[col], errors="coerce")


def _abs_e(t: pd.DataFrame) -> np.ndarray:
    return t["e"].abs().to_numpy()


# ------------------------------------------------------------------------------------------------ the built-ins
for _m in (
    Metric("collisions_per_run", "collision events per run", per_run=_num("collisions"), report="safety"),
    Metric("collisions_per_km", "collision events per km driven",
           per_run=lambda s: (_num("collisions")(s) / (_num("distance_m")(s) / 1000.0)).where(
               _num("distance_m")(s) > 0), report="safety"),
    Metric("collision_share", "share of runs with a collision",
           per_run=lambda s: (_num("collisions")(s) > 0).astype(float).where(_num("collisions")(s).notna()),
           report="safety"),
    Metric("offroad_per_run", "off-road events per run", per_run=_num("offroad_events"), report="safety"),
    # the runner's collision columns (cosim.collisions.collision_columns), from the collision events
    Metric("impact_speed_max_mps", "largest impact speed of a collision [m/s] (0 without one)",
           per_run=_num("impact_speed_max_mps"), report="safety"),
    *(Metric(f"collisions_{k}", f"collisions per run, contact {k}", per_run=_num(f"collisions_{k}"))
      for k in ("ego_front", "ego_rear", "side")),
    # the runner's avoidability columns (cosim.avoidability): braking at mu g after t_react = 0.1 s
    Metric("avoidable_collisions_per_run", "collisions per run that braking at the friction limit could avoid",
           per_run=_num("collisions_avoidable"), report="safety"),
    Metric("unavoidable_collisions_per_run", "collisions per run no braking could avoid (cut-in too close, "
           "struck from behind)", per_run=_num("collisions_unavoidable"), report="safety"),
    Metric("cut_ins_per_run", "vehicles per run that moved into the ego's path ahead", per_run=_num("cut_ins")),
    # (the summary column of that name; a batch drops it when no run had a cut-in, then it is NaN)
    Metric("cut_in_margin_min_m", "smallest cut-in gap minus the stopping distance dv t_react + dv^2/(2 mu g) [m]",
           report="safety"),
    # cosim.signals: the ego's front passing a stop line while its signal is red
    Metric("red_light_violations", "red-light violations per run (the ego's front passes a stop line at red)",
           lambda t: int(t["red_light_violation"].sum()) if "red_light_violation" in t else 0,
           report="safety", empty=0),
    Metric("lat_dev_mean_m", "mean |lateral deviation| e [m]", lambda t: float(_abs_e(t).mean()), report="tracking"),
    Metric("lat_dev_rms_m", "RMS lateral deviation [m]",
           lambda t: float(math.sqrt(float((_abs_e(t) * _abs_e(t)).mean()))), report="tracking"),
    Metric("lat_dev_max_m", "max |lateral deviation| [m]", lambda t: float(_abs_e(t).max()), report="tracking"),
    Metric("heading_err_mean_rad", "mean |heading error| [rad]",
           lambda t: float(t["heading_error"].abs().mean()), report="tracking"),
    Metric("speed_mean_mps", "mean speed [m/s]", lambda t: float(t["speed"].mean()), report="tracking"),
    Metric("distance_m", "distance along the track [m]", lambda t: float(t["progress_m"].iloc[-1]), aggregate=False),
    Metric("laps", "laps driven", lambda t: float(t["laps"].iloc[-1]), aggregate=False),
    Metric("min_gap_m", "smallest body-to-body gap [m]", lambda t: float(t["nearest_gap_m"].min()),
           per_run=lambda s: _num("min_gap_m")(s).where(np.isfinite(_num("min_gap_m")(s))
                                                       & (_num("min_gap_m")(s) < NO_TTC)), report="safety"),
    Metric("min_ttc_s", "smallest time-to-collision [s] (runs where a vehicle closed in)",
           lambda t: float(t["ttc_s"].min()), per_run=lambda s: _num("min_ttc_s")(s).where(_num("min_ttc_s")(s) < NO_TTC),
           report="safety"),
    Metric("steps", "steps run", lambda t: len(t), aggregate=False, empty=0),
    Metric("sim_time_s", "simulated time [s]", lambda t: float(t["time"].iloc[-1] - t["time"].iloc[0]),
           aggregate=False),
    Metric("invalid_inputs", "steps with a non-finite command or input", lambda t: int(t["invalid_input"].sum()),
           aggregate=False, empty=0),
    # a safety layer's interventions (fusion_safe's trace columns safety_long / safety_lat / *_override);
    # NaN for controllers without one
    Metric("safety_long_share", "share of steps where a safety layer bounded the acceleration",
           lambda t: float(t["safety_long"].mean()) if "safety_long" in t else float("nan")),
    Metric("safety_lat_share", "share of steps where a safety layer bounded the steering",
           lambda t: float(t["safety_lat"].mean()) if "safety_lat" in t else float("nan")),
    Metric("safety_override_max", "largest command change by a safety layer (either channel) [-]",
           lambda t: float(max(t["accel_override"].abs().max(),
                               t["steer_override"].abs().max() if "steer_override" in t else 0.0))
           if "accel_override" in t else float("nan")),
):
    register_metric(_m)

SUMMARY_COLUMNS: tuple[str, ...] = (
    "scenario", "controller", "seed", "status", "collisions", "offroad_events",
    "lat_dev_mean_m", "lat_dev_rms_m", "lat_dev_max_m", "heading_err_mean_rad", "speed_mean_mps",
    "distance_m", "laps", "min_gap_m", "min_ttc_s", "steps", "sim_time_s", "wall_time_s",
    "sumo_collision_reports", "invalid_inputs", "error",
)
"""The built-in summary columns, in order (registered metrics of your own follow them)."""


def component_shares(trace: pd.DataFrame) -> dict[str, float]:
    """Mean share of each fusion term in the command, |w * term| / sum of |w * term| over the three terms.

    Returned as ``share_steer_l`` (policy), ``share_steer_f`` (APF), ``share_steer_p`` (path tracking) and the
    same for acceleration; empty when the trace has no fusion components.
    """
    need = {"alpha", "beta", "lam", "delta_l", "delta_f", "delta_p", "tau_l", "tau_f", "tau_p"}
    if not need <= set(trace.columns) or trace.empty:
        return {}
    out: dict[str, float] = {}
    for kind, sym in (("steer", "delta"), ("accel", "tau")):
        parts = {
            k: (trace[w] * trace[f"{sym}_{k}"]).abs() for k, w in (("l", "alpha"), ("f", "beta"), ("p", "lam"))
        }
        total = (parts["l"] + parts["f"] + parts["p"]).replace(0.0, np.nan)
        for k, v in parts.items():
            out[f"share_{kind}_{k}"] = float((v / total).mean()) if total.notna().any() else 0.0
    return out


def summarize(
    trace: pd.DataFrame,
    *,
    scenario: str,
    controller: str,
    seed: int,
    status: str,
    collisions: int,
    offroad_events: int,
    wall_time_s: float,
    sumo_collision_reports: int = 0,
    error: str = "",
) -> dict[str, object]:
    """One summary row: the run's identity and counts, then every registered metric with ``of_trace``
    (:data:`SUMMARY_COLUMNS` first), then the fusion shares when present."""
    values = {m.name: m.summary_value(trace) for m in metrics() if m.of_trace is not None}
    given: dict[str, object] = {
        "scenario": scenario, "controller": controller, "seed": int(seed), "status": status,
        "collisions": int(collisions), "offroad_events": int(offroad_events), "wall_time_s": float(wall_time_s),
        "sumo_collision_reports": int(sumo_collision_reports), "error": error,
    }
    row: dict[str, object] = {c: given[c] if c in given else values.pop(c) for c in SUMMARY_COLUMNS}
    row.update(values)
    row.update(component_shares(trace))
    return row
