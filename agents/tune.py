"""``cosim tune``: calibrate ``fusion_safe``'s weights and safety parameters with Optuna over a suite.

One trial = one parameter set (a preset file ``DIR/trials/trial_N.toml``) run as a batch over the training
suite's scenarios and seeds (worker processes, crash isolation: :func:`cosim.batch.run_batch`). Its cost,
minimised (per run, means over the suite)::

    cost = 100 * collisions + 50 * off-road events + 5 * impact speed [m/s] - mean speed [m/s]

(impact speed: the relative speed at each collision's first contact, summed per run). The study lives in
``DIR/study.db`` (SQLite, Optuna's RDB storage; TPE sampler with a fixed seed), so an interrupted tuning
resumes with ``--resume`` and optuna-dashboard can show it. At the end the best trial is written as a
named preset, ``DIR/NAME.toml`` (default ``fusion_safe_tuned``), which :mod:`agents.safe_controllers`
registers as a controller when it is in ``agents/presets/`` or named by ``$COSIM_PRESETS``; the preset is a
function of the study alone (:func:`preset_from_study`). Then the tuned preset, ``fusion_safe`` with its
defaults and the paper's ``fusion`` run on the training suite and on the validation suite (which tuning
never saw), and ``DIR/report.md`` compares them.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
from dataclasses import asdict, fields, replace
from pathlib import Path
from typing import Any

import pandas as pd

from agents.safe_controllers import (
    DEFAULT_SAFETY,
    SafetyParams,
    params_from_dict,
    params_to_toml,
    register_presets,
)
from cosim import cliargs, plugins
from cosim.batch import Job, make_jobs, run_batch
from cosim.io import write_atomic
from cosim.runner import write_parquet_atomic
from cosim.suites import load_suite, parse_seeds

STUDY_NAME = "fusion_safe"
MAX_TRIALS = 10_000  # trials of one study (each a batch of the training suite)
COST_WEIGHTS = {"collisions": 100.0, "offroad_events": 50.0, "impact_speed_mps": 5.0, "speed_mean_mps": -1.0}

# the search space: name -> (low, high); the three fusion weights are sampled as raw shares and normalised
SPACE: dict[str, tuple[float, float]] = {
    "w_policy": (0.05, 1.0),
    "w_apf": (0.05, 1.0),
    "w_tracking": (0.05, 1.0),
    "beta_extra": (0.0, 0.5),
    "ttc_warn_s": (2.5, 6.0),
    "idm_T_s": (0.8, 2.0),
    "idm_s0_m": (1.5, 4.0),
    "idm_b": (2.0, 4.0),
    "rss_a_bmin": (4.0, 8.0),
    "cbf_gamma": (0.5, 3.0),
    "lat_margin_m": (0.2, 0.8),
    "lane_gain_mps2": (0.1, 1.0),
    "lat_share": (0.5, 0.85),
    "a_brake_mps2": (2.0, 5.0),
}


def params_from_trial(values: dict[str, float], base: SafetyParams = DEFAULT_SAFETY) -> SafetyParams:
    """SafetyParams from a trial's sampled values (see :data:`SPACE`)."""
    w = values["w_policy"] + values["w_apf"] + values["w_tracking"]
    alpha, beta = values["w_policy"] / w, values["w_apf"] / w
    lam = 1.0 - alpha - beta
    plain = {k: values[k] for k in SPACE if k in {f.name for f in fields(SafetyParams)}}
    profile = replace(base.profile, lat_share=values["lat_share"], a_brake_mps2=values["a_brake_mps2"])
    return replace(base, alpha=alpha, beta=beta, lam=max(lam, 0.0), beta_max=min(1.0, beta + values["beta_extra"]),
                   profile=profile, **plain)


def defaults_as_trial(p: SafetyParams = DEFAULT_SAFETY) -> dict[str, float]:
    """The sampled values that give ``p`` back through :func:`params_from_trial`."""
    values = {k: float(getattr(p, k)) for k in SPACE if hasattr(p, k)}
    values.update(w_policy=p.alpha, w_apf=p.beta, w_tracking=p.lam, beta_extra=p.beta_max - p.beta,
                  lat_share=p.profile.lat_share, a_brake_mps2=p.profile.a_brake_mps2)
    return values


def score(summary: pd.DataFrame) -> dict[str, float]:
    """Per-run means of the cost's terms and the cost itself (failed runs count as one collision).

    ``impact_speed_mps``: the sum of a run's impact speeds (summary column ``impact_speed_sum_mps``).
    """
    s = summary.copy()
    failed = s["status"].isin(["failed", "error", "invalid"])
    s["impact_speed_mps"] = s["impact_speed_sum_mps"] if "impact_speed_sum_mps" in s else 0.0
    s.loc[failed, "collisions"] = s.loc[failed, "collisions"].fillna(0).clip(lower=1)
    terms = {k: float(pd.to_numeric(s[k], errors="coerce").fillna(0.0).mean()) for k in COST_WEIGHTS}
    terms["cost"] = sum(COST_WEIGHTS[k] * v for k, v in terms.items())
    return terms


