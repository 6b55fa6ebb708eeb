"""Sets of empty-track scenarios to train and evaluate a driving policy on (``cosim train --tracks``).

A set is written as a comma-separated list of items:

* ``gen:SEEDS`` -- generated tracks of the training family (:data:`cosim.trackgen.FAMILY_DEFAULT`, or the
  family given to :func:`parse_track_set`), one per seed, e.g. ``gen:0-199`` (seeds as ``cosim batch
  --seeds`` takes them);
* a suite name or file -- its scenarios (e.g. ``unseen_tracks``);
* a scenario name or ``.toml`` path -- that scenario (e.g. ``oval_empty``);
* a bundled track name -- that track, empty (e.g. ``roadcourse``).

Seed ranges, by convention (so that no evaluation track is ever trained on): training uses seeds below
:data:`HELDOUT_SEED0`, the held-out set evaluated during training starts at :data:`HELDOUT_SEED0`, and the
``unseen_tracks`` suite starts at :data:`UNSEEN_SEED0`. :func:`parse_track_set` refuses a training set that
reaches into those ranges.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cosim.scenario import SCENARIO_DIR, EgoSpec, Scenario, ScenarioError, TrafficSpec, load_scenario
from cosim.trackgen import GeneratedTrack, Range, family_spec

HELDOUT_SEED0 = 100_000
"""First seed of the held-out generated tracks evaluated during training."""
UNSEEN_SEED0 = 200_000
"""First seed of the ``unseen_tracks`` evaluation suite (50 tracks)."""
UNSEEN_COUNT = 50
GEN_PREFIX = "gen:"


def generated_scenario(seed: int, family: Mapping[str, float | Range] | None = None,
                       duration_s: float = 300.0) -> Scenario:
    """An empty-track scenario on the generated track of a family with this seed (start at s = 0, 10 m/s)."""
    spec = family_spec(seed, dict(family) if family else None)
    return Scenario(name=spec.name, description=f"generated track, family seed {seed}",
                    track=GeneratedTrack(generated=spec), duration_s=duration_s,
                    ego=EgoSpec(start_s_m=0.0, speed_mps=10.0), traffic=TrafficSpec(count=0))


def _bundled_track_scenario(name: str) -> Scenario:
    return Scenario(name=f"{name}_empty_track", track=name, duration_s=300.0,
                    ego=EgoSpec(start_s_m=0.0, speed_mps=10.0), traffic=TrafficSpec(count=0))


def parse_track_set(spec: str, *, family: Mapping[str, float | Range] | None = None, source: str = "--tracks",
                    training: bool = False) -> list[Scenario]:
    """The scenarios of a set written as described in the module docstring (order kept).

    ``training=True`` refuses generated seeds at or above :data:`HELDOUT_SEED0` (reserved for evaluation).
    Raises :class:`cosim.scenario.ScenarioError` ("source: field: reason") for an item it cannot read.
    """
    from cosim.suites import is_suite, load_suite, parse_seeds
    from cosim.tracks import bundled_tracks

    items = [s.strip() for s in spec.split(",") if s.strip()]
    if not items:
        raise ScenarioError(source, "tracks", "empty track set")
    out: list[Scenario] = []
    k = 0
    while k < len(items):
        item = items[k]
        k += 1
        if item.startswith(GEN_PREFIX):
            # seeds may themselves contain commas ("gen:0-9,20-29"): take following pure-seed items too
            seed_text = [item[len(GEN_PREFIX):]]
            while k < len(items) and items[k].replace("-", "").isdigit():
                seed_text.append(items[k])
                k += 1
            seeds = parse_seeds(",".join(seed_text), source=source, field="tracks")
            if training and any(s >= HELDOUT_SEED0 for s in seeds):
                raise ScenarioError(source, "tracks", f"generated seeds from {HELDOUT_SEED0} on are reserved "
                                    "for evaluation (held-out and unseen_tracks); train on lower seeds")
            out.extend(generated_scenario(s, family) for s in seeds)
        elif is_suite(item):
            out.extend(load_scenario(s) for s in load_suite(item).scenarios)
        elif item in bundled_tracks():
            out.append(_bundled_track_scenario(item))
        else:
            out.append(load_scenario(item))
    return out


@dataclass
class TrackSampler:
    """Draws the scenario of each training episode uniformly from a set, reproducibly from a seed.

    ``draw(episode)`` depends only on (seed, episode), so a resumed run draws the same tracks.
    """

    scenarios: Sequence[Scenario]
    seed: int = 0

    def draw(self, episode: int) -> Scenario:
        if len(self.scenarios) == 1:
            return self.scenarios[0]
        rng = np.random.default_rng(np.random.SeedSequence([int(self.seed), 11, int(episode)]))
        return self.scenarios[int(rng.integers(len(self.scenarios)))]


def write_unseen_suite(root: Path | None = None, count: int = UNSEEN_COUNT) -> Path:
    """Write the ``unseen_tracks`` suite: ``count`` scenario files of generated tracks (family seeds from
    :data:`UNSEEN_SEED0`, each file holding its full track spec) and the suite file naming them.

    Each scenario is the ego alone, starting at s = 0 at 10 m/s, for ``10 + lap / 8`` seconds (a lap at
    8 m/s on average fits). Returns the suite file.
    """
    from cosim.suites import SUITE_DIR
    from cosim.trackgen import family_spec

    root = root or SCENARIO_DIR.parent
    scen_dir = root / "scenarios" / "unseen_tracks"
    scen_dir.mkdir(parents=True, exist_ok=True)
    names = []
    for k in range(count):
        spec = family_spec(UNSEEN_SEED0 + k)
        fields = ", ".join(f"{key} = {_toml_value(v)}" for key, v in spec.model_dump().items())
        duration = math.ceil(10.0 + spec.length_m / 8.0)
        text = (f'description = "unseen generated track {k:02d}: family seed {UNSEEN_SEED0 + k}, '
                f'{spec.length_m:.0f} m, {spec.corners} corners, tightest R {spec.min_radius_m:.1f} m, '
                f'{spec.lanes} x {spec.lane_width_m:.2f} m"\n'
                f"track = {{ generated = {{ {fields} }} }}\n"
                f"duration_s = {duration:.1f}\nstep_length_s = 0.1\nseed = 0\n\n"
                "[ego]\nstart_s_m = 0.0\nlateral_offset_m = 0.0\nspeed_mps = 10.0\n\n[traffic]\ncount = 0\n")
        f = scen_dir / f"unseen_{k:02d}.toml"
        f.write_text(text)
        names.append(f"../scenarios/unseen_tracks/{f.name}")
    suite = (root / "suites" if root != SCENARIO_DIR.parent else SUITE_DIR) / "unseen_tracks.toml"
    suite.parent.mkdir(parents=True, exist_ok=True)
    listing = ",\n".join(f'    "{n}"' for n in names)
    suite.write_text(
        f'description = "{count} generated tracks no training uses (family seeds {UNSEEN_SEED0}-'
        f'{UNSEEN_SEED0 + count - 1}): lap completion, speed, off-road and deviation per controller"\n'
        f"scenarios = [\n{listing},\n]\n"
        'controllers = ["ddpg", "ddpg_multitrack", "tracking", "fusion"]\nseeds = "0"\n')
    return suite


def _toml_value(v: object) -> str:
    return repr(v) if isinstance(v, int | float) else f'"{v}"'


if __name__ == "__main__":
    print(f"wrote {write_unseen_suite()}")
