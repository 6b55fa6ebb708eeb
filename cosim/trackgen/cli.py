"""``cosim tracks generate``: a generated track's net, plain XML sources and picture, from CLI options."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from cosim import cliargs
from cosim.trackgen.family import family_spec
from cosim.trackgen.friction import friction_lap_speed
from cosim.trackgen.layout import generate
from cosim.trackgen.netconvert import build
from cosim.trackgen.png import track_picture
from cosim.trackgen.spec import TrackGenSpec

_CLI_FIELDS = {  # option -> TrackGenSpec field
    "seed": "seed", "length": "length_m", "corners": "corners", "min_radius": "min_radius_m",
    "max_radius": "max_radius_m", "min_straight": "min_straight_m", "right_turn_share": "right_turn_share",
    "lanes": "lanes", "lane_width": "lane_width_m", "speed": "speed_mps", "clearance": "clearance_m",
}


def cmd_tracks_generate(args: argparse.Namespace) -> int:
    """``cosim tracks generate``: write ``<name>.net.xml``, its plain XML sources and ``<name>.png``."""
    import shutil

    from pydantic import ValidationError

    from cosim.runner import check_writable
    from cosim.scenario import validation_to_error
    from cosim.tracks import load_track

    given = {f: getattr(args, o) for o, f in _CLI_FIELDS.items() if getattr(args, o) is not None}
    try:
        spec = family_spec(args.seed or 0) if args.family else TrackGenSpec.model_validate(given)
        if args.family and len(given) > 1:
            spec = TrackGenSpec.model_validate({**spec.model_dump(), **given})
    except ValidationError as exc:
        raise validation_to_error("cosim tracks generate", exc) from None
    out = Path(args.out)
    check_writable(out)
    net = build(spec)
    track = load_track(net)
    src = net.parent.parent
    for f in (net, src / f"{spec.name}.nod.xml", src / f"{spec.name}.edg.xml"):
        shutil.copyfile(f, out / f.name)
    png = track_picture(track, out / f"{spec.name}.png")
    lay = generate(spec)
    print(f"{spec.name}: {track.length:.1f} m, {len(lay.corners)} corners (radii "
          f"{min(c.radius_m for c in lay.corners):.1f}-{max(c.radius_m for c in lay.corners):.1f} m, "
          f"{sum(c.turn_rad < 0 for c in lay.corners)} turning right), {spec.lanes} x {spec.lane_width_m:.2f} m, "
          f"{spec.speed_mps:g} m/s; friction-limited lap speed {friction_lap_speed(track):.1f} m/s")
    print(f"scenario: track = {{ generated = {json.dumps(spec.model_dump()).replace(':', ' =')} }}")
    print(f"wrote {out / net.name}, {png}")
    return 0


def cmd_tracks_show(args: argparse.Namespace) -> int:
    """``cosim tracks show NET``: the loop the co-simulation drives on a net (found as without ``loop_edges``,
    or the given ``--edges``), printed and drawn into ``--out`` (default ``<net name>.loop.png``)."""
    from cosim.runner import check_writable
    from cosim.signals import signal_plan
    from cosim.tracks import load_track

    track = load_track(args.net, args.edges.split(",") if args.edges else None)
    stops = signal_plan(track).stops
    out = Path(args.out) if args.out is not None else Path(f"{track.name}.loop.png")
    check_writable(out.parent if str(out.parent) else Path("."))
    from cosim.trackgen.png import loop_picture

    loop_picture(track, out, tuple(st.s_m for st in stops))
    print(f"{track.name}: loop of {len(track.edges)} edges, {track.length:.1f} m, "
          f"{len(stops)} signalised stop lines")
    print(f"loop_edges = [{', '.join(repr(e).replace(chr(39), chr(34)) for e in track.edges)}]")
    print(f"wrote {out}")
    return 0


def add_tracks_command(sub: argparse._SubParsersAction) -> None:
    """Register ``cosim tracks generate`` on the CLI's subparsers."""
    p = sub.add_parser("tracks", help="procedural tracks")
    tsub = p.add_subparsers(dest="tracks_command", required=True)
    g = tsub.add_parser("generate", help="generate a closed loop: its SUMO net and a picture")
    d = TrackGenSpec()
    for opt, field in _CLI_FIELDS.items():
        info = TrackGenSpec.model_fields[field]
        typ = int if isinstance(getattr(d, field), int) else float
        g.add_argument(f"--{opt.replace('_', '-')}", dest=opt, type=cliargs.seed if opt == "seed" else typ, default=None,
                       help=f"{info.description} (default {getattr(d, field)})")
    g.add_argument("--family", action="store_true",
                   help="draw the parameters from the training family (cosim.trackgen.FAMILY_DEFAULT) by --seed")
    g.add_argument("--out", type=Path, required=True, help="output folder")
    g.set_defaults(func=cmd_tracks_generate)
    sh = tsub.add_parser("show", help="draw the loop the co-simulation drives on a SUMO net")
    sh.add_argument("net", help="a .net.xml file or a bundled track name")
    sh.add_argument("--edges", default=None, help="the loop's edges, comma-separated (default: the automatic loop)")
    sh.add_argument("--out", type=Path, default=None, help="output PNG (default: <net name>.loop.png)")
    sh.set_defaults(func=cmd_tracks_show)
