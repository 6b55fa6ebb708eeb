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


def _check_sumo_int(i: int, value: str) -> None:
    """SUMO reads integer option values as 32-bit ints: a larger one stops SUMO at start (ValueError)."""
    if value.lstrip("+-").isdigit() and abs(int(value)) > 2**31 - 1:
        raise ValueError(f"[{i}]: value {value!r} is beyond SUMO's integer range (|value| <= 2147483647)")


def check_sumo_options(options: list[str]) -> list[str]:
    """Refuse anything but ``--name [value]`` pairs of :data:`SUMO_ALLOWED_OPTIONS` (ValueError saying which)."""
    import re

    expect_option = True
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
            expect_option = bool(eq)
        else:
            if expect_option and i == 0:
                raise ValueError(f"[0]: {tok!r} is not an option (expected --name)")
            if expect_option:
                raise ValueError(f"[{i}]: {tok!r} follows a value (expected --name)")
            if not re.fullmatch(_SUMO_VALUE, tok):
                raise ValueError(f"[{i}]: value {tok!r} must be a number, boolean or keyword (no paths or lists)")
            _check_sumo_int(i, tok)
            expect_option = True
    return options
