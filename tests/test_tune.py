"""`cosim tune`: a stored, resumable Optuna study whose best trial is the preset, on real SUMO."""

from __future__ import annotations

from dataclasses import asdict
from pathlib import Path

import pytest

from agents.safe_controllers import DEFAULT_SAFETY, load_preset
from agents.tune import open_study, params_from_trial, preset_from_study, tune
from cosim.cli import main
from cosim.registry import controller_names


@pytest.fixture()
def tiny_suite(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.toml"
    path.write_text('description = "one short scene"\nscenarios = ["paper_c_close_opponent"]\n'
                    'controllers = ["fusion"]\nseeds = "0"\nduration_s = 6.0\n')
    return path


def test_tuned_preset_is_reproducible_from_its_study_and_the_study_resumes(tiny_suite: Path, tmp_path: Path,
                                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("COSIM_PRESETS", raising=False)
    out = tmp_path / "tune"
    preset = tune(str(tiny_suite), None, 2, out, evaluate=False)
    text = preset.read_text()
    # the preset is a function of the stored study alone
    assert preset_from_study(out) == text
    name, _, params = load_preset(preset)
    study = open_study(out, create=False)
    assert name == "fusion_safe_tuned"
    assert params == params_from_trial(study.best_trial.params)
    # the first trial is fusion_safe's defaults
    # (the weights pass through a normalisation: lam = 1 - alpha - beta is 0.4 to within a rounding step)
    first = asdict(params_from_trial(study.trials[0].params))
    assert first.pop("profile") == asdict(DEFAULT_SAFETY.profile)
    assert first == pytest.approx({k: v for k, v in asdict(DEFAULT_SAFETY).items() if k != "profile"}, abs=1e-12)
    first = [(t.number, t.value, dict(t.params)) for t in study.trials]
    assert len(first) == 2 and all(v is not None for _, v, _ in first)
    # resume: one more trial, the first two kept as they were
    tune(str(tiny_suite), None, 3, out, evaluate=False)
    study = open_study(out, create=False)
    assert [(t.number, t.value, dict(t.params)) for t in study.trials][:2] == first
    assert len(study.trials) == 3
    # the preset registers as a controller when named by $COSIM_PRESETS
    monkeypatch.setenv("COSIM_PRESETS", str(preset))
    from agents.safe_controllers import register_presets

    assert "fusion_safe_tuned" in register_presets()
    assert "fusion_safe_tuned" in controller_names()


def test_tune_refuses_to_overwrite_a_study(tiny_suite: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "t"
    out.mkdir()
    (out / "study.db").write_bytes(b"")
    assert main(["tune", str(tiny_suite), "--trials", "1", "--out", str(out)]) == 2
    assert "pass --resume" in capsys.readouterr().err
    assert main(["tune", "no_such_suite", "--trials", "1", "--out", str(tmp_path / "u")]) == 2


def test_the_shipped_preset_is_the_best_trial_of_its_shipped_study(tmp_path: Path) -> None:
    import shutil

    from agents.safe_controllers import PRESET_DIR

    shutil.copy(PRESET_DIR / "fusion_safe_tuned.study.db", tmp_path / "study.db")
    params_of = load_preset(PRESET_DIR / "fusion_safe_tuned.toml")[2]
    assert params_of == load_preset(_write(tmp_path / "again.toml", preset_from_study(tmp_path)))[2]


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path
