"""The scenario regression suite: every scenario of the ``paper_nominal`` and ``extended_nominal`` suites on real SUMO.

For each scenario, its controllers (fusion and sumo, plus those its ``[bounds]`` names) run with fixed seeds
in one batch (2 worker processes). Three kinds of assertion:

* hard safety where the method claims it: the fusion has no collision and no off-road event in the paper
  scenes; in the extended suite, the bounds each scenario file states (``[bounds]``);
* the paper's qualitative claims for Figure 5 (empty road: APF terms zero, the policy leads; close
  opponent: the APF's share rises above the policy's during the approach; ...);
* golden per-scenario metrics in ``tests/golden/`` compared with stated tolerances; regenerate them on
  purpose with ``pytest -m scenarios --regen-goldens``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cosim.batch import make_jobs, run_batch
from cosim.results import load
from cosim.scenario import check_bounds, load_scenario
from cosim.suites import load_suite

pytestmark = pytest.mark.scenarios

GOLDEN_DIR = Path(__file__).parent / "golden"
SEEDS = (0, 1)
PAPER = load_suite("paper_nominal").scenarios
EXTENDED = load_suite("extended_nominal").scenarios
SAFETY = load_suite("safety").scenarios  # the paper's fusion collides here; fusion_safe must not
# metric -> (absolute tolerance, relative tolerance); a value passes if within either
TOLERANCES: dict[str, tuple[float, float]] = {
    "collisions": (0.0, 0.0),
    "offroad_events": (0.0, 0.0),
    "lat_dev_mean_m": (0.05, 0.10),
    "lat_dev_rms_m": (0.05, 0.10),
    "lat_dev_max_m": (0.20, 0.10),
    "heading_err_mean_rad": (0.01, 0.10),
    "speed_mean_mps": (0.3, 0.03),
    "distance_m": (5.0, 0.03),
    "min_gap_m": (0.3, 0.10),
}


def controllers_for(scenario: str) -> list[str]:
    return sorted({"fusion", "sumo", *load_scenario(scenario).bounds})


@pytest.fixture(scope="session")
def results(tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("scenario_suite")
    jobs = []
    for scn in (*PAPER, *EXTENDED, *SAFETY):
        jobs += make_jobs([scn], controllers_for(scn), SEEDS)
    summary = run_batch(jobs, out, workers=2, progress=False, timeout_s=600)
    failed = summary[summary["status"].isin(["failed", "error"])]
    assert failed.empty, f"runs failed:\n{failed[['scenario', 'controller', 'seed', 'error']].to_string()}"
    return load(out)


def _row(results, scenario: str, controller: str, seed: int) -> pd.Series:
    s = results.summary
    sel = s[(s["scenario"] == scenario) & (s["controller"] == controller) & (s["seed"] == seed)]
    assert len(sel) == 1, (scenario, controller, seed)
    return sel.iloc[0]


# ------------------------------------------------------------------------------------------ hard safety
@pytest.mark.parametrize("scenario", PAPER)
@pytest.mark.parametrize("seed", SEEDS)
def test_fusion_is_safe_in_the_paper_scenes(results, scenario: str, seed: int) -> None:
    r = _row(results, scenario, "fusion", seed)
    assert r["collisions"] == 0, f"{scenario} seed {seed}: fusion collided {r['collisions']} times"
    assert r["offroad_events"] == 0, f"{scenario} seed {seed}: fusion left the road {r['offroad_events']} times"
    assert r["status"] == "ok", f"{scenario} seed {seed}: status {r['status']}"


@pytest.mark.parametrize("scenario", (*EXTENDED, *SAFETY))
def test_extended_scenarios_keep_their_stated_bounds(results, scenario: str) -> None:
    scn = load_scenario(scenario)
    assert scn.bounds, f"{scenario}: the scenario file states no [bounds.CONTROLLER] table"
    for ctrl in scn.bounds:
        for seed in SEEDS:
            _row(results, scenario, ctrl, seed)  # every bounded run is in the summary, once
    problems = check_bounds(results.summary[results.summary["scenario"] == scenario], scn)
    assert not problems, f"{scenario}: " + "; ".join(problems)


@pytest.mark.parametrize("scenario", (*PAPER, *EXTENDED))
def test_every_scenario_runs_for_fusion_and_sumo(results, scenario: str) -> None:
    for ctrl in ("fusion", "sumo"):
        for seed in SEEDS:
            r = _row(results, scenario, ctrl, seed)
            assert r["status"] in ("ok", "lost"), f"{scenario} {ctrl} seed {seed}: {r['status']} {r['error']}"
            assert r["steps"] > 0


@pytest.mark.parametrize("scenario", SAFETY)
def test_the_paper_fusion_collides_where_fusion_safe_does_not(results, scenario: str) -> None:
    for seed in SEEDS:
        assert _row(results, scenario, "fusion", seed)["collisions"] > 0, (
            f"{scenario} seed {seed}: the paper's fusion no longer collides: the scenario lost its point")
        r = _row(results, scenario, "fusion_safe", seed)
        assert r["collisions"] == 0 and r["offroad_events"] == 0, (
            f"{scenario} seed {seed}: fusion_safe collided {r['collisions']} / left the road {r['offroad_events']}")
        tr = results.trace(scenario, "fusion_safe", seed)
        assert tr["safety_long"].max() == 1.0, f"{scenario} seed {seed}: the safety layer never intervened"


# ------------------------------------------------------------------------- Figure 5, qualitatively
def _weighted(tr: pd.DataFrame) -> dict[str, np.ndarray]:
    return {
        "steer_l": (tr["alpha"] * tr["delta_l"]).abs().to_numpy(),
        "steer_f": (tr["beta"] * tr["delta_f"]).abs().to_numpy(),
        "steer_p": (tr["lam"] * tr["delta_p"]).abs().to_numpy(),
        "accel_l": (tr["alpha"] * tr["tau_l"]).abs().to_numpy(),
        "accel_f": (tr["beta"] * tr["tau_f"]).abs().to_numpy(),
        "accel_p": (tr["lam"] * tr["tau_p"]).abs().to_numpy(),
    }


def test_fig5a_empty_curve_apf_zero_policy_leads_tracking_corrects(results) -> None:
    tr = results.trace("paper_a_empty_curve", "fusion", 0)
    w = _weighted(tr)
    assert (tr["delta_f"] == 0.0).all() and (tr["tau_f"] == 0.0).all(), "empty road: APF terms must be exactly 0"
    assert w["accel_l"].mean() > w["accel_p"].mean(), "empty road: the policy should lead acceleration"
    curve = tr["s"].between(290.0, 560.0)
    assert curve.any()
    assert w["steer_p"][curve.to_numpy()].max() > 0.01, "in the curve path tracking should add a correcting steer"


def test_fig5b_far_opponent_apf_mild_policy_leads_acceleration(results) -> None:
    tr = results.trace("paper_b_far_opponent", "fusion", 0)
    w = _weighted(tr)
    far = (tr["nearest_gap_m"] > 40.0).to_numpy()
    assert far.sum() > 20
    assert w["steer_f"][far].max() < 0.05 and w["accel_f"][far].max() < 0.05, "far opponent: APF must stay mild"
    assert w["accel_l"][far].mean() > w["accel_f"][far].mean(), "far opponent: the policy leads acceleration"


def test_fig5c_close_opponent_apf_dominates_during_the_approach(results) -> None:
    tr = results.trace("paper_c_close_opponent", "fusion", 0)
    w = _weighted(tr)
    approach = (tr["nearest_gap_m"] < 15.0).to_numpy()
    assert approach.any(), "the ego never came within 15 m of the opponent"
    apf = np.maximum(w["steer_f"], w["accel_f"])[approach]
    policy = np.maximum(w["steer_l"], w["accel_l"])[approach]
    assert (apf > policy).any(), (
        f"close opponent: the APF's share never rose above the policy's (max APF {apf.max():.3f}, "
        f"policy at that step {policy[int(np.argmax(apf))]:.3f})"
    )
    r = _row(results, "paper_c_close_opponent", "fusion", 0)
    assert r["collisions"] == 0, "close opponent: the fusion must avoid it"


def test_fig5d_curve_off_axis_tracking_steers_hard_policy_outweighs_apf(results) -> None:
    tr = results.trace("paper_d_curve_two_opponents", "fusion", 0)
    w = _weighted(tr)
    first = (tr["time"] <= 3.0).to_numpy()
    assert tr["delta_p"].abs()[first].max() > 0.5, "off the axis: path tracking should steer hard"
    assert w["steer_l"].mean() + w["accel_l"].mean() > w["steer_f"].mean() + w["accel_f"].mean(), (
        "two far opponents: the policy should outweigh the APF"
    )


# ------------------------------------------------------------------------------------------ goldens
def _metrics(results, scenario: str) -> dict[str, dict[str, dict[str, float]]]:
    out: dict[str, dict[str, dict[str, float]]] = {}
    for ctrl in controllers_for(scenario):
        out[ctrl] = {}
        for seed in SEEDS:
            r = _row(results, scenario, ctrl, seed)
            out[ctrl][str(seed)] = {m: float(r[m]) for m in TOLERANCES}
    return out


def _close(old: float, new: float, tol: tuple[float, float]) -> bool:
    if math.isnan(old) and math.isnan(new):
        return True
    return abs(new - old) <= max(tol[0], tol[1] * abs(old))


@pytest.mark.parametrize("scenario", (*PAPER, *EXTENDED, *SAFETY))
def test_golden_metrics(results, scenario: str, request: pytest.FixtureRequest) -> None:
    path = GOLDEN_DIR / f"{scenario}.json"
    new = _metrics(results, scenario)
    if request.config.getoption("--regen-goldens"):
        GOLDEN_DIR.mkdir(exist_ok=True)
        path.write_text(json.dumps(new, indent=1, sort_keys=True) + "\n")
        return
    assert path.is_file(), f"no golden for {scenario}: run pytest -m scenarios --regen-goldens"
    old, now = _flat(json.loads(path.read_text())), _flat(new)
    unknown = sorted(set(now) - set(old))  # a controller, seed or metric the golden has never seen
    gone = sorted(set(old) - set(now))  # one the golden has and this run no longer gives
    assert not unknown and not gone, (
        f"{scenario}: the golden's keys differ from this run's (new: {[' '.join(k) for k in unknown][:6]}; "
        f"missing: {[' '.join(k) for k in gone][:6]}); run pytest -m scenarios --regen-goldens on purpose"
    )
    diffs = [f"{scenario} {ctrl} seed {seed} {m}: golden {v:.4g}, now {now[ctrl, seed, m]:.4g}"
             for (ctrl, seed, m), v in old.items() if not _close(v, now[ctrl, seed, m], TOLERANCES[m])]
    assert not diffs, "regression against tests/golden:\n  " + "\n  ".join(diffs)


def _flat(golden: dict[str, dict[str, dict[str, float]]]) -> dict[tuple[str, str, str], float]:
    return {(c, seed, m): v for c, seeds in golden.items() for seed, ms in seeds.items() for m, v in ms.items()}


# metrics of the registry (cosim.metrics) that the goldens do not compare, each with the reason
NOT_IN_GOLDENS: dict[str, str] = {
    "collisions_per_run": "an aggregate of `collisions`, which is compared",
    "collisions_per_km": "an aggregate of `collisions` and `distance_m`, both compared",
    "collision_share": "an aggregate of `collisions`, which is compared",
    "offroad_per_run": "an aggregate of `offroad_events`, which is compared",
    "impact_speed_max_mps": "a property of the collision events, whose count `collisions` is compared",
    "collisions_ego_front": "a split of `collisions` (compared) by contact side",
    "collisions_ego_rear": "a split of `collisions` (compared) by contact side",
    "collisions_side": "a split of `collisions` (compared) by contact side",
    "avoidable_collisions_per_run": "a split of `collisions` (compared) by avoidability (cosim.avoidability)",
    "unavoidable_collisions_per_run": "as avoidable_collisions_per_run",
    "cut_ins_per_run": "a count of the scenario's own cut-ins (its events and SUMO's lane changes), not the controller's",
    "cut_in_margin_min_m": "a property of the cut-ins (cut_ins_per_run); tested in test_avoidability.py",
    "laps": "`distance_m` / lap length, compared through `distance_m`",
    "min_ttc_s": "undefined (1e9) in most runs; the safety bounds check it where it matters",
    "steps": "fixed by the scenario's duration unless the run ends early, which `distance_m` shows",
    "sim_time_s": "as `steps`",
    "invalid_inputs": "a robustness counter, tested in test_robustness.py",
    "safety_long_share": "fusion_safe's intervention counter (NaN for the other controllers)",
    "safety_lat_share": "as safety_long_share",
    "safety_override_max": "as safety_long_share",
    "red_light_violations": "0 on every golden scenario (their loops have no traffic lights); counted and tested "
                            "on signalised nets in test_signals.py",
}


def test_every_metric_is_in_the_goldens_or_says_why_not() -> None:
    """A metric added to the registry must get a golden tolerance (and --regen-goldens) or a stated reason."""
    from cosim.metrics import metrics

    undecided = [m.name for m in metrics() if m.name not in TOLERANCES and m.name not in NOT_IN_GOLDENS]
    assert not undecided, f"metrics neither compared with the goldens nor excused: {undecided}"
