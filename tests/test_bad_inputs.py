"""Bad input through the real command line: one clear line on stderr, exit status 2, no traceback.

Every malformed scenario in ``tests/bad_inputs/`` goes through ``python -m cosim.cli check FILE`` (some also
through ``run FILE --controller tracking --out DIR``, which must write nothing); bad DDPG checkpoints go
through ``run paper_a_empty_curve --controller ddpg --policy FILE`` and must be refused before SUMO starts.
The table below says, per file, which field the message must name and which words of the reason it must
contain. The commands run concurrently once per module (each start of the CLI imports torch: ~3 s).
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd
import pytest
import torch

from agents.ddpg import DDPG, CheckpointMetadata, DDPGConfig, save_checkpoint
from cosim.observation import observation_layout

HERE = Path(__file__).resolve().parent
CORPUS = HERE / "bad_inputs"
ROOT = HERE.parent

# (file in tests/bad_inputs, expected field, words the reason must contain, also try `run`)
SCENARIO_CASES: list[tuple[str, str, tuple[str, ...], bool]] = [
    ("unknown_key_top.toml", "colour", ("unknown key",), True),
    ("unknown_key_nested.toml", "ego.start_s", ("unknown key",), False),
    ("string_for_float.toml", "duration_s", ("valid number", "'long'"), False),
    ("float_for_int.toml", "traffic.count", ("valid integer", "2.5"), False),
    ("list_for_table.toml", "ego", ("valid dictionary",), False),
    ("int_for_string.toml", "track", ("valid string", "5"), False),
    ("negative_duration.toml", "duration_s", ("greater than 0", "-5.0"), True),
    ("zero_step.toml", "step_length_s", ("greater than 0", "0.0"), False),
    ("negative_step.toml", "step_length_s", ("greater than 0", "-0.1"), False),
    ("step_too_large.toml", "step_length_s", ("less than or equal to 1", "5.0"), False),
    ("shorter_than_step.toml", "duration_s", ("shorter than one step",), False),
    ("nan_value.toml", "ego.speed_mps", ("finite number", "nan"), False),
    ("inf_value.toml", "duration_s", ("finite number", "inf"), False),
    ("sigma_out_of_range.toml", "traffic.sigma", ("less than or equal to 1", "2.0"), False),
    ("missing_track_key.toml", "track", ("Field required",), False),
    ("suite_like.toml", "track", ("suite file", "cosim batch"), False),
    ("bad_vehicle_id.toml", "vehicles[0].id", ("pattern", "'lead car!'"), False),
    ("unknown_vehicle_param.toml", "ego.vehicle", ("unknown vehicle parameter", "'wheel_base'"), True),
    ("bad_vehicle_param.toml", "ego.vehicle", ("mass must be a finite number > 0",), False),
    ("start_beyond_loop.toml", "ego.start_s_m", ("5000.0 m is beyond the loop", "1200.3"), True),
    ("lateral_off_road.toml", "ego.lateral_offset_m", ("off the", "road"), False),
    ("vehicle_lane_missing.toml", "vehicles[0].lane", ("lane 7 does not exist", "3"), False),
    ("event_lane_missing.toml", "events[0].lane", ("lane 9 does not exist",), True),
    ("lane_weights_length.toml", "traffic.lane_weights", ("2 entries", "3 lanes"), False),
    ("vehicle_on_ego.toml", "vehicles[0]", ("'overlap'", "on top of the ego"), True),
    ("vehicle_beyond_half_loop.toml", "vehicles[0].ahead_m", ("more than half the loop",), False),
    ("duplicate_ids.toml", "vehicles", ("duplicate id", "'car'"), False),
    ("event_unknown_vehicle.toml", "events[0].vehicle", ("'ghost'", "not a named vehicle"), False),
    ("event_negative_time.toml", "events[0].at_s", ("greater than or equal to 0", "-1.0"), False),
    ("event_no_trigger.toml", "events[0]", ("exactly one trigger",), False),
    ("event_two_triggers.toml", "events[0]", ("exactly one trigger",), False),
    ("change_lane_without_lane.toml", "events[0]", ("change_lane needs lane",), False),
    ("count_and_density.toml", "traffic", ("either count or density_per_km",), False),
    ("too_many_vehicles.toml", "traffic.count", ("600 vehicles do not fit", "1200 m loop"), True),
    ("missing_track_file.toml", "track", ("does_not_exist.net.xml", "no such file"), True),
    ("unknown_track.toml", "track", ("unknown track 'monza'", "oval"), False),
    ("open_loop.toml", "loop_edges", ("square.net.xml", "edge 'n' does not lead to 's'", "closed"), True),
    ("unknown_loop_edge.toml", "loop_edges", ("square.net.xml", "no normal edge 'nope'"), False),
    ("broken_toml.toml", "(syntax)", ("broken TOML", "line 2"), True),
    ("empty.toml", "(file)", ("empty",), False),
    ("not_utf8.toml", "(file)", ("not UTF-8",), False),
    # names become folder names: nothing that leaves --out
    ("name_escape.toml", "name", ("should match pattern", "'../../../escaped'"), True),
    ("name_slash.toml", "name", ("should match pattern", "'a/b'"), False),
    ("name_hidden.toml", "name", ("should match pattern", "'.hidden'"), False),
    # SUMO options: simulation options only, nothing that writes a file
    ("sumo_log_option.toml", "sumo.extra_options", ("'--log' is not allowed", "writes output"), True),
    ("sumo_output_option.toml", "sumo.extra_options", ("'--tripinfo-output' is not allowed",), False),
    ("sumo_save_configuration.toml", "sumo.extra_options", ("'--save-configuration' is not allowed",), False),
    ("sumo_short_option.toml", "sumo.extra_options", ("'-c' is not allowed",), False),
    ("sumo_path_value.toml", "sumo.extra_options", ("'../x.xml'", "no paths"), False),
    ("sumo_positional.toml", "sumo.extra_options", ("'extra.rou.xml' is not an option",), False),
    ("sumo_log_equals.toml", "sumo.extra_options", ("'--log' is not allowed",), False),
    ("sumo_output_prefix.toml", "sumo.extra_options", ("'--output-prefix' is not allowed",), False),
    ("sumo_one_string.toml", "sumo.extra_options", ("'--scale 1 --log x' is not allowed",), False),
    ("sumo_abbreviation.toml", "sumo.extra_options", ("'--tripinfo' is not allowed",), False),
    ("sumo_int_huge.toml", "sumo.extra_options", ("'99999999999'", "beyond SUMO's integer range"), True),
    ("sumo_int_huge_equals.toml", "sumo.extra_options", ("'99999999999'", "beyond SUMO's integer range"), False),
    # ids SUMO already uses
    ("vehicle_id_ego.toml", "vehicles[0].id", ("'ego' is reserved",), True),
    ("vehicle_id_background.toml", "vehicles[0].id", ("'bg3' is reserved",), False),
    # steps SUMO's millisecond clock cannot hold
    ("step_sub_millisecond.toml", "step_length_s", ("0.0005 s is not a whole number of milliseconds",), True),
    ("step_tiny.toml", "step_length_s", ("not a whole number of milliseconds",), False),
    # values far beyond what SUMO or the model can hold
    ("density_huge.toml", "traffic.density_per_km", ("less than or equal to 1000", "1e+306"), True),
    ("speed_huge.toml", "ego.speed_mps", ("less than or equal to 100",), False),
    ("duration_huge.toml", "duration_s", ("less than or equal to 10000000",), False),
    ("seed_huge.toml", "seed", ("less than or equal to 2147483647",), False),
    ("event_beyond_sumo_time.toml", "events[0].duration_s", ("less than or equal to 10000000", "1e+300"), True),
    ("lane_weight_huge.toml", "traffic.lane_weights[0]", ("less than or equal to 1000000",), False),
    ("speed_factor_huge.toml", "traffic.speed_factor", ("less than or equal to 5",), False),
    # paths SUMO or the OS cannot take
    ("net_with_comma.toml", "track", ("sq,uare.net.xml", "splits file names at ','"), True),
    ("symlink_loop_track.toml", "track", ("loop_a.net.xml", "cannot resolve the path: a symlink loop"), True),
    # issue 25, bounded sizes: SUMO's numeric options within documented bounds
    ("sumo_scale_huge.toml", "sumo.extra_options", ("'1e9'", "--scale", "bound [0, 10]"), True),
    ("sumo_threads_huge.toml", "sumo.extra_options", ("'2147483647'", "--threads", "bound [1, 64]"), True),
    ("sumo_scale_negative.toml", "sumo.extra_options", ("'-3'", "--scale"), False),
    ("sumo_bool_word.toml", "sumo.extra_options", ("'maybe'", "--eager-insert", "true, false"), False),
    ("sumo_sublane_tiny.toml", "sumo.extra_options", ("'0.0001'", "--lateral-resolution", ">= 0.05"), False),
    ("sumo_speeddev_nan.toml", "sumo.extra_options", ("'nan'", "--default.speeddev"), False),
    ("too_many_steps.toml", "duration_s", ("5e+08 steps", "more than 2000000"), True),
    ("ego_1000m.toml", "ego.vehicle", ("length must be in (0, 30] m", "1000.0"), True),
    ("ego_too_wide.toml", "ego.vehicle", ("width must be in (0, 4] m", "50.0"), False),
    # issue 25, nonsense that used to be accepted: events that never fire, loops nothing can drive
    ("event_after_end.toml", "events[0].at_s", ("60 s is after the scenario's end", "never fire"), True),
    ("event_just_after_end.toml", "events[0].at_s", ("10.5 s is after", "duration_s = 10 s"), False),
    ("lane_speed_zero.toml", "track", ("lane speed 0 on n", "speed > 0"), True),
    ("loop_too_short.toml", "loop_edges", ("the loop is 14.1 m long", "shorter than 40 m"), True),
    ("loop_no_circuit.toml", "track", ("no circuit without U-turns", "loop_edges"), True),
    ("track_empty.toml", "track", ("is empty",), True),
    ("track_blank.toml", "track", ("is empty",), False),
    ("loop_edges_twice.toml", "loop_edges", ("edge 'e' is listed twice",), True),
    ("loop_edges_empty.toml", "loop_edges", ("is empty",), False),
    # issue 25, security: a scenario is data, its [bounds.NAME] never names code
    ("bounds_module_factory.toml", "bounds", ("'helper:make'", "imports code", "command-line choice"), True),
    ("bounds_stdlib_factory.toml", "bounds", ("'os:system'", "imports code"), False),
]
# paths that are not corpus files: (path relative to tests/, field, reason words)
PATH_CASES: list[tuple[str, str, tuple[str, ...]]] = [
    ("bad_inputs/does_not_exist.toml", "(file)", ("no such file",)),
    ("bad_inputs", "(file)", ("is a directory",)),
]


# bad command-line arguments: (id, arguments, words of the one-line error); each must leave OUT empty
ARG_CASES: list[tuple[str, tuple[str, ...], tuple[str, ...]]] = [
    ("run_negative_duration", ("run", "oval_empty", "--duration", "-1"), ("--duration", "must be > 0")),
    ("run_nan_duration", ("run", "oval_empty", "--duration", "nan"), ("--duration", "finite")),
    ("run_huge_duration", ("run", "oval_empty", "--duration", "1e300"), ("--duration", "at most")),
    ("run_negative_seed", ("run", "oval_empty", "--seed", "-1"), ("--seed", "[0, 2147483647]")),
    ("run_text_seed", ("run", "oval_empty", "--seed", "one"), ("--seed", "an integer")),
    ("batch_seeds_huge_range", ("batch", "oval_empty", "--controllers", "tracking", "--seeds", "0-200000"),
     ("--seeds", "200001 seeds", "more than 10000")),
    ("batch_seeds_beyond_int", ("batch", "oval_empty", "--controllers", "tracking", "--seeds", "0-99999999999"),
     ("--seeds", "out of range")),
    ("batch_seeds_negative", ("batch", "oval_empty", "--controllers", "tracking", "--seeds", "-3"), ("--seeds",)),
    ("batch_zero_workers", ("batch", "oval_empty", "--controllers", "tracking", "--workers", "0"), ("--workers",)),
    ("batch_negative_timeout", ("batch", "oval_empty", "--controllers", "tracking", "--timeout", "-1"),
     ("--timeout", "must be in [0, 1e+08]")),
    ("batch_negative_duration", ("batch", "oval_empty", "--controllers", "tracking", "--duration", "-1"),
     ("--duration",)),
    ("batch_unknown_controller", ("batch", "oval_empty", "--controllers", "tracking,nope"), ("'nope'",)),
    ("train_negative_steps", ("train", "--steps", "-5"), ("--steps", ">= 0")),
    ("train_bad_json", ("train", "--ddpg", "{bad"), ("--ddpg", "not JSON")),
    ("train_json_not_object", ("train", "--ddpg", "[1]"), ("--ddpg", "JSON object")),
    ("train_unknown_ddpg_key", ("train", "--ddpg", '{"colour": 1}'), ("unknown DDPGConfig keys", "colour")),
    ("train_huge_layers", ("train", "--ddpg", '{"hidden": [60000, 60000]}'), ("hidden", "4096")),
    ("train_log_every_zero", ("train", "--log-every", "0"), ("--log-every", ">= 1")),
    ("train_zero_threads", ("train", "--num-threads", "0"), ("--num-threads", "in [1, 256]")),
    ("train_brake_prob", ("train", "--brake-prob", "2"), ("--brake-prob", "[0, 1]")),
]


# bad checkpoint -> words its error must contain
CHECKPOINT_WORDS: dict[str, tuple[str, ...]] = {
    "wrong_shapes": ("'fc1.weight'", "(32, 29)", "(400, 29)"),
    "missing": ("no such checkpoint",),
    "truncated": ("cannot read checkpoint", "truncated or corrupt"),
    "not_torch": ("not a PyTorch checkpoint",),
    "wrong_layout_names": ("obs_layout", "unknown observation layout", "'x0'"),
    "wrong_obs_dim": ("obs_layout", "30 entries"),
    "no_actor": ("missing keys", "'actor'"),
    "bare_tensor": ("not a checkpoint of this project",),
    "directory": ("is a directory",),
    "huge_layers_in_config": ("hidden must be two sizes in [1, 4096]", "60000"),
    "config_larger_than_tensors": ("'fc1.weight'", "(32, 29)", "(4000, 29)"),
}


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cosim.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=600, check=False)


def _make_checkpoints(folder: Path) -> dict[str, tuple[Path, tuple[str, ...]]]:
    """Bad checkpoints, each with the words its error must contain."""
    layout = observation_layout()
    good = save_checkpoint(folder / "good.pt", DDPG(), CheckpointMetadata(obs_layout=layout))
    cases: dict[str, tuple[Path, tuple[str, ...]]] = {}
    cases["missing"] = (folder / "missing.pt", CHECKPOINT_WORDS["missing"])
    trunc = folder / "truncated.pt"
    trunc.write_bytes(good.read_bytes()[:100])
    cases["truncated"] = (trunc, CHECKPOINT_WORDS["truncated"])
    text = folder / "text.pt"
    text.write_text("not a checkpoint\n")
    cases["not_torch"] = (text, CHECKPOINT_WORDS["not_torch"])
    # tensors of a (32, 16) network in a checkpoint whose config says (400, 300)
    small = save_checkpoint(folder / "small.pt", DDPG(DDPGConfig(hidden=(32, 16))), CheckpointMetadata(obs_layout=layout))
    payload = torch.load(small, weights_only=True)
    payload["config"]["hidden"] = [400, 300]
    torch.save(payload, folder / "shapes.pt")
    cases["wrong_shapes"] = (folder / "shapes.pt", CHECKPOINT_WORDS["wrong_shapes"])
    names = tuple(f"x{i}" for i in range(len(layout)))
    save_checkpoint(folder / "layout.pt", DDPG(), CheckpointMetadata(obs_layout=names))
    cases["wrong_layout_names"] = (folder / "layout.pt", CHECKPOINT_WORDS["wrong_layout_names"])
    save_checkpoint(folder / "dim30.pt", DDPG(DDPGConfig(obs_dim=30)), CheckpointMetadata(obs_layout=(*layout, "extra")))
    cases["wrong_obs_dim"] = (folder / "dim30.pt", CHECKPOINT_WORDS["wrong_obs_dim"])
    del payload["actor"]
    torch.save(payload, folder / "noactor.pt")
    cases["no_actor"] = (folder / "noactor.pt", CHECKPOINT_WORDS["no_actor"])
    torch.save(torch.zeros(3), folder / "tensor.pt")
    cases["bare_tensor"] = (folder / "tensor.pt", CHECKPOINT_WORDS["bare_tensor"])
    cases["directory"] = (folder, CHECKPOINT_WORDS["directory"])
    # a small file whose config asks for 60,000-unit layers (14 GB if built before checking)
    payload = torch.load(small, weights_only=True)
    payload["config"]["hidden"] = [60_000, 60_000]
    torch.save(payload, folder / "huge.pt")
    cases["huge_layers_in_config"] = (folder / "huge.pt", CHECKPOINT_WORDS["huge_layers_in_config"])
    payload["config"]["hidden"] = [4000, 4000]  # allowed sizes, but not what the tensors hold: refused unbuilt
    torch.save(payload, folder / "big.pt")
    cases["config_larger_than_tensors"] = (folder / "big.pt", CHECKPOINT_WORDS["config_larger_than_tensors"])
    return cases


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[subprocess.CompletedProcess[str], Path | None]]:
    """Run every bad input through the CLI once (concurrently); key -> (process result, out dir or None)."""
    tmp = tmp_path_factory.mktemp("bad_inputs")
    jobs: dict[str, tuple[tuple[str, ...], Path | None]] = {}
    for name, _field, _words, run in SCENARIO_CASES:
        jobs[f"check:{name}"] = (("check", str(CORPUS / name)), None)
        if run:
            out = tmp / f"out_{name}"
            jobs[f"run:{name}"] = (("run", str(CORPUS / name), "--controller", "tracking", "--out", str(out)), out)
    for rel, _field, _words in PATH_CASES:
        jobs[f"check:{rel}"] = (("check", str(HERE / rel)), None)
        out = tmp / f"out_path_{Path(rel).name}"
        jobs[f"run:{rel}"] = (("run", str(HERE / rel), "--controller", "tracking", "--out", str(out)), out)
    for key, args, _words in ARG_CASES:
        out = tmp / f"out_arg_{key}"
        jobs[f"arg:{key}"] = ((*args, "--out", str(out)), out)
    text_pt = tmp / "text.pt"
    text_pt.write_text("not a checkpoint\n")
    out = tmp / "out_batch_text_policy"
    jobs["arg:batch_text_policy"] = (("batch", "oval_empty", "--controllers", "fusion", "--policy", str(text_pt),
                                      "--out", str(out)), out)
    jobs["arg:train_out_dev_null"] = (("train", "--steps", "5", "--out", "/dev/null"), None)
    ckpt = tmp / "ckpt"
    ckpt.mkdir()
    for key, (path, _words) in _make_checkpoints(ckpt).items():
        out = tmp / f"out_ckpt_{key}"
        jobs[f"ckpt:{key}"] = (("run", "paper_a_empty_curve", "--controller", "ddpg", "--policy", str(path),
                                "--out", str(out)), out)
    with ThreadPoolExecutor(max_workers=4) as pool:
        futures = {k: pool.submit(_cli, *args) for k, (args, _) in jobs.items()}
        return {k: (f.result(), jobs[k][1]) for k, f in futures.items()}


def _assert_one_line_error(res: subprocess.CompletedProcess[str], must: tuple[str, ...]) -> str:
    assert "Traceback" not in res.stderr, res.stderr
    assert res.returncode == 2, (res.returncode, res.stderr)
    lines = res.stderr.splitlines()
    assert len(lines) == 1, res.stderr
    line = lines[0]
    assert line.startswith("cosim: error: ")
    for word in must:
        assert word in line, f"{word!r} not in {line!r}"
    return line


def _assert_nothing_written(out: Path | None) -> None:
    assert out is not None
    assert not out.exists() or not any(out.iterdir()), sorted(out.iterdir())


@pytest.mark.parametrize(("name", "field", "words", "run"), SCENARIO_CASES, ids=[c[0] for c in SCENARIO_CASES])
def test_bad_scenario_is_one_clear_line(results: dict, name: str, field: str, words: tuple[str, ...],
                                        run: bool) -> None:
    path = str(CORPUS / name)
    line = _assert_one_line_error(results[f"check:{name}"][0], (*words,))
    # "file: field: reason" in that order
    assert line.startswith(f"cosim: error: {path}: {field}: "), line
    if run:
        res, out = results[f"run:{name}"]
        assert _assert_one_line_error(res, words) == line  # the same message from `run`
        _assert_nothing_written(out)


@pytest.mark.parametrize(("rel", "field", "words"), PATH_CASES, ids=[c[0] for c in PATH_CASES])
def test_bad_path_is_one_clear_line(results: dict, rel: str, field: str, words: tuple[str, ...]) -> None:
    for cmd in ("check", "run"):
        res, out = results[f"{cmd}:{rel}"]
        line = _assert_one_line_error(res, words)
        assert line.startswith(f"cosim: error: {HERE / rel}: {field}: "), line
        if cmd == "run":
            _assert_nothing_written(out)


@pytest.mark.parametrize(("key", "args", "words"), ARG_CASES, ids=[c[0] for c in ARG_CASES])
def test_bad_argument_is_one_line_before_any_work(results: dict, key: str, args: tuple[str, ...],
                                                  words: tuple[str, ...]) -> None:
    res, out = results[f"arg:{key}"]
    _assert_one_line_error(res, words)
    _assert_nothing_written(out)


def test_batch_refuses_an_unusable_policy_up_front(results: dict) -> None:
    """Not one failed run per job: the checkpoint is refused before the batch starts."""
    res, out = results["arg:batch_text_policy"]
    _assert_one_line_error(res, ("text.pt", "not a PyTorch checkpoint"))
    _assert_nothing_written(out)


def test_train_into_a_file_is_refused(results: dict) -> None:
    res, _ = results["arg:train_out_dev_null"]
    _assert_one_line_error(res, ("/dev/null", "cannot be written"))


CHECKPOINT_CASES = list(CHECKPOINT_WORDS)


@pytest.mark.parametrize("key", CHECKPOINT_CASES)
def test_bad_checkpoint_is_refused_before_sumo(results: dict, key: str) -> None:
    words = CHECKPOINT_WORDS[key]
    res, out = results[f"ckpt:{key}"]
    line = _assert_one_line_error(res, words)
    assert ".pt" in line or key == "directory"  # names the checkpoint file
    assert len(line) < 400, line
    assert res.stdout == ""  # no summary printed: SUMO never ran
    _assert_nothing_written(out)


def test_corpus_is_complete() -> None:
    """Every corpus scenario is in the table (and at least 25 bad inputs are tried in all)."""
    listed = {c[0] for c in SCENARIO_CASES}
    on_disk = {p.name for p in CORPUS.glob("*.toml")}
    assert on_disk == listed
    assert len(SCENARIO_CASES) + len(PATH_CASES) + len(CHECKPOINT_CASES) + len(ARG_CASES) >= 100


def test_a_good_scenario_on_the_corpus_net_runs(tmp_path: Path) -> None:
    """The corpus's user net is fine itself: with its real loop it checks and runs (so errors above are the file's)."""
    scn = tmp_path / "square_ok.toml"
    net = CORPUS / "nets" / "square.net.xml"
    scn.write_text(f'track = "{net}"\nloop_edges = ["e", "n", "w", "s"]\nduration_s = 1.0\n[ego]\nstart_s_m = 50.0\n'
                   '[traffic]\ncount = 3\n')
    res = _cli("check", str(scn))
    assert res.returncode == 0, res.stderr
    assert "ok: square_ok (track square" in res.stdout
    out = tmp_path / "out"
    res = _cli("run", str(scn), "--controller", "tracking", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert (out / "trace.parquet").is_file()


def test_a_bad_user_preset_is_one_line_naming_the_file_and_field(tmp_path: Path) -> None:
    """A preset found through COSIM_PRESETS breaks the import that registers the presets: still one line."""
    preset = tmp_path / "my_safe.toml"
    preset.write_text('name = "my_safe"\n[params]\noff_axis_policy_steer = 2.0\n')
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "run", "oval_empty", "--controller", "my_safe",
                           "--duration", "5", "--out", str(tmp_path / "out")], capture_output=True, text=True,
                          env={**os.environ, "COSIM_PRESETS": str(tmp_path)}, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.startswith(f"cosim: error: {preset}: params:"), proc.stderr
    assert "off_axis_policy_steer" in proc.stderr and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and not (tmp_path / "out").exists()


# ------------------------------------------------------------------------------- third round (issue 25)
# Each case runs in a folder of its own (the current folder of the CLI), laid out from its files; ``{d}`` in
# an argument is that folder. Every case must end in one line "cosim: error: ...", exit status 2, leave
# ``{d}/out`` empty and never run the folder's helper.py (which writes PWNED when imported or called).
HELPER = ('from pathlib import Path\nPath("PWNED").write_text("imported")\n'
          'def make(ctx):\n    Path("PWNED").write_text("called")\n'
          '    from cosim.registry import SumoDriver\n    return SumoDriver()\n'
          'def interact(*a):\n    Path("PWNED").write_text("called")\n')
OVAL = str(ROOT / "sumo_scenarios" / "scenarios" / "oval_empty.toml")


def _suite(controllers: str, extra: str = "", scenarios: str = f'["{OVAL}"]') -> str:
    return f'scenarios = {scenarios}\ncontrollers = {controllers}\nseeds = [0]\nduration_s = 1.0\n{extra}'


def _found(key: str) -> str:
    return (f'track = "oval"\nduration_s = 1.0\nseed = 0\n[traffic]\ncount = 0\n[bounds."{key}"]\n'
            'max_collisions = 0\n')


# (id, class, files, arguments, words of the one-line error)
WorkspaceCase = tuple[str, str, dict[str, str], tuple[str, ...], tuple[str, ...]]
SECURITY_CASES: list[WorkspaceCase] = [
    ("suite_module_factory", "security", {"helper.py": HELPER, "s.toml": _suite('["helper:make"]')},
     ("batch", "s.toml", "--out", "{d}/out"), ("s.toml", "controllers[0]", "'helper:make'", "imports code")),
    ("suite_code_interact", "security", {"helper.py": HELPER, "s.toml": _suite('["code:interact"]')},
     ("batch", "s.toml", "--out", "{d}/out"), ("s.toml", "controllers[0]", "'code:interact'", "command-line")),
    ("suite_second_controller", "security",
     {"helper.py": HELPER, "s.toml": _suite('["tracking", "helper:interact"]')},
     ("batch", "s.toml", "--out", "{d}/out"), ("controllers[1]", "'helper:interact'")),
    ("suite_overridden_still_data", "security", {"helper.py": HELPER, "s.toml": _suite('["helper:make"]')},
     ("batch", "s.toml", "--controllers", "tracking", "--out", "{d}/out"), ("s.toml", "controllers[0]")),
    ("suite_stdlib_factory", "security", {"s.toml": _suite('["os:getcwd"]')},
     ("batch", "s.toml", "--out", "{d}/out"), ("'os:getcwd'", "imports code")),
    ("found_bounds_key", "security", {"helper.py": HELPER, "found/a.toml": _found("helper:make")},
     ("batch", "found", "--out", "{d}/out"), ("a.toml", "bounds", "'helper:make'", "imports code")),
    ("found_bounds_key_second_file", "security",
     {"helper.py": HELPER, "found/a.toml": _found("tracking"), "found/b.toml": _found("helper:interact")},
     ("batch", "found", "--out", "{d}/out"), ("b.toml", "bounds", "'helper:interact'")),
    ("found_bounds_unknown_name", "security", {"found/a.toml": _found("not_installed")},
     ("batch", "found", "--out", "{d}/out"), ("a.toml", "bounds.not_installed", "unknown controller")),
    ("tune_suite_module_factory", "security", {"helper.py": HELPER, "s.toml": _suite('["helper:make"]')},
     ("tune", "s.toml", "--trials", "1", "--out", "{d}/out"), ("s.toml", "controllers[0]", "imports code")),
    ("tune_validate_module_factory", "security",
     {"helper.py": HELPER, "s.toml": _suite('["tracking"]'), "v.toml": _suite('["helper:make"]')},
     ("tune", "s.toml", "--validate", "v.toml", "--trials", "1", "--out", "{d}/out"), ("v.toml", "controllers[0]")),
    ("suite_sweep_with_module_factory", "security",
     {"helper.py": HELPER, "s.toml": _suite('["helper:make"]', '[sweep]\n"ego.speed_mps" = [1, 2]\n')},
     ("batch", "s.toml", "--out", "{d}/out"), ("controllers[0]", "imports code")),
]
S_VARIED = str(ROOT / "sumo_scenarios" / "scenarios" / "ext_cut_in_varied.toml")
NOT_SQLITE = "this is not a database\n"
NAME_CASES: list[WorkspaceCase] = [
    ("tune_name_escapes", "names", {}, ("tune", "smoke", "--name", "../../x", "--out", "{d}/out"),
     ("--name", "'../../x' is not a controller name")),
    ("tune_name_slash", "names", {}, ("tune", "smoke", "--name", "a/b", "--out", "{d}/out"), ("--name", "'a/b'")),
    ("tune_name_builtin", "names", {}, ("tune", "smoke", "--name", "fusion", "--out", "{d}/out"),
     ("--name", "'fusion' is a built-in controller")),
    ("tune_name_builtin_sumo", "names", {}, ("tune", "smoke", "--name", "sumo", "--out", "{d}/out"),
     ("'sumo' is a built-in",)),
    ("tune_name_empty", "names", {}, ("tune", "smoke", "--name", "", "--out", "{d}/out"), ("--name", "''")),
    ("tune_name_trial", "names", {}, ("tune", "smoke", "--name", "tune_trial_3", "--out", "{d}/out"),
     ("--name", "tune_trial_N")),
]
SIZE_CASES: list[WorkspaceCase] = [
    ("sweep_100k_points", "sizes", {"s.toml": _suite('["tracking"]', '[sweep]\n' + "".join(
        f'"ego.{k}" = [{", ".join(str(v) for v in range(18))}]\n' for k in ("speed_mps", "start_s_m", "lateral_offset_m",
                                                                          "target_speed_mps")))},
     ("batch", "s.toml", "--out", "{d}/out"), ("s.toml", "sweep", "104976 grid points", "more than 10000")),
    ("sweep_1e8_points", "sizes", {"s.toml": _suite('["tracking"]', '[sweep]\n' + "".join(
        f'"vehicles.v{i}.speed_mps" = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n' for i in range(8)))},
     ("batch", "s.toml", "--out", "{d}/out"), ("sweep", "100000000 grid points")),
    ("sweep_runs_over_cap", "sizes", {"s.toml": _suite('["tracking", "sumo"]', '[sweep]\n"ego.speed_mps" = ['
                                                       + ", ".join(str(v) for v in range(10)) + "]\n").replace(
        "seeds = [0]", 'seeds = "0-9999"')},
     ("batch", "s.toml", "--out", "{d}/out"), ("sweep", "200000 runs", "more than 100000")),
    ("batch_runs_over_cap", "sizes", {}, ("batch", "oval_empty", "oval_traffic30", "--controllers",
                                         "tracking,sumo,fusion,ddpg,apf_tracking,fusion_safe", "--seeds", "0-9999",
                                         "--out", "{d}/out"), ("runs", "more than 100000")),
    ("search_budget_huge", "sizes", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "1e12",
                                        "--out", "{d}/out"), ("--budget", "an integer")),
    ("search_budget_over_cap", "sizes", {}, ("search", S_VARIED, "--controller", "tracking", "--budget",
                                            "100000000", "--out", "{d}/out"), ("--budget", "[1, 100000]")),
    ("search_workers_huge", "sizes", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                         "--workers", "100000", "--out", "{d}/out"), ("--workers", "[1, 256]")),
    ("tune_trials_huge", "sizes", {}, ("tune", "smoke", "--trials", "99999999", "--out", "{d}/out"),
     ("--trials", "[1, 10000]")),
    ("tune_workers_zero", "sizes", {}, ("tune", "smoke", "--workers", "0", "--out", "{d}/out"), ("--workers",)),
    ("run_timeout_negative", "sizes", {}, ("run", "oval_empty", "--timeout", "-1", "--out", "{d}/out"),
     ("--timeout", "must be in [0, 1e+08]")),
    ("run_timeout_nan", "sizes", {}, ("run", "oval_empty", "--timeout", "nan", "--out", "{d}/out"),
     ("--timeout", "finite")),
]
NONFINITE_CASES: list[WorkspaceCase] = [
    ("search_threshold_nan", "nonfinite", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                              "--objective", "min_ttc", "--threshold", "nan", "--out", "{d}/out"),
     ("--threshold", "finite")),
    ("search_threshold_inf", "nonfinite", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                              "--threshold", "inf", "--out", "{d}/out"), ("--threshold", "finite")),
    ("search_threshold_negative", "nonfinite", {}, ("search", S_VARIED, "--controller", "tracking", "--budget",
                                                   "2", "--threshold", "-1", "--out", "{d}/out"),
     ("--threshold", "> 0")),
    ("search_duration_nan", "nonfinite", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                             "--duration", "nan", "--out", "{d}/out"), ("--duration", "finite")),
    ("tune_duration_inf", "nonfinite", {}, ("tune", "smoke", "--duration", "inf", "--out", "{d}/out"),
     ("--duration", "finite")),
]
TRACEBACK_CASES: list[WorkspaceCase] = [
    ("freeze_negative_seed", "traceback", {}, ("freeze", "oval_empty", "--seed", "-5"), ("--seed", "[0, 2147483647]")),
    ("freeze_out_folder", "traceback", {}, ("freeze", "oval_empty", "--seed", "1", "--out", "{d}"),
     ("is a directory",)),
    ("freeze_out_dev_full", "traceback", {}, ("freeze", "oval_empty", "--seed", "1", "--out", "/dev/full"),
     ("/dev/full", "not a regular file")),
    ("freeze_out_dev_null", "traceback", {}, ("freeze", "oval_empty", "--seed", "1", "--out", "/dev/null"),
     ("/dev/null", "not a regular file")),
    ("search_resume_corrupt", "traceback", {"out/study.db": NOT_SQLITE},
     ("search", S_VARIED, "--controller", "tracking", "--budget", "2", "--resume", "--out", "{d}/out"),
     ("study.db", "not an SQLite file")),
    ("tune_resume_corrupt", "traceback", {"out/study.db": NOT_SQLITE},
     ("tune", "smoke", "--trials", "1", "--resume", "--out", "{d}/out"), ("study.db", "not an SQLite file")),
    ("tune_resume_study_folder", "traceback", {"out/study.db/x": "x"},
     ("tune", "smoke", "--trials", "1", "--resume", "--out", "{d}/out"), ("study.db", "is a directory")),
    ("search_negative_seed", "traceback", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                              "--seed", "-3", "--out", "{d}/out"), ("--seed",)),
    ("tune_negative_sampler_seed", "traceback", {}, ("tune", "smoke", "--sampler-seed", "-1", "--out", "{d}/out"),
     ("--sampler-seed",)),
    ("tune_negative_seeds", "traceback", {}, ("tune", "smoke", "--seeds", "-2", "--out", "{d}/out"), ("--seeds",)),
    ("tracks_family_negative_seed", "traceback", {}, ("tracks", "generate", "--family", "--seed", "-5", "--out",
                                                     "{d}/out"), ("--seed", "[0, 2147483647]")),
    ("tracks_seed_huge", "traceback", {}, ("tracks", "generate", "--seed", "99999999999", "--out", "{d}/out"),
     ("--seed",)),
    ("run_factory_raises", "traceback", {"fac.py": "def boom(ctx):\n    raise RuntimeError('no')\n"},
     ("run", "oval_empty", "--controller", "fac:boom", "--out", "{d}/out"), ("its factory raised RuntimeError",)),
    ("run_factory_none", "traceback", {"fac.py": "def nothing(ctx):\n    return None\n"},
     ("run", "oval_empty", "--controller", "fac:nothing", "--out", "{d}/out"), ("returned NoneType",)),
    ("run_factory_no_act", "traceback", {"fac.py": "class C:\n    name = 'c'\n"
                                         "    from cosim.control import Requirements\n    requirements = Requirements()\n"
                                         "    def reset(self, seed=None): pass\ndef noact(ctx):\n    return C()\n"},
     ("run", "oval_empty", "--controller", "fac:noact", "--out", "{d}/out"), ("lacks name, reset or act",)),
    ("run_factory_not_callable", "traceback", {"fac.py": "VALUE = 3\n"},
     ("run", "oval_empty", "--controller", "fac:VALUE", "--out", "{d}/out"), ("not callable",)),
    ("run_duration_too_many_steps", "sizes", {}, ("run", "oval_empty", "--duration", "9000000", "--out", "{d}/out"),
     ("duration_s", "9e+07 steps", "more than 2000000")),
    ("run_duration_below_step", "traceback", {}, ("run", "oval_empty", "--duration", "1e-9", "--out", "{d}/out"),
     ("duration_s", "shorter than one step")),
]
UNCLEAR_CASES: list[WorkspaceCase] = [
    ("sweep_key_with_equals", "unclear", {"s.toml": _suite('["tracking"]', '[sweep]\n"ego.speed_mps=1,ego.start_s_m"'
                                                         ' = [2]\n')},
     ("batch", "s.toml", "--out", "{d}/out"), ("sweep.ego.speed_mps=1,ego.start_s_m", "one field path")),
    ("sweep_key_with_at", "unclear", {"s.toml": _suite('["tracking"]', '[sweep]\n"ego.speed_mps@x" = [2]\n')},
     ("batch", "s.toml", "--out", "{d}/out"), ("one field path",)),
    ("sweep_key_no_section", "unclear", {"s.toml": _suite('["tracking"]', '[sweep]\nspeed = [2]\n')},
     ("batch", "s.toml", "--out", "{d}/out"), ("sweep.speed",)),
    ("search_resume_without_study", "unclear", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                                   "--resume", "--out", "{d}/out"), ("--resume", "no study to resume")),
    ("tune_resume_without_study", "unclear", {}, ("tune", "smoke", "--resume", "--out", "{d}/out"),
     ("--resume", "no study to resume")),
    ("search_resume_unrelated_sqlite", "unclear", {}, ("search", S_VARIED, "--controller", "tracking", "--budget",
                                                      "2", "--resume", "--out", "{d}/out"),
     ("study.db", "without Optuna's tables")),
    ("tune_resume_unrelated_sqlite", "unclear", {}, ("tune", "smoke", "--resume", "--out", "{d}/out"),
     ("study.db", "without Optuna's tables")),
    ("search_over_existing_study", "unclear", {}, ("search", S_VARIED, "--controller", "tracking", "--budget", "2",
                                                  "--out", "{d}/out"), ("holds a study already", "--resume")),
]
# cases whose folder needs more than text files: id -> a function of the case's folder, run before the CLI
SETUP: dict[str, Callable[[Path], None]] = {}


def _unrelated_sqlite(folder: Path) -> None:
    import sqlite3

    (folder / "out").mkdir()
    con = sqlite3.connect(folder / "out" / "study.db")
    con.execute("CREATE TABLE notes (text)")
    con.commit()
    con.close()


for _key in ("search_resume_unrelated_sqlite", "tune_resume_unrelated_sqlite", "search_over_existing_study"):
    SETUP[_key] = _unrelated_sqlite
WORKSPACE_CASES: list[WorkspaceCase] = [*SECURITY_CASES, *NAME_CASES, *SIZE_CASES, *NONFINITE_CASES,
                                        *TRACEBACK_CASES, *UNCLEAR_CASES]


def _lay_out(folder: Path, files: dict[str, str]) -> None:
    for rel, text in files.items():
        path = folder / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)


def _cli_in(folder: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "cosim.cli", *args], capture_output=True, text=True,
                          cwd=folder, timeout=600, check=False, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def workspace_results(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple[subprocess.CompletedProcess[str], Path]]:
    """Every workspace case through the CLI once (concurrently): id -> (process result, its folder)."""
    tmp = tmp_path_factory.mktemp("workspace")
    jobs = {}
    for key, _cls, files, args, _words in WORKSPACE_CASES:
        folder = tmp / key
        folder.mkdir()
        _lay_out(folder, files)
        if key in SETUP:
            SETUP[key](folder)
        jobs[key] = (folder, tuple(a.replace("{d}", str(folder)) for a in args))
    with ThreadPoolExecutor(max_workers=4) as pool:
        futures = {k: pool.submit(_cli_in, folder, *args) for k, (folder, args) in jobs.items()}
        return {k: (f.result(), jobs[k][0]) for k, f in futures.items()}


@pytest.mark.parametrize(("key", "cls", "files", "args", "words"), WORKSPACE_CASES,
                         ids=[f"{c[1]}-{c[0]}" for c in WORKSPACE_CASES])
def test_workspace_case_is_one_clear_line(workspace_results: dict, key: str, cls: str, files: dict, args: tuple,
                                          words: tuple[str, ...]) -> None:
    res, folder = workspace_results[key]
    _assert_one_line_error(res, words)
    assert not (folder / "PWNED").exists(), f"a data file ran code: {(folder / 'PWNED').read_text()}"
    out = folder / "out"
    if key in SETUP or any(f.startswith("out/") for f in files):  # only what the case laid out is there
        assert sorted(p.relative_to(out) for p in out.rglob("*")) == sorted(
            p.relative_to(out) for p in out.rglob("*") if (p.name == "study.db" or p.parent.name == "study.db")), \
            sorted(out.rglob("*"))
    else:
        _assert_nothing_written(out)
    if SETUP.get(key) is _unrelated_sqlite:  # nobody's tables were written into another program's database
        import sqlite3

        con = sqlite3.connect(out / "study.db")
        assert [r[0] for r in con.execute("SELECT name FROM sqlite_master")] == ["notes"]
        con.close()


def test_module_factory_stays_a_command_line_choice(tmp_path: Path) -> None:
    """What the user types still imports their code: `run --controller helper:make` and `batch --controllers`."""
    (tmp_path / "helper.py").write_text(HELPER)
    res = _cli_in(tmp_path, "run", "oval_empty", "--controller", "helper:make", "--duration", "1")
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "PWNED").read_text() == "called"
    (tmp_path / "PWNED").unlink()
    res = _cli_in(tmp_path, "batch", "oval_empty", "--controllers", "helper:make", "--out", str(tmp_path / "b"),
                  "--duration", "1", "--workers", "1", "--no-report", "--no-progress")
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "PWNED").read_text() == "called"


def test_restricted_registry_imports_nothing_it_was_not_given(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """After restrict_imports (what the CLI does), a module:factory string not given imports nothing."""
    from cosim import registry

    (tmp_path / "helper_r3.py").write_text(HELPER)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(registry, "_ALLOWED_SPECS", set())
    with pytest.raises(registry.UnknownController, match="not given on the command line"):
        registry.resolve("helper_r3:make")
    with pytest.raises(registry.UnknownController, match="imports code"):
        registry.check_data_name("helper_r3:make")
    assert "helper_r3" not in sys.modules and not (tmp_path / "PWNED").exists()
    src = registry.ControllerSource("helper_r3", str(tmp_path), "helper_r3:make")  # a command-line job carries it
    src.load()
    assert registry.resolve("helper_r3:make") is not None and (tmp_path / "PWNED").exists()


# ------------------------------------------------------------------ report on damaged batch folders
def _damage(kind: str, d: Path) -> None:
    """Damage a copy ``d`` of a finished two-run batch folder in one way."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    run0 = sorted((d / "runs").iterdir())[0]
    if kind == "summary_garbage":
        (d / "summary.parquet").write_text("garbage\n")
    elif kind == "summary_truncated":
        (d / "summary.parquet").write_bytes((d / "summary.parquet").read_bytes()[:300])
    elif kind == "trace_truncated":
        (run0 / "trace.parquet").write_bytes((run0 / "trace.parquet").read_bytes()[:500])
    elif kind == "run_summary_corrupt":
        (d / "summary.parquet").unlink()  # the report falls back to the runs' own summaries
        (run0 / "summary.parquet").write_bytes(b"PAR1" + b"\0" * 64 + b"PAR1")
    elif kind == "summary_symlink":
        (d / "summary.parquet").unlink()
        (d / "summary.parquet").symlink_to("/etc/hostname")
    elif kind == "plots_is_a_file":
        shutil.rmtree(d / "plots", ignore_errors=True)
        (d / "plots").write_text("not a folder\n")
    elif kind == "report_md_is_a_folder":
        (d / "report.md").unlink()
        (d / "report.md").mkdir()
    elif kind == "trace_bomb":  # 60 million zeros: 0.3 MB on disk, 480 MB in memory
        pq.write_table(pa.table({"x": np.zeros(60_000_000)}), run0 / "trace.parquet", compression="zstd")
    elif kind == "summary_not_a_summary":
        pd.DataFrame({"a": [1, 2]}).to_parquet(d / "summary.parquet")


