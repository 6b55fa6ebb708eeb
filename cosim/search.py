"""``cosim search``: search a scenario's parameter ranges for failures of a controller (falsification).

The search space is the scenario's distributions (:mod:`cosim.variation`): a uniform or a clipped normal
gives its range, an unclipped normal mean +- 4 sd, an integer field an integer range, a choice a categorical
parameter. Optuna proposes the values (TPE, CMA-ES, or random sampling as the baseline), each trial becomes a
plain fixed scenario ``DIR/trials/tNNNNN.toml`` and runs through the batch machinery (:func:`cosim.batch.
run_batch`: worker processes, crash isolation, ``DIR/runs/<run>/{trace,collisions,summary}.parquet``), in
rounds of ``round_size`` trials. The study lives in ``DIR/study.db`` (SQLite: ``--resume`` continues it,
``optuna-dashboard sqlite:///DIR/study.db`` shows it).

Objectives (every one maximised: a higher score is a worse run for the controller):

- ``collision``: the impact speed [m/s] of a run that collides, ``-min_gap_m`` of one that does not (so a
  near miss scores close to 0); failure: at least one collision.
- ``min_ttc``: ``-min_ttc_s``; failure: a time-to-collision below ``threshold`` (1.0 s) or a collision.
- ``min_gap``: ``-min_gap_m``; failure: a gap below ``threshold`` (0.5 m) or a collision.
- ``max_lat_dev``: ``lat_dev_max_m``; failure: beyond ``threshold`` (the half road width).
- ``offroad``: off-road events plus ``lat_dev_max_m`` / half road width; failure: an off-road event or the
  ego lost.

Every failure is written as ``DIR/found/<scenario>_tNNNNN_<controller>.toml``, a plain scenario whose
``[bounds.<controller>]`` states what it broke (so ``cosim batch DIR/found`` runs them as a suite of
regression cases), and ``DIR/report.md`` shows the objective over trials, the failure rate, the failures'
parameters and the closest calls.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from cosim import cliargs
from cosim.batch.job import slug
from cosim.io import atomic_path, write_atomic
from cosim.scenario import ScenarioError
from cosim.studies import check_study_folder
from cosim.variation import Distribution, Value

OBJECTIVES = ("collision", "min_ttc", "min_gap", "max_lat_dev", "offroad")
SAMPLERS = ("tpe", "cmaes", "random")
DEFAULT_THRESHOLDS = {"min_ttc": 1.0, "min_gap": 0.5}  # [s], [m]; max_lat_dev/offroad: the half road width
STUDY_FILE = "study.db"
MAX_BUDGET = 100_000  # runs of one search (each a SUMO episode of seconds to minutes)


@dataclass(frozen=True)
class SearchConfig:
    """One search: what to vary (``scenario``), for whom, how many runs, with which sampler and objective."""

    scenario: str
    controller: str
    budget: int
    out: Path
    sampler: str = "tpe"
    objective: str = "collision"
    workers: int = 1
    resume: bool = False
    seed: int | None = None  # the SUMO seed of every trial (default: the scenario's) and the sampler's seed
    duration_s: float | None = None
    threshold: float | None = None
    round_size: int | None = None  # trials per batch round (default: 4 x workers)
    policy_path: str | None = None
    progress: bool = True


def score(row: dict[str, Any], objective: str, threshold: float) -> tuple[float, bool]:
    """(objective value to maximise, failure?) of one run's summary row."""
    collisions = int(row.get("collisions") or 0)
    gap = float(row.get("min_gap_m", math.nan))
    gap = 200.0 if not math.isfinite(gap) else gap
    if objective == "collision":
        impact = float(row.get("impact_speed_max_mps") or 0.0)
        return (impact if collisions else -gap), collisions > 0
    if objective == "min_ttc":
        ttc = min(float(row.get("min_ttc_s", 1e9)), 1e3)
        return -ttc, ttc < threshold or collisions > 0
    if objective == "min_gap":
        return -gap, gap < threshold or collisions > 0
    lat = float(row.get("lat_dev_max_m") or 0.0)
    if objective == "max_lat_dev":
        return lat, lat > threshold
    off = int(row.get("offroad_events") or 0)
    return off + lat / threshold, off > 0 or row.get("status") == "lost"


