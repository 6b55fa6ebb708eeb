"""Curves of a training log (``cosim train``'s ``log.parquet``) as one PNG.

    python -m analysis.training_curves runs/mt/log.parquet runs/mt/curves.png

Panels: average Q of the sampled batches (the paper's Figure 4) and episode return against env steps; with
evaluations across tracks (``eval_set`` rows), the lap completion rate and the mean speed as a share of
the friction-limited lap speed on the training and held-out tracks; else the single track's greedy laps.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd


def plot_curves(log: pd.DataFrame, path: Path | str, title: str = "") -> Path:
    """Write the curves of a training log to ``path`` (PNG); returns it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    win = log[log["kind"] == "window"]
    ep = log[log["kind"] == "episode"]
    sets = log[log["kind"] == "eval_set"] if "set" in log.columns else log.iloc[0:0]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), dpi=100)
    rounds = log[log["kind"] == "round"]
    ax = axes[0, 0]
    if len(win):
        ax.plot(win["step"], win["q_mean"], color="tab:blue")
        ax.set_title("average Q of the sampled batches")
    elif len(rounds):  # a DAgger log (agents.imitation): the fit loss per round
        ax.plot(rounds["step"], rounds["fit_loss"], "o-", color="tab:blue")
        ax.set_title("imitation loss (MSE to the expert) after each round")
    ax = axes[0, 1]
    if len(ep):
        ax.plot(ep["step"], ep["return"], ".", ms=2, alpha=0.3, color="0.5")
        ax.plot(ep["step"], ep["return"].rolling(50, min_periods=1).mean(), color="tab:blue")
        ax.set_title("training episode return (mean of 50)")
    elif len(rounds):
        ax.plot(rounds["step"], rounds["wall_s"] / 60.0, "o-", color="tab:blue")
        ax.set_title("wall time [min]")
    if len(sets):
        for name, g in sets.groupby("set"):
            axes[1, 0].plot(g["step"], g["completion"], "o-", label=f"{name} ({int(g['n_tracks'].iloc[0])} tracks)")
            axes[1, 1].plot(g["step"], g["speed_share"], "o-", label=name)
        axes[1, 0].set_title("clean-lap completion rate (greedy)")
        axes[1, 0].set_ylim(-0.05, 1.05)
        axes[1, 1].set_title("mean speed / friction-limited lap speed")
        axes[1, 0].legend()
        axes[1, 1].legend()
    elif "eval_laps" in log.columns:
        ev = log[log["kind"] == "eval"]
        axes[1, 0].plot(ev["step"], ev["eval_laps"], "o-")
        axes[1, 0].set_title("greedy evaluation laps")
        axes[1, 1].plot(ev["step"], ev["eval_speed_mean_mps"], "o-")
        axes[1, 1].set_title("greedy evaluation mean speed [m/s]")
    for a in axes.flat:
        a.set_xlabel("env steps (DAgger: labelled samples)")
        a.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m analysis.training_curves", description=__doc__.splitlines()[0])
    p.add_argument("log", type=Path)
    p.add_argument("png", type=Path)
    p.add_argument("--title", default="")
    args = p.parse_args(argv)
    print(plot_curves(pd.read_parquet(args.log), args.png, args.title))
    return 0


if __name__ == "__main__":
    sys.exit(main())