REPORT_CASES: list[tuple[str, tuple[str, ...]]] = [
    ("summary_garbage", ("summary.parquet", "not a readable Parquet file")),
    ("summary_truncated", ("summary.parquet", "corrupt or truncated")),
    ("trace_truncated", ("trace.parquet", "not a readable Parquet file")),
    ("run_summary_corrupt", ("summary.parquet", "not a readable Parquet file")),
    ("summary_symlink", ("summary.parquet", "is a symlink")),
    ("plots_is_a_file", ("plots", "cannot be written")),
    ("report_md_is_a_folder", ("report.md", "is a directory")),
    ("trace_bomb", ("trace.parquet", "60000000 rows", "more than the reader's bound")),
    ("summary_not_a_summary", ("not a batch summary",)),
]


@pytest.fixture(scope="module")
def small_batch(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished batch of two short runs (the real CLI), copied by the tests that damage it."""
    out = tmp_path_factory.mktemp("small_batch") / "b"
    res = _cli("batch", "oval_empty", "--controllers", "tracking", "--seeds", "0-1", "--duration", "2",
               "--workers", "1", "--no-progress", "--out", str(out))
    assert res.returncode == 0, res.stderr
    return out


@pytest.fixture(scope="module")
def report_results(small_batch: Path, tmp_path_factory: pytest.TempPathFactory) -> dict:
    tmp = tmp_path_factory.mktemp("reports")
    folders = {}
    for kind, _words in REPORT_CASES:
        d = tmp / kind
        shutil.copytree(small_batch, d, symlinks=True)
        _damage(kind, d)
        folders[kind] = d
    with ThreadPoolExecutor(max_workers=4) as pool:
        futures = {k: pool.submit(_cli, "report", str(d)) for k, d in folders.items()}
        return {k: f.result() for k, f in futures.items()}


@pytest.mark.parametrize(("kind", "words"), REPORT_CASES, ids=[c[0] for c in REPORT_CASES])
def test_report_on_a_damaged_folder_is_one_line(report_results: dict, kind: str, words: tuple[str, ...]) -> None:
    _assert_one_line_error(report_results[kind], words)


def test_report_counts_a_run_listed_twice_once_and_survives_inf(small_batch: Path, tmp_path: Path) -> None:
    d = tmp_path / "b"
    shutil.copytree(small_batch, d)
    s = pd.read_parquet(d / "summary.parquet")
    s["lat_dev_max_m"] = [math.inf, -math.inf]
    pd.concat([s, s], ignore_index=True).to_parquet(d / "summary.parquet")
    res = _cli("report", str(d))
    assert res.returncode == 0, res.stderr
    by = pd.read_csv(d / "by_scenario.csv")
    assert by["runs"].tolist() == [2]  # not 4
    assert "2 runs: ok 2" in (d / "report.md").read_text()


# ------------------------------------------------------------------ non-finite commands are never ok
NAN_HELPER = ("from cosim.control import Command, Requirements\n"
              "class Bad:\n    name = 'bad'\n    requirements = Requirements()\n"
              "    def __init__(self, steer, accel, after):\n        self.steer, self.accel, self.after, self.n = steer, accel, after, 0\n"
              "    def reset(self, seed=None):\n        self.n = 0\n"
              "    def act(self, sensors):\n        self.n += 1\n"
              "        return Command(self.steer, self.accel, {}) if self.n > self.after else Command(0.0, 0.1, {})\n"
              "def nan_steer(ctx):\n    return Bad(float('nan'), 0.0, 5)\n"
              "def inf_accel(ctx):\n    return Bad(0.0, float('inf'), 0)\n"
              "def no_command(ctx):\n    b = Bad(0.0, 0.0, 0)\n    b.act = lambda s: None\n    return b\n")


@pytest.mark.parametrize(("factory", "words"), [("nan_steer", ("step 5", "steer = nan")),
                                                 ("inf_accel", ("step 0", "accel = inf")),
                                                 ("no_command", ("NoneType, not a cosim.control.Command",))])
def test_run_with_a_non_finite_command_is_invalid(tmp_path: Path, factory: str, words: tuple[str, ...]) -> None:
    (tmp_path / "bad.py").write_text(NAN_HELPER)
    res = _cli_in(tmp_path, "run", "oval_empty", "--controller", f"bad:{factory}", "--duration", "3",
                  "--out", str(tmp_path / "out"))
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    line = res.stderr.strip().splitlines()[-1]
    assert line.startswith("cosim: error: --controller: ") and "status invalid" in line, line
    assert all(w in line for w in words), line
    s = pd.read_parquet(tmp_path / "out" / "summary.parquet").iloc[0]
    assert s["status"] == "invalid" and all(w in s["error"] for w in words)
    assert int(s["steps"]) == len(pd.read_parquet(tmp_path / "out" / "trace.parquet"))  # the steps before it


def test_batch_records_non_finite_commands_as_invalid(tmp_path: Path) -> None:
    (tmp_path / "bad.py").write_text(NAN_HELPER)
    out = tmp_path / "out"
    res = _cli_in(tmp_path, "batch", "oval_empty", "--controllers", "bad:nan_steer,tracking", "--duration", "2",
                  "--workers", "1", "--no-progress", "--out", str(out))
    assert res.returncode == 1, res.stderr
    assert "1 run(s) invalid" in res.stderr and "Traceback" not in res.stderr, res.stderr
    s = pd.read_parquet(out / "summary.parquet").set_index("controller")
    assert s.loc["bad:nan_steer", "status"] == "invalid" and "steer = nan" in s.loc["bad:nan_steer", "error"]
    assert s.loc["tracking", "status"] == "ok"
    by = pd.read_csv(out / "by_scenario.csv").set_index("controller")
    means = [c for c in by.columns if c.endswith("_mean")]
    assert by.loc["bad:nan_steer", "invalid_runs"] == 1 and by.loc["bad:nan_steer", means].isna().all()
    assert by.loc["tracking", means].notna().any()
    res = _cli_in(tmp_path, "batch", "oval_empty", "--controllers", "bad:nan_steer,tracking", "--duration", "2",
                  "--workers", "1", "--no-progress", "--out", str(out), "--resume")
    assert "rerunning" not in res.stderr  # an invalid run is deterministic: kept


def test_a_controller_whose_act_raises_is_an_error_run(tmp_path: Path) -> None:
    (tmp_path / "bad.py").write_text(NAN_HELPER + "def raises(ctx):\n    b = Bad(0.0, 0.0, 0)\n"
                                     "    def act(s):\n        raise ValueError('bad sensor')\n    b.act = act\n    return b\n")
    res = _cli_in(tmp_path, "run", "oval_empty", "--controller", "bad:raises", "--duration", "1",
                  "--out", str(tmp_path / "out"))
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert res.stderr.strip().splitlines()[-1].startswith("cosim: error: --controller: step 0: the controller "
                                                          "'bad:raises' raised ValueError: bad sensor")
    assert pd.read_parquet(tmp_path / "out" / "summary.parquet").iloc[0]["status"] == "error"


def test_a_factory_that_raises_is_an_error_run_in_a_batch(tmp_path: Path) -> None:
    (tmp_path / "fac.py").write_text("def boom(ctx):\n    raise RuntimeError('no such thing')\n")
    out = tmp_path / "out"
    res = _cli_in(tmp_path, "batch", "oval_empty", "--controllers", "fac:boom", "--duration", "1", "--workers", "1",
                  "--no-progress", "--out", str(out))
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    s = pd.read_parquet(out / "summary.parquet").iloc[0]
    assert s["status"] == "error" and "its factory raised RuntimeError: no such thing" in s["error"]


def test_run_timeout_stops_a_controller_that_hangs(tmp_path: Path) -> None:
    (tmp_path / "slow.py").write_text(NAN_HELPER + "import time\ndef hang(ctx):\n    b = Bad(0.0, 0.0, 0)\n"
                                      "    b.act = lambda s: time.sleep(3600)\n    return b\n")
    res = _cli_in(tmp_path, "run", "oval_empty", "--controller", "slow:hang", "--timeout", "2",
                  "--out", str(tmp_path / "out"))
    assert res.returncode == 1 and "Traceback" not in res.stderr, res.stderr
    assert res.stderr.strip().splitlines()[-1].startswith("cosim: error: --timeout: the run did not finish within 2 s")
    assert not any((tmp_path / "out").iterdir())


# ------------------------------------------------------------------ names used as paths
def test_controllers_agreeing_in_60_characters_get_their_own_run_folders(tmp_path: Path) -> None:
    long = "a_module_whose_name_is_long_enough_to_fill_the_sixty_characters_of_a_slug"
    (tmp_path / f"{long}.py").write_text("from cosim.registry import SumoDriver\n"
                                         "def make_one(ctx):\n    return SumoDriver()\n"
                                         "def make_two(ctx):\n    return SumoDriver()\n")
    names = f"{long}:make_one,{long}:make_two"
    out = tmp_path / "out"
    res = _cli_in(tmp_path, "batch", "oval_empty", "--controllers", names, "--duration", "1", "--workers", "1",
                  "--no-progress", "--out", str(out))
    assert res.returncode == 0, res.stderr
    assert len(list((out / "runs").iterdir())) == 2
    s = pd.read_parquet(out / "summary.parquet")
    assert sorted(s["controller"]) == sorted(names.split(",")) and s["run_id"].nunique() == 2


def test_run_ids_of_names_that_fit_are_kept() -> None:
    from cosim.batch import Job

    assert Job("oval_empty", "tracking", 3).run_id.endswith("__tracking__s3")  # as earlier versions named them
    a, b = Job("oval_empty", "x" * 70 + ":a", 0).run_id, Job("oval_empty", "x" * 70 + ":b", 0).run_id
    c = Job("oval_empty", "x" * 70 + "_a", 0).run_id
    assert len({a, b, c}) == 3 and all(len(i) < 160 for i in (a, b, c))


def test_a_preset_cannot_shadow_a_built_in(tmp_path: Path) -> None:
    (tmp_path / "fusion.toml").write_text('name = "fusion"\n[params]\n')
    proc = subprocess.run([sys.executable, "-m", "cosim.cli", "run", "oval_empty", "--controller", "fusion",
                           "--duration", "1", "--out", str(tmp_path / "out")], capture_output=True, text=True,
                          env={**os.environ, "COSIM_PRESETS": str(tmp_path)}, timeout=120, check=False)
    _assert_one_line_error(proc, (str(tmp_path / "fusion.toml"), "name", "'fusion' is a built-in controller"))
    assert not (tmp_path / "out").exists()


def test_a_second_batch_with_other_seeds_says_what_it_leaves_out(tmp_path: Path) -> None:
    out = tmp_path / "out"
    args = ("batch", "oval_empty", "--controllers", "tracking", "--duration", "1", "--workers", "1", "--no-progress",
            "--no-report", "--out", str(out))
    assert _cli(*args, "--seeds", "0").returncode == 0
    res = _cli(*args, "--seeds", "1")
    assert res.returncode == 0, res.stderr
    assert "1 run folder(s)" in res.stderr and "of another batch" in res.stderr and "__s0" in res.stderr
    assert _cli("report", str(out)).returncode == 0
    assert "Not in this report: 1 run folder(s)" in (out / "report.md").read_text()