def _space(dists: list[Distribution]) -> dict[str, Any]:
    import optuna.distributions as od

    out: dict[str, Any] = {}
    for d in dists:
        if d.kind == "choice":
            out[d.path] = od.CategoricalDistribution(list(d.args))
        elif d.integer:
            lo, hi = d.bounds
            out[d.path] = od.IntDistribution(math.ceil(lo), math.floor(hi))
        else:
            lo, hi = d.bounds
            out[d.path] = od.FloatDistribution(lo, hi) if hi > lo else od.CategoricalDistribution([lo])
    return out


def _sampler(name: str, seed: int) -> Any:
    import optuna

    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed, constant_liar=True, n_startup_trials=10)
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=seed, n_startup_trials=5, warn_independent_sampling=False)
    return optuna.samplers.RandomSampler(seed=seed)


def _bounds_broken(objective: str, threshold: float) -> dict[str, Value]:
    if objective == "max_lat_dev":
        return {"max_lat_dev_m": threshold}
    if objective == "offroad":
        return {"max_offroad_events": 0}
    return {"max_collisions": 0}


def run_search(cfg: SearchConfig) -> pd.DataFrame:
    """Run (or resume) a search; returns one row per finished trial (its parameters and outcome)."""
    from cosim.batch.local import kept_workers

    search = _Search(cfg)
    with kept_workers():  # one set of worker processes serves every round
        search.finish_stale()
        while search.left() > 0:
            search.round()
    return search.write_outputs()


