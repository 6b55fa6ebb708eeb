"""The SUMO options a scenario may add (``[sumo] extra_options``) and the check that refuses the others."""

from __future__ import annotations

# SUMO options a scenario may add (``sumo.extra_options``): simulation behaviour only. Nothing that reads or
# writes a file (outputs, logs, configurations, additional files), nothing the session sets itself (net,
# routes, step length, seed, collision handling) and nothing that changes the simulation kind (mesosim).
SUMO_ALLOWED_OPTIONS: frozenset[str] = frozenset({
    "--default.action-step-length", "--default.carfollowmodel", "--default.speeddev", "--default.emergencydecel",
    "--lanechange.duration", "--lanechange.overtake-right",
    "--time-to-impatience", "--max-depart-delay", "--eager-insert", "--sloppy-insert", "--random-depart-offset",
    "--ignore-junction-blocker", "--step-method.ballistic", "--extrapolate-departpos", "--collision.mingap-factor",
    "--collision.stoptime", "--emergencydecel.warning-threshold", "--tls.all-off", "--routing-algorithm",
    "--weights.random-factor", "--scale", "--threads", "--lateral-resolution", "--ignore-route-errors",
})
_SUMO_VALUE = r"^-?[A-Za-z0-9_.+]+$"  # option values are numbers, booleans or keywords: no paths, no lists
_BOOL = ("true", "false", "on", "off", "yes", "no", "1", "0")
_CAR_FOLLOW = ("Krauss", "KraussOrig1", "KraussPS", "KraussAB", "SmartSK", "Daniel1", "IDM", "IDMM", "EIDM",
               "PWagner2009", "BKerner", "Wiedemann", "W99", "ACC", "CACC", "CC", "Rail")
SUMO_OPTION_BOUNDS: dict[str, tuple[float, float] | tuple[str, ...]] = {
    # numeric options: the closed range [lo, hi] a value must lie in (units as SUMO's: s, m/s^2, m, factors)
    "--scale": (0.0, 10.0),  # demand factor: 1e9 vehicles per vehicle would hang the run
    "--threads": (1.0, 64.0),  # SUMO's routing threads: 2147483647 ends in bad_alloc
    "--default.action-step-length": (0.0, 10.0),
    "--default.speeddev": (0.0, 1.0),
    "--default.emergencydecel": ("default", "decel"),  # or a number, bounded below
    "--lanechange.duration": (0.0, 100.0),
    "--time-to-impatience": (0.0, 86400.0),
    "--max-depart-delay": (-1.0, 86400.0),
    "--random-depart-offset": (0.0, 86400.0),
    "--ignore-junction-blocker": (-1.0, 86400.0),
    "--collision.mingap-factor": (0.0, 10.0),
    "--collision.stoptime": (0.0, 86400.0),
    "--emergencydecel.warning-threshold": (0.0, 100.0),
    "--weights.random-factor": (0.0, 100.0),
    "--lateral-resolution": (-1.0, 10.0),  # -1: off; a tiny positive one makes thousands of sublanes (below)
    "--routing-algorithm": ("dijkstra", "astar", "CH", "CHWrapper"),
    "--default.carfollowmodel": _CAR_FOLLOW,
    **{o: _BOOL for o in ("--lanechange.overtake-right", "--eager-insert", "--sloppy-insert",
                          "--step-method.ballistic", "--extrapolate-departpos", "--tls.all-off",
                          "--ignore-route-errors")},
}
"""The values each allowed option takes: a numeric range or the keywords; documented bounds of SUMO's options."""
_MIN_LATERAL_RESOLUTION_M = 0.05  # a positive --lateral-resolution below this is refused (sublanes per lane)
_NUMERIC_KEYWORDS = {"--default.emergencydecel": (0.0, 100.0)}


def _check_bound(i: int, name: str, value: str) -> None:
    """ValueError when ``value`` is outside what :data:`SUMO_OPTION_BOUNDS` allows for ``name``."""
    import math

    rule = SUMO_OPTION_BOUNDS.get(name)
    if rule is None:
        return
    if isinstance(rule[0], str):
        if value in rule:
            return
        if name not in _NUMERIC_KEYWORDS:
            raise ValueError(f"[{i}]: value {value!r} of {name} must be one of {', '.join(map(str, rule))}")
        rule = _NUMERIC_KEYWORDS[name]
    lo, hi = float(rule[0]), float(rule[1])
    try:
        v = float(value)
    except ValueError:
        raise ValueError(f"[{i}]: value {value!r} of {name} must be a number in [{lo:g}, {hi:g}]") from None
    if not math.isfinite(v) or not lo <= v <= hi:
        raise ValueError(f"[{i}]: value {value!r} of {name} is out of its bound [{lo:g}, {hi:g}]")
    if name == "--lateral-resolution" and 0 <= v < _MIN_LATERAL_RESOLUTION_M:
        raise ValueError(f"[{i}]: value {value!r} of {name} must be -1 (off) or >= {_MIN_LATERAL_RESOLUTION_M} m")


def _check_sumo_int(i: int, value: str) -> None:
    """SUMO reads integer option values as 32-bit ints: a larger one stops SUMO at start (ValueError)."""
    if value.lstrip("+-").isdigit() and abs(int(value)) > 2**31 - 1:
        raise ValueError(f"[{i}]: value {value!r} is beyond SUMO's integer range (|value| <= 2147483647)")


def check_sumo_options(options: list[str]) -> list[str]:
    """Refuse anything but ``--name [value]`` pairs of :data:`SUMO_ALLOWED_OPTIONS`, each value within
    :data:`SUMO_OPTION_BOUNDS` (ValueError saying which)."""
    import re

    expect_option = True
    current = ""
    for i, tok in enumerate(options):
        name, eq, value = tok.partition("=")
        is_option = tok.startswith("-") and not re.fullmatch(r"-?[0-9.]+(e-?[0-9]+)?", tok)
        if is_option:
            if name not in SUMO_ALLOWED_OPTIONS:
                raise ValueError(
                    f"[{i}]: SUMO option {name!r} is not allowed in a scenario (allowed: simulation options "
                    f"{', '.join(sorted(SUMO_ALLOWED_OPTIONS))}; nothing that writes output or configuration)"
                )
            if eq and not re.fullmatch(_SUMO_VALUE, value):
                raise ValueError(f"[{i}]: value {value!r} of {name} must be a number, boolean or keyword")
            if eq:
                _check_sumo_int(i, value)
                _check_bound(i, name, value)
            expect_option, current = bool(eq), name
        else:
            if expect_option and i == 0:
                raise ValueError(f"[0]: {tok!r} is not an option (expected --name)")
            if expect_option:
                raise ValueError(f"[{i}]: {tok!r} follows a value (expected --name)")
            if not re.fullmatch(_SUMO_VALUE, tok):
                raise ValueError(f"[{i}]: value {tok!r} must be a number, boolean or keyword (no paths or lists)")
            _check_sumo_int(i, tok)
            _check_bound(i, current, tok)
            expect_option = True
    return options
