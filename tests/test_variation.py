"""Scenario variation on real SUMO: distributions, `cosim check` over ranges, freeze, sweeps, `cosim search`.

Every run here goes through libsumo; durations are kept short (a few seconds of simulated time).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from itertools import product
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
import pytest

from cosim.cli import main
from cosim.collisions import contact_type
from cosim.runner import run_episode
from cosim.scenario import ScenarioError, load_scenario, raw_scenario
from cosim.variation import find_distributions, sample_values

# a stopped car in the ego's lane: path tracking alone (no obstacle term) drives into it
STOPPED_TARGET = """
description = "test: a stopped car ahead in the ego's lane"
track = "oval"
duration_s = 7.0
seed = 3

[ego]
start_s_m = 20.0
speed_mps = { uniform = [10.0, 15.0] }
target_speed_mps = { same_as = "ego.speed_mps" }

[traffic]
count = 0

[[vehicles]]
id = "target"
ahead_m = { uniform = [25.0, 45.0] }
lane = { choice = [1] }
speed_mps = 0.0
"""


def _write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def test_same_seed_same_values_across_processes_and_seeds_differ() -> None:
    here = load_scenario("ncap_ccrb", seed=7).params
    code = ("import json; from cosim.scenario import load_scenario; "
            "print(json.dumps(load_scenario('ncap_ccrb', seed=7).params))")
    there = json.loads(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                      check=True).stdout)
    assert here == there
    assert set(here) == {"vehicles.lead.ahead_m", "vehicles.lead.lateral_offset_m", "events.0.decel_mps2",
                         "events.0.at_s"}
    other = load_scenario("ncap_ccrb", seed=8).params
    assert all(here[k] != other[k] for k in here)
    # the sampled values are in the scenario
    scn = load_scenario("ncap_ccrb", seed=7)
    assert scn.vehicles[0].ahead_m == here["vehicles.lead.ahead_m"]
    assert scn.events[0].decel_mps2 == here["events.0.decel_mps2"]
    assert 16.5 <= scn.vehicles[0].ahead_m <= 44.5 and 2.0 <= scn.events[0].decel_mps2 <= 6.0


def test_one_stream_per_field_adding_a_field_keeps_the_others() -> None:
    raw = raw_scenario("ncap_ccrb")
    before = sample_values(find_distributions(raw), 11)
    raw["ego"]["speed_mps"] = {"normal": [13.89, 1.0], "clip": [12.0, 16.0]}
    after = sample_values(find_distributions(raw), 11)
    assert {k: after[k] for k in before} == before
    assert 12.0 <= float(after["ego.speed_mps"]) <= 16.0


def test_nominal_is_the_centre_and_ints_stay_ints(tmp_path: Path) -> None:
    p = _write(tmp_path, "s.toml", STOPPED_TARGET.replace("{ choice = [1] }", "{ uniform = [0, 2] }"))
    nominal = load_scenario(p)
    assert nominal.ego.speed_mps == 12.5 and nominal.ego.target_speed_mps == 12.5
    assert nominal.vehicles[0].ahead_m == 35.0 and nominal.vehicles[0].lane == 1
    lanes = {load_scenario(p, seed=s).vehicles[0].lane for s in range(30)}
    assert lanes == {0, 1, 2}


@pytest.mark.parametrize(("old", "new", "named"), [
    ("start_s_m = 20.0", "start_s_m = { uniform = [0.0, 1500.0] }", "ego.start_s_m"),
    ("lane = { choice = [1] }", "lane = { choice = [1, 4] }", "vehicles.target.lane"),
    ("ahead_m = { uniform = [25.0, 45.0] }", "ahead_m = { normal = [30.0, 300.0] }", "vehicles.target.ahead_m"),
])
def test_a_range_leaving_the_track_is_a_check_error_naming_the_field(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, named: str) -> None:
    text = STOPPED_TARGET.replace(old, new)
    p = _write(tmp_path, "bad.toml", text)
    load_scenario(p)  # the nominal scenario itself is fine
    assert main(["check", str(p)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"cosim: error: {p}: {named}: the range allows"), err
    assert err.count("\n") == 1


@pytest.mark.parametrize(("old", "new", "named", "words"), [
    ("speed_mps = { uniform = [10.0, 15.0] }", "speed_mps = { uniform = [15.0, 10.0] }", "ego.speed_mps", "a <= b"),
    ("speed_mps = { uniform = [10.0, 15.0] }", "speed_mps = { gauss = [1, 2] }", "ego.speed_mps", "a distribution"),
    ("speed_mps = { uniform = [10.0, 15.0] }", "speed_mps = { normal = [10.0, -1.0] }", "ego.speed_mps", "sd >= 0"),
    ("duration_s = 7.0", "duration_s = { uniform = [5.0, 9.0] }", "duration_s", "not here"),
    ("lane = { choice = [1] }", "lane = { choice = [1.5] }", "vehicles.target.lane", "integers"),
    ('{ same_as = "ego.speed_mps" }', '{ same_as = "ego.nothing" }', "ego.target_speed_mps", "same_as"),
])
def test_a_malformed_distribution_is_one_line_naming_the_field(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], old: str, new: str, named: str, words: str) -> None:
    p = _write(tmp_path, "bad.toml", STOPPED_TARGET.replace(old, new))
    assert main(["check", str(p)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"cosim: error: {p}: {named}: ") and words in err and err.count("\n") == 1, err


def test_check_accepts_the_bundled_ranges(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", "ncap_ccrs", "ncap_cut_out", "paper_c_close_opponent_varied"]) == 0
    assert "varied fields checked" in capsys.readouterr().out


def test_frozen_scenario_reproduces_the_sampled_run_exactly(tmp_path: Path) -> None:
    seed = 5
    sampled = run_episode("ncap_ccrb", "tracking", seed=seed, out=tmp_path / "sampled", duration_s=8.0)
    frozen = tmp_path / "frozen.toml"
    assert main(["freeze", "ncap_ccrb", "--seed", str(seed), "--out", str(frozen)]) == 0
    assert find_distributions(raw_scenario(frozen)) == []
    replay = run_episode(frozen, "tracking", duration_s=8.0)  # the file's own seed is the sampled run's
    pd.testing.assert_frame_equal(sampled.trace, replay.trace)
    # the sampled values are summary columns and trace metadata
    params = load_scenario("ncap_ccrb", seed=seed).params
    for k, v in params.items():
        assert sampled.summary[f"param.{k}"] == v
    meta = pq.read_schema(tmp_path / "sampled" / "trace.parquet").metadata
    attrs = json.loads(meta[b"PANDAS_ATTRS"])  # Parquet schema metadata, readable without pandas
    assert attrs["params"] == params and attrs["seed"] == seed
    assert pd.read_parquet(tmp_path / "sampled" / "trace.parquet").attrs["params"] == params


def test_a_sweep_expands_to_the_grid(tmp_path: Path) -> None:
    from cosim.batch import make_jobs, run_batch
    from cosim.suites import load_suite

    scn = _write(tmp_path, "stopped.toml", STOPPED_TARGET)
    suite = _write(tmp_path, "sw.toml", f"""
