"""Episode metrics: one summary row from a per-step trace (lateral deviation, heading error, gaps, TTC...)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

SUMMARY_COLUMNS: tuple[str, ...] = (
    "scenario", "controller", "seed", "status", "collisions", "offroad_events",
    "lat_dev_mean_m", "lat_dev_rms_m", "lat_dev_max_m", "heading_err_mean_rad", "speed_mean_mps",
    "distance_m", "laps", "min_gap_m", "min_ttc_s", "steps", "sim_time_s", "wall_time_s",
    "sumo_collision_reports", "invalid_inputs", "error",
)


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
        total = sum(parts.values()).replace(0.0, np.nan)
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
    """One summary row (the columns of :data:`SUMMARY_COLUMNS` plus fusion shares when present)."""
    n = len(trace)
    if n:
        e = trace["e"].abs().to_numpy()
        lat_mean, lat_rms, lat_max = float(e.mean()), float(math.sqrt(float((e * e).mean()))), float(e.max())
        head = float(trace["heading_error"].abs().mean())
        speed = float(trace["speed"].mean())
        dist = float(trace["progress_m"].iloc[-1])
        laps = float(trace["laps"].iloc[-1])
        min_gap = float(trace["nearest_gap_m"].min())
        min_ttc = float(trace["ttc_s"].min())
        sim_time = float(trace["time"].iloc[-1] - trace["time"].iloc[0])
        invalid = int(trace["invalid_input"].sum())
    else:
        lat_mean = lat_rms = lat_max = head = speed = dist = laps = min_gap = min_ttc = sim_time = float("nan")
        invalid = 0
    row: dict[str, object] = {
        "scenario": scenario, "controller": controller, "seed": int(seed), "status": status,
        "collisions": int(collisions), "offroad_events": int(offroad_events),
        "lat_dev_mean_m": lat_mean, "lat_dev_rms_m": lat_rms, "lat_dev_max_m": lat_max,
        "heading_err_mean_rad": head, "speed_mean_mps": speed, "distance_m": dist, "laps": laps,
        "min_gap_m": min_gap, "min_ttc_s": min_ttc, "steps": int(n), "sim_time_s": sim_time,
        "wall_time_s": float(wall_time_s), "sumo_collision_reports": int(sumo_collision_reports),
        "invalid_inputs": invalid, "error": error,
    }
    row.update(component_shares(trace))
    return row