def _jobs(suite: str, controllers: list[str], seeds: list[int] | None, duration_s: float | None) -> list[Job]:
    s = load_suite(suite)
    return make_jobs(s.scenarios, controllers, seeds or s.seeds,
                     duration_s=duration_s if duration_s is not None else s.duration_s)


def _use_presets(*paths: Path) -> None:
    """Make the preset files visible to this process and to the batch's worker processes."""
    os.environ["COSIM_PRESETS"] = os.pathsep.join(str(p) for p in paths)
    register_presets()


def open_study(out: Path, sampler_seed: int = 0, create: bool = True) -> Any:
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = f"sqlite:///{(out / 'study.db').resolve()}"
    sampler = optuna.samplers.TPESampler(seed=sampler_seed, n_startup_trials=8)
    if create:
        return optuna.create_study(study_name=STUDY_NAME, storage=storage, sampler=sampler, direction="minimize",
                                   load_if_exists=True)
    return optuna.load_study(study_name=STUDY_NAME, storage=storage, sampler=sampler)


LEGACY_BASE = replace(DEFAULT_SAFETY, idm_a_max=1.5)
"""The parameters a study stored without its base was run on (``fusion_safe``'s defaults of that time,
for the parameters :data:`SPACE` does not sample): the shipped ``fusion_safe_tuned`` study."""


def study_base(study: Any) -> SafetyParams:
    """The parameters the study's trials start from (stored as the study's ``base``; else the legacy one)."""
    stored = study.user_attrs.get("base")
    return params_from_dict(stored, "study.db: base") if stored else LEGACY_BASE


def preset_from_study(out: Path, name: str = "fusion_safe_tuned") -> str:
    """The preset file's text for the study's best trial (a function of the stored study alone)."""
    study = open_study(out, create=False)
    best = study.best_trial
    params = params_from_trial(dict(best.params), study_base(study))
    return params_to_toml(name, params, f"fusion_safe tuned by cosim tune (trial {best.number}, cost "
                          f"{best.value:.3f})", {"study": "study.db", "trial": best.number})


def tune(train: str, validate: str | None, trials: int, out: Path, *, seeds: list[int] | None = None,
         workers: int = 1, name: str = "fusion_safe_tuned", duration_s: float | None = None,
         sampler_seed: int = 0, evaluate: bool = True, progress: bool = False) -> Path:
    """Run (or resume) the study to ``trials`` finished trials, write the preset and the report."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "trials").mkdir(exist_ok=True)
    study = open_study(out, sampler_seed)
    import optuna

    if not study.trials:  # the first trial is fusion_safe's defaults: tuning starts from them
        base = asdict(DEFAULT_SAFETY)
        study.set_user_attr("base", base)
        study.enqueue_trial(defaults_as_trial())
    base_params = study_base(study)
    done = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    for t in study.trials:  # a trial interrupted mid-run is re-asked, not left RUNNING
        if t.state == optuna.trial.TrialState.RUNNING:
            study.tell(t.number, state=optuna.trial.TrialState.FAIL)
    while len(done) < trials:
        trial = study.ask({k: optuna.distributions.FloatDistribution(lo, hi) for k, (lo, hi) in SPACE.items()})
        params = params_from_trial(dict(trial.params), base_params)
        tname = f"tune_trial_{trial.number}"
        path = out / "trials" / f"{tname}.toml"
        write_atomic(path, params_to_toml(tname, params, f"cosim tune trial {trial.number}"))
        _use_presets(path)
        jobs = _jobs(train, [tname], seeds, duration_s)
        runs = out / "trial_runs" / str(trial.number)
        summary = run_batch(jobs, runs, workers=workers, progress=progress)
        terms = score(summary)
        kept = summary.copy()
        kept.attrs = {}  # run_batch's timing tables stay out of the file
        write_parquet_atomic(kept, out / "trials" / f"{tname}.summary.parquet")
        shutil.rmtree(runs, ignore_errors=True)  # the traces of a trial are not kept, its summary is
        for k, v in terms.items():
            trial.set_user_attr(k, v)
        study.tell(trial, terms["cost"])
        done.append(trial)
        print(f"tune: trial {trial.number}: cost {terms['cost']:.2f} (collisions {terms['collisions']:.2f}, "
              f"off-road {terms['offroad_events']:.2f}, speed {terms['speed_mean_mps']:.2f} m/s)", file=sys.stderr)
    preset = out / f"{name}.toml"
    if not study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.COMPLETE,)):
        from cosim.scenario import ScenarioError

        raise ScenarioError(out / "study.db", "trials", "no trial has a finite cost (every run failed, errored or "
                            "was invalid): see trials/*.summary.parquet; no preset was written")
    write_atomic(preset, preset_from_study(out, name))
    print(f"tune: best trial {study.best_trial.number}, cost {study.best_value:.3f} -> {preset}", file=sys.stderr)
    if evaluate:
        write_report(out, train, validate, preset, name, seeds, workers, duration_s)
    return preset


def write_report(out: Path, train: str, validate: str | None, preset: Path, name: str,
                 seeds: list[int] | None, workers: int, duration_s: float | None) -> Path:
    """Run the tuned preset, fusion_safe and the paper's fusion on both suites; ``DIR/report.md``."""
    _use_presets(preset)
    ctrls = ["fusion", "fusion_safe", name]
    lines = [f"# cosim tune: {name}", "", f"Preset: `{preset.name}` (from `study.db`). Training suite "
             f"`{train}`; validation suite `{validate or '-'}` (never seen by tuning). Cost per run: "
             + " + ".join(f"{w:g} * {k}" for k, w in COST_WEIGHTS.items()) + ".", ""]
    study = open_study(out, create=False)
    best = study.best_trial
    lines += ["Best trial parameters:", "", "| parameter | value |", "|---|---|"]
    lines += [f"| {k} | {v:.4g} |" for k, v in best.params.items()]
    lines += ["", f"{len(study.trials)} trials; cost of the best {best.value:.3f}.", ""]
    for label, suite in (("training", train), ("validation", validate)):
        if not suite:
            continue
        jobs = _jobs(suite, ctrls, seeds, duration_s)
        d = out / f"eval_{label}"
        summary = run_batch(jobs, d, workers=workers, progress=False)
        batch_report = plugins.report_writer()
        if batch_report is not None:
            batch_report(d)
        rows = []
        for c in ctrls:
            t = score(summary[summary["controller"] == c])
            g = summary[summary["controller"] == c]
            rows.append(f"| {c} | {len(g)} | {t['collisions']:.2f} | {int((g['collisions'] > 0).sum())} | "
                        f"{t['offroad_events']:.2f} | {t['impact_speed_mps']:.2f} | {t['speed_mean_mps']:.2f} | "
                        f"{pd.to_numeric(g['lat_dev_mean_m']).mean():.2f} | {t['cost']:.2f} |")
        lines += [f"## {label} suite `{suite}`", "",
                  "| controller | runs | collisions/run | runs with a collision | off-road/run | impact speed/run "
                  "[m/s] | mean speed [m/s] | mean abs lateral dev [m] | cost |",
                  "|---|---|---|---|---|---|---|---|---|", *rows, "",
                  f"Per scenario: [`eval_{label}/report.md`](eval_{label}/report.md).", ""]
    path = write_atomic(out / "report.md", "\n".join(lines))
    print(f"wrote {path}", file=sys.stderr)
    return path