scenarios = ["{scn}"]
controllers = ["tracking"]
seeds = [0]
duration_s = 1.0
[sweep]
"vehicles.target.ahead_m" = [25.0, 35.0, 45.0]
"ego.speed_mps" = [10.0, 12.0]
""")
    s = load_suite(suite)
    assert len(s.scenarios) == 6
    jobs = make_jobs(s.scenarios, s.controllers, s.seeds, duration_s=s.duration_s)
    summary = run_batch(jobs, tmp_path / "out", workers=1, progress=False)
    assert (summary["status"] == "ok").all()
    got = sorted(zip(summary["param.vehicles.target.ahead_m"], summary["param.ego.speed_mps"], strict=True))
    assert got == sorted(product([25.0, 35.0, 45.0], [10.0, 12.0]))
    assert summary["scenario"].nunique() == 6
    # the swept value is the one driven: the ego starts at the swept speed
    run_id = summary.loc[summary["param.ego.speed_mps"] == 12.0, "run_id"].iloc[0]
    first = pd.read_parquet(tmp_path / "out" / "runs" / run_id / "trace.parquet")
    assert first["speed"].iloc[0] == pytest.approx(12.0, abs=0.5)


def test_a_sweep_reaches_a_vehicle_whose_id_has_dots(tmp_path: Path) -> None:
    """Vehicle ids may hold '.': the path's last part is the key (vehicles.lead.1.speed_mps)."""
    from cosim.batch import make_jobs, run_batch
    from cosim.suites import load_suite

    scn = _write(tmp_path, "dotted.toml", STOPPED_TARGET.replace('id = "target"', 'id = "lead.1"'))
    suite = _write(tmp_path, "sw.toml", f"""
scenarios = ["{scn}"]
controllers = ["tracking"]
seeds = [0]
duration_s = 0.5
[sweep]
"vehicles.lead.1.ahead_m" = [30.0, 40.0]
""")
    s = load_suite(suite)
    summary = run_batch(make_jobs(s.scenarios, s.controllers, s.seeds, duration_s=s.duration_s), tmp_path / "out",
                        workers=1, progress=False)
    assert (summary["status"] == "ok").all()
    assert sorted(summary["param.vehicles.lead.1.ahead_m"]) == [30.0, 40.0]


