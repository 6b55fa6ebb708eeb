"""The ``cosim`` command line: run one episode, train the policy, run batches, rebuild reports.

The world's own commands are here; ``train``, ``export-policy`` and ``tune`` come from the ``agents`` plugin
(:mod:`cosim.plugins`), each imported only when the command line names it. Bad input (a scenario, suite, track or checkpoint that is wrong) prints one line naming the file, the field
and the reason, and exits with status 2 without a traceback.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import pandas as pd

from cosim import cliargs

if TYPE_CHECKING:
    from cosim.geometry import Track
    from cosim.scenario import Scenario
    from cosim.signals import StopLine

EXIT_BAD_INPUT = 2
RUN_TIMEOUT_S = 900.0  # cosim run's default wall-clock limit [s]: cosim.batch.DEFAULT_TIMEOUT_S


def _bad_input_types() -> tuple[type[BaseException], ...]:
    from cosim.control import CheckpointError
    from cosim.registry import ControllerError, PresetError
    from cosim.runner import OutputError
    from cosim.scenario import ScenarioError
    from cosim.tracks import TrackError

    types: list[type[BaseException]] = [
        ScenarioError, TrackError, CheckpointError, PresetError, ControllerError, OutputError, KeyError,
        FileNotFoundError,
    ]
    return tuple(types)


def _print_summary(summary: dict[str, object]) -> None:
    df = pd.DataFrame([summary]).T
    df.columns = ["value"]
    with pd.option_context("display.max_rows", 200, "display.float_format", "{:.3f}".format):
        print(df.to_string())


class RunTimeout(BaseException):
    """``cosim run`` went past ``--timeout`` (a BaseException, as KeyboardInterrupt: no ``except Exception``
    in a controller or the runner swallows it)."""


@contextlib.contextmanager
def _run_deadline(timeout_s: float) -> Iterator[None]:
    """Raise RunTimeout in the main thread after ``timeout_s`` (0: never); a run stuck where no signal
    reaches Python (inside a C call) is ended by a watchdog 10 s later with exit status 1."""
    if not timeout_s or not hasattr(signal, "setitimer"):
        yield
        return

    def expire(signum: int, frame: object) -> None:
        raise RunTimeout

    def hard_stop() -> None:
        print(f"cosim: error: --timeout: the run did not finish within {timeout_s:g} s and did not stop; "
              "nothing was written", file=sys.stderr)
        os._exit(1)

    old = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, timeout_s)
    watchdog = threading.Timer(timeout_s + 10.0, hard_stop)
    watchdog.daemon = True
    watchdog.start()
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        watchdog.cancel()


def cmd_run(args: argparse.Namespace) -> int:
    from cosim.runner import run_episode

    try:
        with _run_deadline(args.timeout):
            res = run_episode(
                args.scenario, args.controller, seed=args.seed, out=args.out, sumo_api=args.sumo_api,
                gui=args.gui, duration_s=args.duration, policy_path=args.policy,
            )
    except RunTimeout:
        print(f"cosim: error: --timeout: the run did not finish within {args.timeout:g} s (a controller or SUMO "
              "that hangs?); nothing was written (raise --timeout, or 0 for none)", file=sys.stderr)
        return 1
    _print_summary(res.summary)
    if args.out:
        print(f"wrote {Path(args.out) / 'trace.parquet'} and {Path(args.out) / 'summary.parquet'}")
    if res.summary["status"] == "error" and str(res.summary["error"]).startswith("step "):  # act raised
        print(f"cosim: error: --controller: {res.summary['error']}; the run stopped there (status error)",
              file=sys.stderr)
        return 1
    if res.summary["status"] == "error":  # SUMO refused the scenario mid-run: deterministic, one line
        src = args.scenario
        print(f"cosim: error: {src}: SUMO stopped the run at {res.summary.get('sim_time_s', 0.0):.1f} s: "
              f"{res.summary['error']}", file=sys.stderr)
        return 1
    if res.summary["status"] == "invalid":  # the controller's command was not finite: the run stopped there
        print(f"cosim: error: --controller: {res.summary['error']}; the run stopped there (status invalid)",
              file=sys.stderr)
        return 1
    return 0


def cmd_scenarios(args: argparse.Namespace) -> int:
    from cosim.scenario import SCENARIO_DIR, load_scenario

    for path in sorted(SCENARIO_DIR.glob("*.toml")):
        scn = load_scenario(path)
        print(f"{scn.name:34s} {str(scn.track):11s} {scn.duration_s:6.0f} s  {scn.description}")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from cosim.scenario import ego_vclass, traffic_vclass
    from cosim.variation import check_file

    for name in args.scenarios:
        scn, track, n_varied = check_file(name)  # the nominal scenario and every range's extremes
        stops = _check_signals(scn, track, name)
        varied = f", {n_varied} varied fields checked over their ranges" if n_varied else ""
        lanes = sorted({piece.lanes for piece in track.pieces if not piece.internal})
        lane_text = f"{track.lanes} lanes" if len(lanes) == 1 else f"{lanes[0]}-{lanes[-1]} lanes"
        print(f"ok: {scn.name} (track {track.name}, {track.length:.0f} m, {lane_text}, "
              f"vehicle class {ego_vclass(scn, track)}{varied})")
        for who, vc in (("ego", ego_vclass(scn, track)), ("traffic", traffic_vclass(scn, track))):
            banned = track.lanes_forbidding(vc)
            if banned:
                print(f"  note: {who} vehicle class {vc!r}: lanes {', '.join(banned)} forbid it "
                      "(SUMO cars keep off them)")
        if stops:
            print(f"  signals: {len(stops)} signalised stop lines on the loop "
                  f"(traffic lights {', '.join(sorted({st.tls for st in stops}))})")
    return 0


def _check_signals(scn: Scenario, track: Track, name: str) -> tuple[StopLine, ...]:
    """The loop's stop lines (cosim.signals); a net whose signals cannot be read is the scenario's ``track``."""
    from cosim.scenario import ScenarioError
    from cosim.signals import signal_plan
    from cosim.tracks import TrackError

    try:
        return signal_plan(track).stops
    except TrackError as exc:
        raise ScenarioError(scn.source or name, "track", str(exc)) from None


def cmd_freeze(args: argparse.Namespace) -> int:
    from cosim.io import write_atomic
    from cosim.runner import check_output_file, check_writable
    from cosim.variation import frozen_toml

    text = frozen_toml(args.scenario, args.seed)
    if args.out is None:
        print(text, end="")
        return 0
    check_output_file(Path(args.out))
    check_writable(Path(args.out).parent)
    write_atomic(args.out, text)
    print(f"wrote {args.out}")
    return 0


def _add_run(sub: argparse._SubParsersAction) -> None:
    from cosim.registry import controller_names
    from cosim.session import SUMO_APIS

    p = sub.add_parser("run", help="drive one episode and write trace.parquet and summary.parquet")
    p.add_argument("scenario", help="scenario name (sumo_scenarios/scenarios/NAME.toml) or a .toml path")
    p.add_argument("--controller", default="fusion", help=f"one of: {', '.join(controller_names())}; or package.module:factory")
    p.add_argument("--seed", type=cliargs.seed, default=None, help="SUMO and traffic seed (default: the scenario's)")
    p.add_argument("--out", type=Path, default=None, help="output folder")
    p.add_argument("--duration", type=cliargs.duration, default=None, help="override the scenario's duration [s]")
    p.add_argument("--policy", default=None, help="DDPG checkpoint (default: the shipped policy)")
    p.add_argument("--sumo-api", "--backend", dest="sumo_api", choices=list(SUMO_APIS), default="libsumo",
                   help="how to talk to SUMO: libsumo (in process, fast) or traci (a socket); --backend is the old "
                        "name of this option")
    p.add_argument("--gui", action="store_true", help="watch in sumo-gui (through TraCI)")
    p.add_argument("--timeout", type=cliargs.timeout, default=RUN_TIMEOUT_S,
                   help=f"wall-clock limit of the run [s] (default {RUN_TIMEOUT_S:g}, as cosim batch; 0 = none)")
    p.set_defaults(func=cmd_run)


def _add_plugin_commands(sub: argparse._SubParsersAction, argv: Sequence[str] | None) -> None:
    """The plugins' subcommands: the one the command line names is built (its module imported); the others
    are listed in ``--help`` only, so torch (``train``) stays out of every other command and of the workers."""
    from cosim import plugins

    words = list(sys.argv[1:] if argv is None else argv)
    for command in plugins.commands():
        if command.name in words[:1]:
            command.add(sub)
        else:
            sub.add_parser(command.name, help=command.help)


def version_line() -> str:
    """``cosim VERSION (libsumo VERSION, Python VERSION)``, as ``cosim --version`` prints it."""
    import platform
    from importlib import metadata

    from cosim import __version__

    try:
        sumo = metadata.version("libsumo")
    except metadata.PackageNotFoundError:
        sumo = "not installed"
    return f"cosim {__version__} (libsumo {sumo}, Python {platform.python_version()})"


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    parser = cliargs.CliParser(prog="cosim", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=version_line())
    sub = parser.add_subparsers(dest="command", required=True)
    _add_run(sub)
    p = sub.add_parser("scenarios", help="list the bundled scenarios")
    p.set_defaults(func=cmd_scenarios)
    p = sub.add_parser("check", help="validate scenario files against their tracks")
    p.add_argument("scenarios", nargs="+")
    p.set_defaults(func=cmd_check)
    p = sub.add_parser("freeze", help="write the plain scenario that reproduces one sampled run")
    p.add_argument("scenario", help="scenario name or .toml path (with distributions)")
    p.add_argument("--seed", type=cliargs.seed, required=True, help="the run's seed (it samples the distributions)")
    p.add_argument("--out", type=Path, default=None, help="output .toml (default: print it)")
    p.set_defaults(func=cmd_freeze)
    from cosim.search import add_search_command
    add_search_command(sub)
    from cosim.batch import add_batch_commands
    add_batch_commands(sub)
    from cosim.trackgen import add_tracks_command
    add_tracks_command(sub)
    _add_plugin_commands(sub, argv)
    return parser


_LOOP_EDGE_REASONS = ("no normal edge", "does not lead to", "the loop needs")


def _track_error_context(args: argparse.Namespace, exc: BaseException) -> str:
    """"scenario file: field: " for a TrackError raised while `check` or `run` loaded a scenario's track.

    The track loader knows the net, not the scenario that named it: find the first given scenario whose
    track fails to load (cached, so cheap) and say which of its fields (``track`` or ``loop_edges``) is wrong.
    """
    from cosim.scenario import load_scenario
    from cosim.signals import signal_plan
    from cosim.tracks import TrackError, load_track

    names = list(getattr(args, "scenarios", None) or [getattr(args, "scenario", None)])
    for name in names:
        if name is None:
            continue
        try:
            scn = load_scenario(name)
            signal_plan(load_track(scn.track, scn.loop_edges))  # the net's signals are the track's too
        except TrackError:
            field = "loop_edges" if scn.loop_edges is not None and any(
                r in str(exc) for r in _LOOP_EDGE_REASONS) else "track"
            return f"{scn.source or name}: {field}: "
        except Exception:  # noqa: BLE001 - only looking for the culprit; the original error is reported
            continue
    return ""


def _allow_command_line_controllers(args: argparse.Namespace) -> None:
    """Only the ``module:factory`` strings of this command line (--controller, --controllers) may import
    code; a name read from a suite, a scenario or any other data file never does (:mod:`cosim.registry`)."""
    from cosim.registry import restrict_imports

    given = [getattr(args, "controller", None) or ""]
    given += str(getattr(args, "controllers", None) or "").split(",")
    restrict_imports(n.strip() for n in given if ":" in n)


def main(argv: Sequence[str] | None = None) -> int:
    args: argparse.Namespace | None = None
    try:
        args = build_parser(argv).parse_args(argv)  # building it registers the presets, which may be wrong
        _allow_command_line_controllers(args)
        return int(args.func(args))
    except _bad_input_types() as exc:
        from cosim.tracks import TrackError

        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else str(exc)
        if isinstance(exc, TrackError) and args is not None:
            msg = _track_error_context(args, exc) + msg
        msg = " ".join(str(msg).split())  # one line, even for netconvert's multi-line stderr
        print(f"cosim: error: {msg}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`, which stopped reading
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
