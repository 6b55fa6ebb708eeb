"""Section ``cosim``: co-simulation steps/s against bare libsumo stepping of the same traffic, and over TraCI.

The ``fusion`` controller with each background-vehicle count (goal at 30 vehicles: >= 0.5 x bare); at 30
vehicles also with the Python step arithmetic and with the numpy range finders (before/after the compiled
parts). The loops are :mod:`benchmarks.cosim_speed`'s.
"""

from __future__ import annotations

import contextlib
import io

from benchmarks.common import CONTROLLER, PROFILE_VEHICLES, Results, Settings, median
from benchmarks.sections.compiled import numpy_rays, rays_compiled, step_users, without_compiled_step

KINDS = ("bare", "cosim", "traci", "numpy_rays", "python_step")


def sample_cosim(cfg: Settings) -> dict[int, dict[str, list[float]]]:
    """Steps/s of every kind of loop per vehicle count, over the repeats."""
    from benchmarks.cosim_speed import bare_steps_per_s, bench_scenario, cosim_steps_per_s

    steps = cfg.cosim_steps
    runs: dict[int, dict[str, list[float]]] = {n: {k: [] for k in KINDS} for n in cfg.vehicles}
    scns = {n: bench_scenario(n, steps) for n in cfg.vehicles}
    compiled = rays_compiled()
    users = step_users()
    for _ in range(cfg.cosim_repeats):  # interleaved: a load change hits the figure and its baseline alike
        for n in cfg.vehicles:
            r = runs[n]
            r["bare"].append(bare_steps_per_s(scns[n], steps))
            r["cosim"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
            if compiled and n == PROFILE_VEHICLES:  # before cosim/_rays.c: the numpy range finders
                with numpy_rays():
                    r["numpy_rays"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
            if users and n == PROFILE_VEHICLES:  # before cosim/_step.c: the Python step arithmetic
                with without_compiled_step(users):
                    r["python_step"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER))
            with contextlib.redirect_stdout(io.StringIO()):  # TraCI's "Retrying in 1 seconds" while connecting
                r["traci"].append(cosim_steps_per_s(scns[n], steps, CONTROLLER, sumo_api="traci"))
    return runs


def section_cosim(res: Results, cfg: Settings) -> dict[int, dict[str, float]]:
    """The section's rows; returns the median steps/s of bare, cosim and traci per vehicle count."""
    runs = sample_cosim(cfg)
    out = {}
    for n in cfg.vehicles:
        b, c, t = (median(runs[n][k]) for k in ("bare", "cosim", "traci"))
        out[n] = {"bare": b, "cosim": c, "traci": t}
        goal = n == PROFILE_VEHICLES
        res.add("cosim", f"{n} veh: co-sim (fusion, libsumo)", c, "steps/s", "bare libsumo, same traffic", b,
                c / b, ">= 0.5" if goal else "", (c / b >= 0.5) if goal else None, headline=True)
        if runs[n]["python_step"]:
            u = median(runs[n]["python_step"])
            res.add("cosim", f"{n} veh: co-sim with the Python step arithmetic and records (before cosim/_step.c)", u,
                    "steps/s", "bare libsumo, same traffic", b, u / b,
                    note=f"the compiled step makes the step {c / u:.2f}x faster", headline=True)
        if runs[n]["numpy_rays"]:
            u = median(runs[n]["numpy_rays"])
            res.add("cosim", f"{n} veh: co-sim with the numpy range finders (before the C loop)", u, "steps/s",
                    "bare libsumo, same traffic", b, u / b, note=f"the compiled rays make the step {c / u:.2f}x faster",
                    headline=True)
        res.add("cosim", f"{n} veh: co-sim over TraCI (the same loop)", t, "steps/s", "co-sim over libsumo", c,
                t / c, note=f"libsumo is {c / t:.1f}x faster", headline=n == PROFILE_VEHICLES)
    res.add("cosim", "steps per run / repeats (median)", f"{cfg.cosim_steps} / {cfg.cosim_repeats}")
    return out