def test_a_bad_sweep_key_names_the_field(tmp_path: Path) -> None:
    from cosim.batch import make_jobs

    scn = _write(tmp_path, "stopped.toml", STOPPED_TARGET)
    bad = f'scenarios = ["{scn}"]\ncontrollers = ["tracking"]\nseeds = [0]\n[sweep]\n"vehicles.nobody.lane" = [1]\n'
    from cosim.suites import load_suite

    with pytest.raises(ScenarioError, match="vehicles.nobody.lane"):
        s = load_suite(_write(tmp_path, "bad.toml", bad))
        make_jobs(s.scenarios, s.controllers, s.seeds)


def test_contact_types() -> None:
    assert contact_type(4.6, 0.3, 2.25, 0.9, 2.25, 0.9) == "ego_front"
    assert contact_type(-4.6, -0.3, 2.25, 0.9, 2.25, 0.9) == "ego_rear"
    assert contact_type(1.0, 1.8, 2.25, 0.9, 2.25, 0.9) == "side"


def test_search_writes_study_trials_found_resumes_and_a_found_scenario_replays(tmp_path: Path) -> None:
    import optuna

    from cosim.search import SearchConfig, run_search

    scn = _write(tmp_path, "stopped.toml", STOPPED_TARGET)
    out = tmp_path / "search"
    cfg = SearchConfig(str(scn), "tracking", budget=4, out=out, sampler="random", round_size=2, progress=False)
    first = run_search(cfg)
    assert (out / "study.db").is_file() and (out / "report.md").is_file() and (out / "summary.parquet").is_file()
    assert len(list((out / "trials").glob("t*.toml"))) == 4 and len(first) == 4
    found = sorted((out / "found").glob("*.toml"))
    assert found and len(found) == int(first["failed"].sum())
    with pytest.raises(ScenarioError, match="--resume"):
        run_search(cfg)
    again = run_search(SearchConfig(str(scn), "tracking", budget=6, out=out, sampler="random", round_size=2,
                                    resume=True, progress=False))
    study = optuna.load_study(study_name=None, storage=f"sqlite:///{out / 'study.db'}")
    assert len(study.trials) == 6 and sorted(t.number for t in study.trials) == list(range(6))
    pd.testing.assert_frame_equal(again.head(4)[first.columns], first, check_dtype=False)
    assert len(list((out / "runs").glob("*/summary.parquet"))) == 6
    found = sorted((out / "found").glob("*.toml"))
    assert len(found) == int(again["failed"].sum())
    # a found scenario replays to its collision, with the impact speed and contact type
    f = found[0]
    trial = int(re.search(r"_t(\d{5})_", f.name).group(1))  # type: ignore[union-attr]
    rec = again.set_index("trial").loc[trial]
    res = run_episode(f, "tracking")
    assert res.summary["collisions"] == rec["collisions"] >= 1
    assert res.summary["impact_speed_max_mps"] == pytest.approx(rec["impact_speed_max_mps"])
    assert res.summary["collisions_ego_front"] >= 1
    assert res.collisions["contact_type"].iloc[0] == "ego_front"
    assert res.collisions["rel_speed_mps"].iloc[0] == res.summary["impact_speed_max_mps"]
    # the found folder runs as a suite (its [bounds] name the controller)
    from cosim.suites import load_suite

    s = load_suite(out / "found")
    assert s.controllers == ("tracking",) and len(s.scenarios) == len(found)


def test_a_brake_event_decelerates_the_car_at_decel_mps2(tmp_path: Path) -> None:
    from cosim.world import World

    raw = Path(load_scenario("ncap_ccrb").source).read_text()
    text = raw.replace("decel_mps2 = { uniform = [2.0, 6.0] }", "decel_mps2 = 3.0").replace(
        "at_s = { uniform = [2.0, 5.0] }", "at_s = 1.0").replace("{ uniform = [16.5, 44.5] }", "60.0")
    scn = load_scenario(_write(tmp_path, "b.toml", text))
    world = World(scn, seed=0)
    speeds = []
    try:
        world.reset()
        for _ in range(40):  # 4 s: the brake fires at 1 s
            world.step(0.0, 0.0)
            speeds.append(world.session.ts.vehicle.getSpeed("lead"))
    finally:
        world.close()
    assert speeds[5] == pytest.approx(13.89, abs=0.05)  # before the event
    decel = (speeds[15] - speeds[35]) / 2.0  # 2 s of braking, well after its onset
    assert decel == pytest.approx(3.0, abs=0.05)
