"""A batch folder's report: ``report.md`` with the aggregate tables and PNG plots in ``plots/``.

Rebuilt from the data alone (``cosim report DIR``): ``summary.parquet`` (or the per-run summaries) and the
per-run traces. Plots:

- ``traj_<scenario>.png``: every controller's trajectory on the track map (first seed thick, the other seeds
  thin), collisions marked with a cross;
- ``fusion_<scenario>.png``: the fusion's command decomposition over time for its first seed (the paper's
  Figure 5): the weighted terms alpha*delta_l, beta*delta_f, lambda*delta_p, the fused command and the one
  applied after clipping, for steering and acceleration;
- ``comparison.png``: collisions per run and mean |lateral deviation| per scenario and controller, with 95%
  confidence intervals (Student's t over seeds).
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from cosim.io import write_atomic  # noqa: E402
from cosim.metrics import NO_TTC, aggregated  # noqa: E402
from cosim.results import Results, load, write_by_scenario  # noqa: E402
from cosim.runner import check_writable  # noqa: E402
from cosim.scenario import batch_bound_violations  # noqa: E402

COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def _fmt(v: object, digits: int = 3) -> str:
    if v is None:
        return ""
    if isinstance(v, float | np.floating):
        x = float(v)
        if math.isnan(x):
            return "-"
        return f"{x:.{digits}g}" if abs(x) < 1e4 else f"{x:.0f}"
    return str(v)


def _md_table(df: pd.DataFrame) -> str:
    head = "| " + " | ".join(str(c) for c in df.columns) + " |"
    sep = "|" + "|".join("---" for _ in df.columns) + "|"
    body = ["| " + " | ".join(_fmt(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join([head, sep, *body])


def _pm(by: pd.DataFrame, metric: str) -> pd.Series:
    m, c = by[f"{metric}_mean"], by[f"{metric}_ci95"]
    return pd.Series([f"{_fmt(a)} ± {_fmt(b)}" if not (isinstance(b, float) and math.isnan(b)) else _fmt(a)
                      for a, b in zip(m, c, strict=True)], index=by.index)


def _controller_colors(summary: pd.DataFrame) -> dict[str, str]:
    return {c: COLORS[i % len(COLORS)] for i, c in enumerate(dict.fromkeys(summary["controller"]))}


def _track_for(scenario: str):  # noqa: ANN202 - a cosim.geometry.Track or None
    try:
        from cosim.scenario import load_scenario
        from cosim.tracks import load_track

        scn = load_scenario(scenario)
        return load_track(scn.track, scn.loop_edges)
    except Exception:  # noqa: BLE001 - the scenario file may be gone: plot without the map
        return None


def plot_trajectories(res: Results, scenario: str, path: Path) -> Path | None:
    from cosim.render import draw_track

    runs = res.runs(scenario)
    runs = runs[runs["status"] != "failed"]
    if runs.empty:
        return None
    colors = _controller_colors(res.summary)
    fig, ax = plt.subplots(figsize=(8, 6), dpi=110)
    track = _track_for(scenario)
    if track is not None:
        draw_track(ax, track)
    for ctrl, g in runs.groupby("controller", sort=False):
        seeds = sorted(int(s) for s in g["seed"])
        for k, seed in enumerate(seeds):
            try:
                tr = res.trace(scenario, str(ctrl), seed)
            except FileNotFoundError:
                continue
            if tr.empty:
                continue
            first = k == 0
            ax.plot(tr["x"], tr["y"], color=colors[str(ctrl)], lw=1.6 if first else 0.5,
                    alpha=0.95 if first else 0.35, label=f"{ctrl} (seed {seed})" if first else None)
            hits = tr[tr["collision"].astype(bool)]
            if len(hits):
                ax.scatter(hits["x"], hits["y"], marker="x", s=60 if first else 25, color=colors[str(ctrl)],
                           linewidths=2, zorder=5, label=f"{ctrl}: collision" if first else None)
    ax.set_aspect("equal")
    ax.set_title(f"{scenario}: trajectories (first seed thick, other seeds thin; x = collision)")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


FUSION_COLUMNS = ("alpha", "beta", "lam", "delta_l", "delta_f", "delta_p", "tau_l", "tau_f", "tau_p")


def plot_fusion(res: Results, scenario: str, path: Path, controller: str = "fusion") -> Path | None:
    """Figure 5 of the paper for the first seed of a fused ``controller`` in ``scenario`` (None when it has no
    run with the fusion's components). A safety layer's change of each command (applied minus fused:
    ``steer_override``, ``-accel_override``) is drawn too where the trace has it."""
    runs = res.runs(scenario, controller)
    runs = runs[runs["status"] != "failed"]
    for seed in sorted(int(s) for s in runs["seed"]):
        try:
            tr = res.trace(scenario, controller, seed)
        except FileNotFoundError:
            continue
        if not tr.empty and set(FUSION_COLUMNS) <= set(tr.columns):
            break
    else:
        return None
    t = tr["time"].to_numpy()
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), dpi=110, sharex=True)
    for ax, sym, raw, applied, label in (
        (axes[0], "delta", "steer_raw", "steer", "steering (+1 = full left)"),
        (axes[1], "tau", "accel_raw", "accel", "acceleration (+1 = full throttle)"),
    ):
        ax.plot(t, tr["alpha"] * tr[f"{sym}_l"], label=f"alpha*{sym}_l (DDPG)", lw=1.0)
        ax.plot(t, tr["beta"] * tr[f"{sym}_f"], label=f"beta*{sym}_f (APF)", lw=1.0)
        ax.plot(t, tr["lam"] * tr[f"{sym}_p"], label=f"lambda*{sym}_p (path tracking)", lw=1.0)
        fused = tr[raw] if raw in tr.columns else (
            tr["alpha"] * tr[f"{sym}_l"] + tr["beta"] * tr[f"{sym}_f"] + tr["lam"] * tr[f"{sym}_p"])
        ax.plot(t, fused, color="k", lw=1.4, label=f"fused {sym}")
        override = {"steer": "steer_override", "accel": "accel_override"}[applied]
        if override in tr.columns:  # a safety layer: what it changed, applied minus fused
            change = tr[override] if applied == "steer" else -tr[override]
            ax.plot(t, change, color="m", lw=1.0, label="safety layer (applied - fused)")
        if applied in tr.columns:
            ax.plot(t, tr[applied], color="k", lw=0.8, ls=":", label="applied (clipped)")
        for tc in tr.loc[tr["collision"].astype(bool), "time"]:
            ax.axvline(tc, color="r", lw=0.8, alpha=0.6)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right", ncol=3)
    axes[1].set_xlabel("time [s]")
    axes[0].set_title(f"{scenario}: {controller} command decomposition (seed {seed}; red = collision)")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_comparison(by: pd.DataFrame, path: Path) -> Path | None:
    if by.empty:
        return None
    scenarios = list(dict.fromkeys(by["scenario"]))
    controllers = list(dict.fromkeys(by["controller"]))
    colors = {c: COLORS[i % len(COLORS)] for i, c in enumerate(controllers)}
    width = 0.8 / max(1, len(controllers))
    x = np.arange(len(scenarios))
    fig, axes = plt.subplots(2, 1, figsize=(max(7, 1.8 * len(scenarios) + 3), 7), dpi=110, sharex=True)
    for ax, metric, ylabel in (
        (axes[0], "collisions_per_run", "collisions per run"),
        (axes[1], "lat_dev_mean_m", "mean |lateral deviation| [m]"),
    ):
        for k, ctrl in enumerate(controllers):
            g = by[by["controller"] == ctrl].set_index("scenario").reindex(scenarios)
            mean = g[f"{metric}_mean"].to_numpy(dtype=float)
            ci = np.nan_to_num(g[f"{metric}_ci95"].to_numpy(dtype=float), nan=0.0)
            ax.bar(x + (k - (len(controllers) - 1) / 2) * width, np.nan_to_num(mean), width, yerr=ci,
                   capsize=3, color=colors[ctrl], label=ctrl)
        ax.set_ylabel(ylabel)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8, ncol=min(5, len(controllers)))
    axes[0].set_title("controllers per scenario (mean over seeds, 95% CI, Student's t)")
    axes[1].set_xticks(x)
    axes[1].set_xticklabels(scenarios, rotation=15, ha="right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def safety_section(res: Results, d: Path) -> list[str]:
    """Per controller over every scenario: runs with a collision, impact speeds (relative speed at first
    contact: the summary's ``impact_speed_max_mps`` and ``impact_speed_sum_mps``), the smallest TTC and a
    safety layer's interventions."""
    s = res.summary[res.summary["status"] != "failed"]
    if s.empty:
        return []
    rows = []
    for ctrl, g in s.groupby("controller", sort=False):
        ttc = pd.to_numeric(g["min_ttc_s"], errors="coerce")
        ttc = ttc[ttc < NO_TTC]
        col = pd.to_numeric(g["collisions"], errors="coerce")
        hit = g[col > 0]

        def _mean(c: str, frame: pd.DataFrame = g) -> float:
            return float(pd.to_numeric(frame[c], errors="coerce").mean()) if c in frame else float("nan")

        rows.append({
            "controller": ctrl, "runs": len(g), "runs with a collision": int((col > 0).sum()),
            "collisions": int(col.sum()),
            "avoidable": int(pd.to_numeric(g["collisions_avoidable"], errors="coerce").sum())
            if "collisions_avoidable" in g else -1,
            "unavoidable": int(pd.to_numeric(g["collisions_unavoidable"], errors="coerce").sum())
            if "collisions_unavoidable" in g else -1,
            "impact speed max [m/s]": float(pd.to_numeric(hit["impact_speed_max_mps"]).max())
            if len(hit) else float("nan"),
            "impact speed mean [m/s]": float(pd.to_numeric(hit["impact_speed_sum_mps"]).sum() / col[col > 0].sum())
            if len(hit) and "impact_speed_sum_mps" in hit else float("nan"),
            "min TTC [s]": float(ttc.min()) if len(ttc) else float("nan"),
            "offroad events": int(pd.to_numeric(g["offroad_events"], errors="coerce").sum()),
            "red-light violations": int(pd.to_numeric(g["red_light_violations"], errors="coerce").fillna(0).sum())
            if "red_light_violations" in g else 0,
            "accel bounded [% steps]": 100 * _mean("safety_long_share"),
            "steer bounded [% steps]": 100 * _mean("safety_lat_share"),
            "largest override [-]": float(pd.to_numeric(g["safety_override_max"], errors="coerce").max())
            if "safety_override_max" in g else float("nan"),
        })
    return ["## Safety per controller (all scenarios)", "",
            "Impact speed: the relative speed at each collision's first contact. Interventions: steps where a "
            "safety layer bounded the acceleration or the steering (fusion_safe; - for controllers without one); "
            "largest override: the largest change it made to either command. Red-light violations: the ego's front "
            "passed a stop line while its signal was red (cosim.signals). Avoidable / unavoidable "
            "(cosim.avoidability): whether braking at the friction limit mu g after t_react = 0.1 s, from the "
            "moment the partner entered the ego's path or braked in it, would have avoided the collision "
            "(for a partner at constant speed: body gap > dv t_react + dv^2 / (2 mu g)); -1 = not recorded.", "",
            _md_table(pd.DataFrame(rows)), ""]


def vclass_section(res: Results) -> list[str]:
    """Collisions per controller and partner class (the summary's ``collision_vclasses``, ``class:count``)."""
    s = res.summary
    if "collision_vclasses" not in s or s["status"].eq("failed").all():
        return []
    counts: dict[str, dict[str, int]] = {}
    for ctrl, text in zip(s["controller"], s["collision_vclasses"].fillna("").astype(str), strict=True):
        row = counts.setdefault(str(ctrl), {})
        for item in text.split():
            vc, _, n = item.rpartition(":")
            row[vc] = row.get(vc, 0) + int(n)
    classes = sorted({vc for row in counts.values() for vc in row})
    if not classes:
        return []
    t = pd.DataFrame([{"controller": c, **{vc: row.get(vc, 0) for vc in classes}} for c, row in counts.items()])
    return ["## Collisions by partner vehicle class (all scenarios)", "",
            "Collision events per controller by the SUMO vehicle class of the other vehicle (`?`: not known).",
            "", _md_table(t), ""]


def _other_runs_note(d: Path, summary: pd.DataFrame) -> list[str]:
    """A line naming the run folders of ``runs/`` that the summary leaves out (another batch's, e.g. other
    seeds into the same --out): the report covers the summary only, and says so."""
    if "run_id" not in summary.columns or not (d / "runs").is_dir():
        return []
    known = set(summary["run_id"].astype(str))
    other = sorted(p.name for p in (d / "runs").iterdir() if p.is_dir() and p.name not in known)
    if not other:
        return []
    return [f"Not in this report: {len(other)} run folder(s) in `runs/` of another batch (other seeds, controllers "
            f"or scenarios into the same folder), e.g. `{other[0]}`; give each batch its own `--out`.", ""]


def write_report(dir: Path | str) -> Path:
    """Write ``DIR/by_scenario.csv``, ``DIR/report.md`` and ``DIR/plots/*.png`` from the batch's data."""
    d = Path(dir)
    plots = d / "plots"
    check_writable(plots)  # a file named plots is one line (OutputError), not a traceback
    res = load(d, write_csv=True)
    for old in plots.glob("*.png"):
        old.unlink()
    s, by = res.summary, res.by_scenario
    write_by_scenario(by, d)
    lines = [f"# Batch report: {d.name}", ""]
    counts = s["status"].value_counts().to_dict()
    lines += [
        f"{len(s)} runs: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) + ". "
        f"Scenarios: {', '.join(dict.fromkeys(s['scenario']))}. Controllers: "
        f"{', '.join(dict.fromkeys(s['controller']))}. Seeds per (scenario, controller): "
        f"{', '.join(str(n) for n in sorted(set(by['seeds'])))}.",
        "",
        "Means over seeds with the half-width of the 95% confidence interval (Student's t, n-1 degrees of "
        "freedom), over the runs that finished (failed runs are counted but not averaged). Data: "
        "`summary.parquet` (one row per run), `by_scenario.csv` (these aggregates), `runs/*/trace.parquet`.",
        "",
        *_other_runs_note(d, s),
    ]
    comp = plot_comparison(by, plots / "comparison.png")
    if comp:
        lines += ["![controller comparison](plots/comparison.png)", ""]
    tables: dict[str, list[str]] = {}  # report table -> its metrics, from the registry (cosim.metrics)
    for metric in aggregated():
        if metric.report:
            tables.setdefault(metric.report, []).append(metric.name)
    for scn in dict.fromkeys(s["scenario"]):
        g = by[by["scenario"] == scn]
        lines += [f"## {scn}", ""]
        for table, names in tables.items():
            t = pd.DataFrame({"controller": g["controller"]})
            if table == "safety":
                t = t.assign(runs=g["runs"], failed=g["failed_runs"], **{"sumo errors": g["error_runs"]})
            for m in names:
                t[m] = _pm(g, m)
            lines += [table.capitalize(), "", _md_table(t), ""]
        p = plot_trajectories(res, scn, plots / f"traj_{_safe(scn)}.png")
        if p:
            lines += [f"![trajectories]({p.relative_to(d).as_posix()})", ""]
        for ctrl in dict.fromkeys(g["controller"]):
            suffix = "" if ctrl == "fusion" else f"__{_safe(str(ctrl))}"
            p = plot_fusion(res, scn, plots / f"fusion_{_safe(scn)}{suffix}.png", str(ctrl))
            if p:
                lines += [f"![{ctrl} decomposition]({p.relative_to(d).as_posix()})", ""]
    lines += safety_section(res, d)
    lines += vclass_section(res)
    broken = batch_bound_violations(s)
    if broken:
        lines += ["## Broken scenario bounds", "", "Runs that break the `[bounds]` their scenario file states for "
                  "their controller (`cosim.scenario.check_bounds`):", "", *[f"- {b}" for b in broken], ""]
    failed = s[s["status"].isin(["failed", "error", "invalid"])]
    if len(failed):
        lines += ["## Failed runs", "",
                  _md_table(failed[["scenario", "controller", "seed", "status", "error"]].assign(
                      error=lambda f: f["error"].astype(str).str.replace("|", "/").str.slice(0, 160))), ""]
    shares = [c for c in s.columns if c.startswith("share_")]
    if shares:
        fs = s[s["status"] != "failed"].groupby(["scenario", "controller"], sort=False)[shares].mean()
        fs = fs.dropna(how="all").reset_index()
        if len(fs):
            lines += ["## Fusion component shares (mean share of |weighted term| in the command)", "",
                      _md_table(fs), ""]
    return write_atomic(d / "report.md", "\n".join(lines))