class _Search:
    """One search: its checked inputs, its Optuna study and the rounds of trials run as batches."""

    def __init__(self, cfg: SearchConfig) -> None:
        import optuna

        from cosim.runner import check_writable
        from cosim.scenario import load_scenario, raw_scenario, resolve_scenario_path
        from cosim.suites import check_controllers
        from cosim.tracks import load_track
        from cosim.variation import find_distributions

        if cfg.objective not in OBJECTIVES:
            raise ScenarioError("--objective", "objective", f"unknown {cfg.objective!r}; known: {', '.join(OBJECTIVES)}")
        if cfg.sampler not in SAMPLERS:
            raise ScenarioError("--sampler", "sampler", f"unknown {cfg.sampler!r}; known: {', '.join(SAMPLERS)}")
        if cfg.budget < 1:
            raise ScenarioError("--budget", "budget", f"needs at least 1 run (got {cfg.budget})")
        if cfg.threshold is not None and not (math.isfinite(cfg.threshold) and cfg.threshold > 0):
            raise ScenarioError("--threshold", "threshold", f"must be a finite number > 0 (got {cfg.threshold!r})")
        check_controllers([cfg.controller], source="--controller", field="controller")
        self.cfg = cfg
        self.path = path = resolve_scenario_path(cfg.scenario)
        self.nominal = nominal = load_scenario(path)
        self.raw = raw_scenario(path)
        dists = find_distributions(self.raw, str(path))
        if not dists:
            raise ScenarioError(path, "(distributions)", "nothing to search: the scenario has no distributions")
        track = load_track(nominal.track, nominal.loop_edges)
        self.threshold = cfg.threshold if cfg.threshold is not None else DEFAULT_THRESHOLDS.get(
            cfg.objective, track.width / 2)
        self.seed = nominal.seed if cfg.seed is None else cfg.seed
        self.out = out = Path(cfg.out)
        db = out / STUDY_FILE
        study_name = f"{nominal.name}__{cfg.controller}__{cfg.objective}"
        check_study_folder(out, db, resume=cfg.resume, own=study_name)
        check_writable(out)
        for sub in ("trials", "found"):
            (out / sub).mkdir(exist_ok=True)
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        self.study = study = optuna.create_study(
            study_name=study_name, storage=study_storage(db),
            direction="maximize", sampler=_sampler(cfg.sampler, self.seed), load_if_exists=True,
        )
        study.set_user_attr("scenario", str(path))
        for key in ("controller", "objective", "sampler"):
            study.set_user_attr(key, getattr(cfg, key))
        self.space = _space(dists)
        self.round_size = cfg.round_size or max(4, 4 * cfg.workers)
        self.state = optuna.trial.TrialState

    def trial_file(self, number: int) -> Path:
        return self.out / "trials" / f"t{number:05d}.toml"

    def left(self) -> int:
        """Trials still to run (the budget less those complete or failed)."""
        done = self.study.get_trials(deepcopy=False, states=(self.state.COMPLETE, self.state.FAIL))
        return self.cfg.budget - len(done)

    def finish_stale(self) -> None:
        """A resumed search first finishes the trials an interrupted run had asked but not told."""
        import optuna

        stale = [t for t in self.study.get_trials(deepcopy=False, states=(self.state.RUNNING,))
                 if self.trial_file(t.number).is_file()]
        if stale:
            self.finish([optuna.trial.Trial(self.study, t._trial_id) for t in stale])

    def round(self) -> None:
        """Ask a round of trials, write each one's scenario, run them as one batch and tell the study."""
        import tomli_w

        from cosim.variation import scenario_toml

        cfg, raw, left = self.cfg, self.raw, self.left()
        batch = [self.study.ask(self.space) for _ in range(min(self.round_size, left))]
        for t in batch:
            values = {k: t.params[k] for k in self.space}
            raw_t = dict(raw)
            if cfg.duration_s is not None:  # the found scenario replays the very run
                raw_t["duration_s"] = cfg.duration_s
            raw_t["description"] = (f"search trial {t.number} of {self.nominal.name} for {cfg.controller}: "
                                    + str(raw.get("description", "")))
            write_atomic(self.trial_file(t.number), scenario_toml(
                raw_t, values, self.seed, f"{self.path.name} trial {t.number}", tomli_w.dumps))
        self.finish(batch)
        if cfg.progress:
            n_fail = sum(bool(t.user_attrs.get("failed")) for t in self.study.get_trials(deepcopy=False))
            print(f"search: {cfg.budget - left + len(batch)}/{cfg.budget} runs, {n_fail} failures", file=sys.stderr)

    def finish(self, trials: list[Any]) -> None:
        """Run the trials' scenarios (runs already finished are skipped) and tell the study."""
        from cosim.batch import make_jobs, run_batch, run_dir

        cfg = self.cfg
        files = [str(self.trial_file(t.number)) for t in trials]
        jobs = make_jobs(files, [cfg.controller], [self.seed], duration_s=cfg.duration_s, policy_path=cfg.policy_path)
        summary = run_batch(jobs, self.out, workers=cfg.workers, resume=True, progress=False, note_strays=False)
        rows = {str(r["scenario"]): r for r in summary.to_dict("records")}
        for t, job in zip(trials, jobs, strict=True):
            row = rows.get(job.scenario_name)
            if row is None or row.get("status") in ("failed", "error", "invalid"):
                self.study.tell(t, state=self.state.FAIL)
                continue
            value, failed = score(row, cfg.objective, self.threshold)
            for key in ("collisions", "impact_speed_max_mps", "min_gap_m", "min_ttc_s", "lat_dev_max_m",
                        "offroad_events", "status"):
                v = row.get(key)
                t.set_user_attr(key, v if isinstance(v, str) else float(v))
            t.set_user_attr("failed", bool(failed))
            t.set_user_attr("run", str(run_dir(self.out, job)))
            self.study.tell(t, value)
            if failed:
                self.write_found(t.number, value)

    def write_found(self, number: int, value: float) -> None:
        """``found/NAME_tNNNNN_CONTROLLER.toml``: the trial's scenario with the bounds the controller broke."""
        import tomli_w

        cfg = self.cfg
        found = self.out / "found" / f"{self.nominal.name}_t{number:05d}_{slug(cfg.controller)}.toml"
        text = self.trial_file(number).read_text()
        bounds = tomli_w.dumps({"bounds": {cfg.controller: _bounds_broken(cfg.objective, self.threshold)}})
        if ":" in cfg.controller:  # a data file never names code: the bounds stay a comment for module:factory
            bounds = "".join(f"# {line}\n" for line in bounds.splitlines()) + (
                f"# (run it with: cosim batch FILE --controllers {cfg.controller})\n")
        write_atomic(found, f"# found by cosim search ({cfg.sampler}, objective {cfg.objective}): {cfg.controller} "
                     f"fails here, {cfg.objective} = {value:.3f}\n" + text.split("\n[bounds", 1)[0].rstrip()
                     + "\n\n# what the controller should achieve here (it did not when this was found)\n" + bounds)

    def write_outputs(self) -> pd.DataFrame:
        """``summary.parquet`` of every trial's run, ``trials.csv`` and the search report; the trials frame."""
        from cosim.batch import collect_summary, make_jobs
        from cosim.runner import write_parquet_atomic

        out, cfg = self.out, self.cfg
        trials = trials_frame(self.study)
        all_jobs = make_jobs(sorted(str(p) for p in (out / "trials").glob("t*.toml")), [cfg.controller], [self.seed],
                             duration_s=cfg.duration_s, validate=False)
        write_parquet_atomic(collect_summary(out, all_jobs), out / "summary.parquet")
        with atomic_path(out / "trials.csv") as tmp:
            trials.to_csv(tmp, index=False)
        write_search_report(out, trials, cfg, self.nominal.name, self.threshold)
        return trials