def check_preset_name(name: str) -> None:
    """``--name`` names the preset file and its controller: a plain file name that no built-in has."""
    from agents.safe_controllers import _PRESET_NAMES
    from cosim.registry import PresetError, check_new_name

    why = check_new_name(name, _PRESET_NAMES)
    if why is not None or name.startswith("tune_trial_"):
        raise PresetError(f"--name: name: {why or 'tune_trial_N names the study trials; choose another name'}")


def cmd_tune(args: argparse.Namespace) -> int:
    from cosim.runner import check_writable
    from cosim.studies import check_study_folder

    check_preset_name(args.name)
    load_suite(args.suite)
    if args.validate:
        load_suite(args.validate)
    out = Path(args.out)
    check_study_folder(out, out / "study.db", resume=args.resume, own=STUDY_NAME)
    check_writable(out)
    seeds = parse_seeds(args.seeds) if args.seeds else None
    tune(args.suite, args.validate, args.trials, out, seeds=seeds, workers=args.workers, name=args.name,
         duration_s=args.duration, sampler_seed=args.sampler_seed, evaluate=not args.no_eval,
         progress=not args.no_progress)
    return 0


def add_tune_command(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("tune", help="calibrate fusion_safe's weights and safety parameters with Optuna",
                       description=__doc__.splitlines()[0])
    p.add_argument("suite", help="training suite")
    p.add_argument("--validate", default=None, help="validation suite (never seen by tuning)")
    p.add_argument("--trials", type=cliargs.count(MAX_TRIALS), default=20,
                   help=f"finished trials to reach, 1-{MAX_TRIALS} (default 20)")
    p.add_argument("--out", type=Path, required=True, help="study folder (study.db, trials/, the preset, report.md)")
    p.add_argument("--seeds", default=None, help="seeds per scenario (default: the suite's)")
    p.add_argument("--workers", type=cliargs.threads, default=1, help="worker processes, 1-256")
    p.add_argument("--name", default="fusion_safe_tuned", help="the preset's (controller's) name")
    p.add_argument("--duration", type=cliargs.duration, default=None, help="override every scenario's duration [s]")
    p.add_argument("--sampler-seed", type=cliargs.seed, default=0, help="the TPE sampler's seed")
    p.add_argument("--resume", action="store_true", help="continue the study in --out")
    p.add_argument("--no-eval", action="store_true", help="write the preset only (no comparison runs)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_tune)


__all__ = ["SPACE", "add_tune_command", "params_from_trial", "preset_from_study", "score", "tune"]