def study_storage(db: Path) -> Any:
    """The study's SQLite storage in write-ahead-log mode with ``synchronous=NORMAL``: a trial's writes are not
    each flushed to disk (a third of the optimizer's time in a search here); a crash of the search loses
    nothing, a power cut at most the last trials' records, which a resumed search runs again."""
    import optuna
    from sqlalchemy import event

    storage = optuna.storages.RDBStorage(f"sqlite:///{db}")

    def on_connect(conn: Any, _record: Any) -> None:
        cur = conn.cursor()
        cur.execute("PRAGMA journal_mode=WAL")
        cur.execute("PRAGMA synchronous=NORMAL")
        cur.close()

    event.listen(storage.engine, "connect", on_connect)
    storage.engine.dispose()  # connections opened while the storage was set up reopen with the settings
    return storage


def trials_frame(study: Any) -> pd.DataFrame:
    """One row per finished trial: number, state, value, ``param.<path>`` and the outcome attributes."""
    rows = []
    for t in study.get_trials(deepcopy=False):
        if t.state.name not in ("COMPLETE", "FAIL"):
            continue
        row: dict[str, Any] = {"trial": t.number, "state": t.state.name, "value": t.value}
        row.update({f"param.{k}": v for k, v in t.params.items()})
        row.update(t.user_attrs)
        rows.append(row)
    df = pd.DataFrame(rows)
    if len(df) and "failed" in df:
        df["failed"] = df["failed"].fillna(False).astype(bool)
    return df.sort_values("trial").reset_index(drop=True) if len(df) else df


def write_search_report(out: Path, trials: pd.DataFrame, cfg: SearchConfig, name: str, threshold: float) -> Path:
    """``DIR/report.md`` with ``DIR/plots/search_objective.png`` and ``search_params.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plots = out / "plots"
    plots.mkdir(exist_ok=True)
    ok = trials[trials["state"] == "COMPLETE"] if len(trials) else trials
    failed = ok[ok["failed"]] if len(ok) and "failed" in ok else ok.iloc[0:0]
    lines = [f"# Search: {name} x {cfg.controller}", "",
             f"Sampler `{cfg.sampler}`, objective `{cfg.objective}` (maximised; failure: "
             f"{'a collision' if cfg.objective == 'collision' else f'threshold {threshold:g}'}), "
             f"{len(trials)} runs ({len(ok)} complete).", ""]
    if len(ok):
        first = int(failed["trial"].min()) + 1 if len(failed) else None
        lines += [f"- failures: **{len(failed)} of {len(ok)}** runs ({100 * len(failed) / len(ok):.1f} %)",
                  f"- first failure after **{first}** runs" if first else "- no failure found",
                  f"- best objective: {ok['value'].max():.3f} (trial {int(ok.loc[ok['value'].idxmax(), 'trial'])})",
                  ""]
        fig, ax = plt.subplots(figsize=(7, 3.2))
        ax.scatter(ok["trial"], ok["value"], s=10, c=["tab:red" if f else "tab:blue" for f in ok["failed"]])
        ax.plot(ok["trial"], ok["value"].cummax(), color="k", lw=1, label="best so far")
        ax.set_xlabel("trial")
        ax.set_ylabel(cfg.objective)
        ax.legend()
        fig.tight_layout()
        fig.savefig(plots / "search_objective.png", dpi=110)
        plt.close(fig)
        lines += ["![objective over trials](plots/search_objective.png)", ""]
        pcols = [c for c in ok.columns if c.startswith("param.")]
        num = [c for c in pcols if pd.api.types.is_numeric_dtype(ok[c])]
        if num:
            fig, axes = plt.subplots(1, len(num), figsize=(max(3.0 * len(num), 4), 3), squeeze=False)
            for ax, c in zip(axes[0], num, strict=True):
                ax.scatter(ok[c], ok["value"], s=8, c=["tab:red" if f else "tab:blue" for f in ok["failed"]])
                ax.set_xlabel(c.removeprefix("param."), fontsize=8)
            axes[0][0].set_ylabel(cfg.objective)
            fig.suptitle("parameters of every run (red: failure)", fontsize=9)
            fig.tight_layout()
            fig.savefig(plots / "search_params.png", dpi=110)
            plt.close(fig)
            lines += ["![failures' parameters](plots/search_params.png)", ""]
        show = ["trial", "value", *pcols, "collisions", "impact_speed_max_mps", "min_gap_m", "min_ttc_s"]
        show = [c for c in show if c in ok.columns]
        if len(failed):
            lines += ["## Failures (scenarios in `found/`)", "", _md(failed[show].head(30)), ""]
        lines += ["## Closest calls (highest objective without a failure)", "",
                  _md(ok[~ok["failed"]].nlargest(5, "value")[show]), ""]
    return write_atomic(out / "report.md", "\n".join(lines) + "\n")


def _md(df: pd.DataFrame) -> str:
    def fmt(v: object) -> str:
        return f"{v:.3g}" if isinstance(v, float) else str(v)

    head = "| " + " | ".join(c.removeprefix("param.") for c in df.columns) + " |"
    sep = "|" + "---|" * len(df.columns)
    body = ["| " + " | ".join(fmt(v) for v in r) + " |" for r in df.itertuples(index=False)]
    return "\n".join([head, sep, *body])


def cmd_search(args: argparse.Namespace) -> int:
    cfg = SearchConfig(
        scenario=args.scenario, controller=args.controller, budget=args.budget, out=args.out,
        sampler=args.sampler, objective=args.objective, workers=args.workers, resume=args.resume,
        seed=args.seed, duration_s=args.duration, threshold=args.threshold, round_size=args.round_size,
        policy_path=args.policy,
    )
    trials = run_search(cfg)
    n_fail = int(trials["failed"].sum()) if len(trials) and "failed" in trials else 0
    print(f"wrote {Path(args.out) / 'report.md'}: {len(trials)} runs, {n_fail} failures "
          f"({len(list((Path(args.out) / 'found').glob('*.toml')))} scenarios in {Path(args.out) / 'found'})")
    return 0


def add_search_command(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim search``."""
    p = sub.add_parser("search", help="search a scenario's parameter ranges for failures of a controller",
                       description=__doc__.splitlines()[0] if __doc__ else None)
    p.add_argument("scenario", help="scenario with distributions (name or .toml path)")
    p.add_argument("--controller", required=True)
    p.add_argument("--budget", type=cliargs.count(MAX_BUDGET), required=True,
                   help=f"number of runs (trials), 1-{MAX_BUDGET}")
    p.add_argument("--out", type=Path, required=True, help="output folder (study.db, trials/, found/, runs/)")
    p.add_argument("--sampler", choices=SAMPLERS, default="tpe", help="tpe, cmaes, or random (the baseline)")
    p.add_argument("--objective", choices=OBJECTIVES, default="collision")
    p.add_argument("--threshold", type=cliargs.positive_float, default=None, help="failure threshold of min_ttc [s], min_gap "
                   "[m], max_lat_dev/offroad [m] (defaults 1.0 s, 0.5 m, half the road width)")
    p.add_argument("--workers", type=cliargs.threads, default=1, help="worker processes, 1-256")
    p.add_argument("--round-size", type=cliargs.count(MAX_BUDGET), default=None,
                   help="trials per batch round (default 4 x workers)")
    p.add_argument("--seed", type=cliargs.seed, default=None, help="SUMO seed of every trial and the sampler's seed")
    p.add_argument("--duration", type=cliargs.duration, default=None, help="override the scenario's duration [s]")
    p.add_argument("--policy", default=None, help="DDPG checkpoint for fusion/ddpg")
    p.add_argument("--resume", action="store_true", help="continue the search in --out up to --budget runs")
    p.set_defaults(func=cmd_search)


__all__ = ["OBJECTIVES", "SAMPLERS", "SearchConfig", "add_search_command", "run_search", "score"]
