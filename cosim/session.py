"""The SUMO session: one simulation over libsumo in process (or TraCI + sumo-gui to watch).

Background traffic circles the loop for ever (``<route repeat=...>``); the ego is a SUMO vehicle that is
either placed each step with ``moveToXY`` (bit 1 of keepRoute set: exact position, lateral offset included)
so that SUMO drivers see and react to it, or, for the ``sumo`` controller, driven by SUMO itself.
Neighbours within the sensor range come from one context subscription per step.

libsumo holds one simulation per process. The first session started in a process takes it; a further
session started while that one runs gets its own SUMO process over a labelled TraCI connection (same
results, slower per step), so two worlds or envs in one process (gymnasium's ``SyncVectorEnv``, SB3's
``DummyVecEnv``, a separate evaluation env) never share one simulation, and closing one leaves the others
running. For speed, give each env its own process (``AsyncVectorEnv`` / ``SubprocVecEnv``). Errors are
wrapped in :class:`SumoError` with the scenario's name and a readable reason.
"""

from __future__ import annotations

import bisect
import contextlib
import io
import itertools
import math
import os
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np
import sumolib

from cosim.geometry import Track
from cosim.records import constructor
from cosim.scenario import MIN_BACKGROUND_SPACING_M, Scenario, ego_vclass
from cosim.vclasses import (
    LEGACY_SIZE_M,
    VehicleType,
    background_types,
    class_counts,
    named_type,
    start_spacing_m,
)

try:  # the compiled neighbour read (cosim/_step.c, built by pip install); the Python loop otherwise
    import cosim._step as _step
except ImportError:  # pragma: no cover - a source checkout without the build
    _step = None  # type: ignore[assignment]

EGO_ID = "ego"
BG_TYPE = "bg"
NAMED_TYPE = "named"
EGO_TYPE = "ego"
MAX_SPEED_FOR_ROUTES_MPS = 70.0  # routes repeat the loop enough times for this speed over the episode
MAX_ROUTE_REPEAT = 2_000  # ... but at most this often (2000 laps of 1 km at 30 m/s: 18 h of simulated time)
CONTEXT_RANGE_M = 200.0
# keepRoute bits for moveToXY: bit 1 = place at the exact position (lateral offset kept, even off the lanes)
MOVE_EXACT = 2
OTHER_LENGTH_M, OTHER_WIDTH_M = LEGACY_SIZE_M  # body of a non-ego car of no named class [m] (cosim.vclasses)


class SumoError(RuntimeError):
    """SUMO failed; the message names the scenario and what went wrong in the user's terms."""


@dataclass(frozen=True, slots=True)
class Neighbours:
    """Vehicles within the sensor range at one step; centre of each body, world frame.

    ``x``, ``y`` [m]; ``yaw`` [rad] math convention; ``speed`` [m/s]; ``length``, ``width`` [m]. Plain tuples
    of floats: the per-step consumers loop over 10-60 vehicles, where Python floats beat small numpy arrays.
    """

    ids: tuple[str, ...]
    x: tuple[float, ...]
    y: tuple[float, ...]
    yaw: tuple[float, ...]
    speed: tuple[float, ...]
    length: tuple[float, ...]
    width: tuple[float, ...]

    @staticmethod
    def empty() -> Neighbours:
        return Neighbours((), (), (), (), (), (), ())

    def __len__(self) -> int:
        return len(self.ids)


_new_neighbours = constructor(Neighbours)


def sumo_angle_to_yaw(angle_deg: float) -> float:
    """SUMO's heading (degrees, 0 = north, clockwise) to yaw (rad, 0 = +x, counter-clockwise)."""
    return math.radians(90.0 - angle_deg)


def yaw_to_sumo_angle(yaw: float) -> float:
    """Yaw (rad, math convention) to SUMO's heading in degrees (0 = north, clockwise)."""
    return (90.0 - math.degrees(yaw)) % 360.0


_libsumo_owner: SumoSession | None = None  # the session holding this process's libsumo simulation
_labels = itertools.count()


def libsumo_in_use() -> bool:
    """True when a session of this process holds the libsumo simulation."""
    return _libsumo_owner is not None and _libsumo_owner.running


def _traci_connection(traci: ModuleType, cmd: list[str], label: str) -> Any:
    """Start ``cmd`` as a TraCI server on a free port and connect to it, polling every 10 ms (60 s at most).

    ``traci.start`` sleeps a whole second before its first retry (SUMO is rarely listening yet when it first
    tries), which made every TraCI start (sumo-gui, an env beside a libsumo one, a greedy evaluation during
    training) cost a second; its "Retrying" lines are not printed here. A port taken in between is retried
    on another one, as ``traci.start`` does.
    """
    for attempt in range(3):
        port = sumolib.miscutils.getFreeSocketPort()
        proc = subprocess.Popen([*cmd, "--remote-port", str(port)])
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                return traci.connect(port, numRetries=6000, proc=proc, waitBetweenRetries=0.01, label=label)
        except traci.TraCIException:  # SUMO exited (e.g. the port was taken)
            proc.wait()
            if attempt == 2:
                raise
        except BaseException:
            proc.kill()
            proc.wait()
            raise
    raise AssertionError("unreachable")


SUMO_APIS = ("libsumo", "traci")
"""How the co-simulation talks to SUMO: ``libsumo`` (SUMO in this process, fast) or ``traci`` (a socket to a
SUMO process; sumo-gui). Not to be confused with a batch's executor (``cosim batch --backend local|ray``)."""


def _sumo_module(sumo_api: str) -> ModuleType:
    if sumo_api == "libsumo":
        import libsumo

        return libsumo
    if sumo_api == "traci":
        import traci

        return traci
    raise ValueError(f"unknown SUMO API {sumo_api!r} (libsumo or traci)")


class SumoSession:
    """One running SUMO simulation for one scenario and seed.

    Parameters: ``ego_length_m`` / ``ego_width_m`` size the ego's SUMO vehicle type; ``ego_by_sumo`` makes
    SUMO's own driver models drive the ego; ``sumo_api`` is ``libsumo`` (in process, fast) or ``traci``
    (socket; ``gui=True`` opens sumo-gui).
    """

    def __init__(
        self,
        scenario: Scenario,
        track: Track,
        seed: int,
        ego_length_m: float,
        ego_width_m: float,
        ego_by_sumo: bool = False,
        sumo_api: str = "libsumo",
        gui: bool = False,
    ) -> None:
        self.scenario, self.track, self.seed = scenario, track, seed
        self.ego_length, self.ego_width = ego_length_m, ego_width_m
        self.ego_by_sumo = ego_by_sumo
        if sumo_api not in SUMO_APIS:
            raise ValueError(f"unknown SUMO API {sumo_api!r} (libsumo or traci)")
        self.requested_api = "traci" if gui else sumo_api
        self.sumo_api = self.requested_api  # the one in use once started (see start)
        self.gui = gui
        self.ts: Any = None
        self._constants: Any = None
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self._sizes: dict[str, tuple[float, float]] = {}
        self.running = False
        self.time = 0.0
        self.named_ids: tuple[str, ...] = tuple(v.id for v in scenario.vehicles)
        self.vclass_of: dict[str, str] = {}  # SUMO vehicle class of each vehicle written to the routes

    # ----------------------------------------------------------------------------------------- set-up
    def _fail(self, what: str, exc: BaseException) -> SumoError:
        return SumoError(f"scenario {self.scenario.name!r}: {what}: {exc}")

    def _write_routes(self, folder: Path) -> Path:
        tr, edges = self.scenario.traffic, self.track.edges
        # SUMO copies a repeated route into every vehicle: repeat only as often as an episode can need
        laps = math.ceil(self.scenario.duration_s * MAX_SPEED_FOR_ROUTES_MPS / self.track.length) + 2
        repeat = min(laps, MAX_ROUTE_REPEAT)
        ego_cls = ego_vclass(self.scenario, self.track)
        routes = []
        for k in range(len(edges)):
            rot = " ".join(edges[k:] + edges[:k])
            routes.append(f'  <route id="loop{k}" edges="{rot}" repeat="{repeat}"/>')
        # named cars placed off their lane centre keep that offset (sublane model; only then, so plain
        # scenarios keep the vType they always had)
        named_lat = ' latAlignment="arbitrary"' if any(v.lateral_offset_m for v in self.scenario.vehicles) else ""
        bg = {t.id: t for t, _ in background_types(self.scenario, self.track)}
        named = {t.id: t for t in (named_type(self.scenario, self.track, k) for k in range(len(self.scenario.vehicles)))}
        speed = f'sigma="{tr.sigma}" speedFactor="normc({tr.speed_factor},{tr.speed_dev},0.2,2.0)"'
        text = "\n".join(
            [
                "<routes>",
                *(f'  <vType id="{t.id}" vClass="{t.vclass}" length="{t.length}" width="{t.width}" {speed}/>'
                  for t in bg.values()),
                *(f'  <vType id="{t.id}" vClass="{t.vclass}" length="{t.length}" width="{t.width}" '
                  f'sigma="0" speedFactor="1"{named_lat}/>' for t in named.values()),
                f'  <vType id="{EGO_TYPE}" vClass="{ego_cls}" length="{self.ego_length}" width="{self.ego_width}" '
                'sigma="0" speedFactor="1" color="1,0,0"/>',
                *routes,
                *self._vehicles_xml(),
                "</routes>",
                "",
            ]
        )
        path = folder / "loop.rou.xml"
        path.write_text(text)
        return path

    def _command(self, routes: Path) -> list[str]:
        scn = self.scenario
        binary = sumolib.checkBinary("sumo-gui" if self.gui else "sumo")
        cmd = [
            binary,
            "-n", str(self.track.net_file),
            "-r", str(routes),
            "--step-length", repr(scn.step_length_s),
            "--seed", str(self.seed),
            "--collision.action", "warn",
            "--collision.check-junctions", "true",
            "--time-to-teleport", "-1",
            "--no-step-log", "true",
            "--no-warnings", "true",
            "--duration-log.disable", "true",
        ]
        if scn.sumo.lateral_resolution_m > 0:
            cmd += ["--lateral-resolution", repr(scn.sumo.lateral_resolution_m)]
        if self.gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
        return cmd + list(scn.sumo.extra_options)

    def _place(self, s: float, lane: int, length_m: float, vclass: str) -> tuple[str, float, int]:
        """(route id, depart position [m], lane) that puts a body of ``length_m`` centred at arc length s.

        SUMO's depart position is the front bumper, so the front goes half a length ahead of s. Where the
        lane does not exist (fewer lanes there) or forbids ``vclass``, the nearest lane that allows it is taken.
        """
        s_front = (s + 0.5 * length_m) % self.track.length
        piece = self.track.pieces[max(bisect.bisect_right([p.s0 for p in self.track.pieces], s_front) - 1, 0)]
        ok = [k for k in range(piece.lanes) if not piece.allowed or vclass in piece.allowed[k]]
        if ok and lane not in ok:
            lane = min(ok, key=lambda k: (abs(k - lane), k))
        edge, lane, pos = self.track.lane_position(s_front, lane)
        return f"loop{self.track.edges.index(edge)}", max(pos, 0.1), lane

    def start(self) -> None:
        """Start SUMO, insert the ego, the named vehicles and the background traffic, step once."""
        self.close()
        self._tmp = tempfile.TemporaryDirectory(prefix="cosim-")
        routes = self._write_routes(Path(self._tmp.name))
        global _libsumo_owner
        # libsumo is taken by another running session of this process: this one gets its own TraCI connection
        self.sumo_api = "traci" if self.requested_api == "traci" or libsumo_in_use() else "libsumo"
        mod = _sumo_module(self.sumo_api)
        self._constants = mod.constants
        try:
            if self.sumo_api == "traci":
                self.ts = _traci_connection(mod, self._command(routes), f"cosim-{os.getpid()}-{next(_labels)}")
            else:
                mod.start(self._command(routes))
                self.ts = mod
                _libsumo_owner = self
        except Exception as exc:  # libsumo gives a bare "Process Error"; say what was being started
            raise self._fail(f"SUMO did not start on net {self.track.net_file}", exc) from None
        self.running = True
        try:
            self.ts.simulationStep()
            self._configure_after_insertion()
        except SumoError:
            raise
        except Exception as exc:
            raise self._fail("setting up the vehicles failed", exc) from None
        self._t_start = self.ts.simulation.getTime()
        self._steps = 0
        self.time = self._t_start

    def _vehicles_xml(self) -> list[str]:
        """The ego, the named vehicles and the background cars as ``<vehicle>`` elements departing at 0.

        The ego and the named vehicles skip SUMO's insertion checks (a scenario may place a stopped car
        close ahead on purpose); background cars keep them and depart at the highest safe speed.
        """
        scn = self.scenario
        ego_s = scn.ego.start_s_m
        ego_lane = self.track.lane_at(scn.ego.lateral_offset_m, ego_s)

        def veh(vid: str, vt: VehicleType, s: float, lane: int, speed: str, checks: bool, lat_m: float = 0.0) -> str:
            route, pos, lane = self._place(s, lane, vt.length, vt.vclass)
            self.vclass_of[vid] = vt.vclass
            extra = "" if checks else ' insertionChecks="none"'
            if lat_m:
                extra += f' departPosLat="{lat_m:.3f}"'
            return (f'  <vehicle id="{vid}" type="{vt.id}" route="{route}" depart="0" departPos="{pos:.2f}" '
                    f'departLane="{lane}" departSpeed="{speed}"{extra}/>')

        ego_t = VehicleType(EGO_TYPE, ego_vclass(scn, self.track), self.ego_length, self.ego_width)
        out = [veh(EGO_ID, ego_t, ego_s, ego_lane, f"{scn.ego.speed_mps:.3f}", False)]
        taken: list[tuple[float, int]] = [(ego_s, ego_lane)]
        for k, v in enumerate(scn.vehicles):
            s = (ego_s + v.ahead_m) % self.track.length
            out.append(veh(v.id, named_type(scn, self.track, k), s, v.lane, f"{v.speed_mps:.3f}", False,
                           v.lateral_offset_m))
            taken.append((s, v.lane))
        slots = self._background_slots(taken)
        for k, ((s, lane), vt) in enumerate(zip(slots, self._background_classes(len(slots)), strict=True)):
            out.append(veh(f"bg{k}", vt, s, lane, "max", True))
        return out

    def _background_classes(self, n: int) -> list[VehicleType]:
        """The type of each of the ``n`` background cars: the shares' counts, in a seeded order."""
        types = background_types(self.scenario, self.track)
        if len(types) == 1:
            return [types[0][0]] * n
        counts = class_counts(tuple(share for _, share in types), n)
        out = [t for (t, _), m in zip(types, counts, strict=True) for _ in range(m)]
        np.random.default_rng([self.seed, 22]).shuffle(out)  # its own stream: the slots' draws stay as they were
        return out

    def _background_slots(self, taken: list[tuple[float, int]]) -> list[tuple[float, int]]:
        """Seeded start slots (arc length [m], lane) for the background cars, evenly spread per lane.

        Cars keep ``clear_ahead_m`` / ``clear_behind_m`` from the ego and 12 m from named vehicles on
        the same lane; a scenario asking for more cars than fit gets a clear error.
        """
        tr, L, lanes = self.scenario.traffic, self.track.length, self.track.lanes
        n = tr.vehicle_count(L)
        if n == 0:
            return []
        rng = np.random.default_rng(self.seed)
        weights = np.asarray(tr.lane_weights if tr.lane_weights else [1.0] * lanes, dtype=float)
        counts = np.floor(weights / weights.sum() * n).astype(int)
        for i in np.argsort(-(weights / weights.sum() * n - counts))[: n - counts.sum()]:
            counts[i] += 1
        ego_s = taken[0][0]
        min_spacing = start_spacing_m(background_types(self.scenario, self.track), MIN_BACKGROUND_SPACING_M)
        named_clear = 12.0 + min_spacing - MIN_BACKGROUND_SPACING_M  # from a named vehicle on the lane [m]
        slots: list[tuple[float, int]] = []
        for lane in range(lanes):
            m = int(counts[lane])
            if m == 0:
                continue
            free = L - tr.clear_ahead_m - tr.clear_behind_m
            spacing = free / m
            if spacing < min_spacing:
                raise SumoError(
                    f"scenario {self.scenario.name!r}: traffic: {n} vehicles do not fit on the "
                    f"{L:.0f} m loop (lane {lane} would need {m} cars {spacing:.1f} m apart, min {min_spacing:g} m)"
                )
            base = ego_s + tr.clear_ahead_m + spacing * (np.arange(m) + 0.5)
            jitter = rng.uniform(-0.25, 0.25, m) * (spacing - min_spacing)
            for s in (base + jitter) % L:
                if any(ln == lane and abs(self.track.delta_s(s, ts_)) < named_clear for ts_, ln in taken[1:]):
                    s = (s + named_clear) % L
                slots.append((float(s), lane))
        return slots

    def _configure_after_insertion(self) -> None:
        ts, scn = self.ts, self.scenario
        loaded = set(ts.vehicle.getIDList())
        missing = [v for v in (EGO_ID, *self.named_ids) if v not in loaded]
        if missing:
            raise SumoError(
                f"scenario {scn.name!r}: SUMO could not insert {missing} (another vehicle too close?)"
            )
        if not self.ego_by_sumo:
            ts.vehicle.setSpeedMode(EGO_ID, 0)
            ts.vehicle.setLaneChangeMode(EGO_ID, 0)
        elif scn.ego.target_speed_mps is not None:  # SUMO's driver keeps the scenario's stated ego speed too
            ts.vehicle.setMaxSpeed(EGO_ID, scn.ego.target_speed_mps)
        for v in scn.vehicles:
            if v.keep_speed:
                ts.vehicle.setSpeed(v.id, v.speed_mps)
            if not v.lane_change:
                ts.vehicle.setLaneChangeMode(v.id, 0)
        if not scn.traffic.lane_change:
            for vid in loaded:
                if vid.startswith("bg"):
                    ts.vehicle.setLaneChangeMode(vid, 0)
        c = self._const()
        ts.vehicle.subscribeContext(
            EGO_ID, c.CMD_GET_VEHICLE_VARIABLE, CONTEXT_RANGE_M, [c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED]
        )

    def _const(self) -> Any:
        return self._constants

    # ----------------------------------------------------------------------------------------- per step
    def move_ego(self, x: float, y: float, yaw: float, speed: float) -> None:
        """Place the ego's centre at (x, y) [m] with heading ``yaw`` [rad] and speed [m/s] for this step."""
        half = 0.5 * self.ego_length
        fx, fy = x + half * math.cos(yaw), y + half * math.sin(yaw)  # SUMO positions the front bumper
        try:
            self.ts.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, yaw_to_sumo_angle(yaw), MOVE_EXACT)
            self.ts.vehicle.setPreviousSpeed(EGO_ID, max(speed, 0.0))
        except Exception as exc:
            raise self._fail(f"moving the ego to ({x:.1f}, {y:.1f}) failed", exc) from None

    def traffic_light(self, tls_id: str) -> tuple[str, float]:
        """SUMO's red-yellow-green state string of traffic light ``tls_id`` and the seconds to its next switch."""
        try:
            tl = self.ts.trafficlight
            return tl.getRedYellowGreenState(tls_id), tl.getNextSwitch(tls_id) - self.ts.simulation.getTime()
        except Exception as exc:
            raise self._fail(f"reading traffic light {tls_id!r} failed", exc) from None

    def step(self) -> None:
        """Advance SUMO by one step."""
        try:
            self.ts.simulationStep()
        except Exception as exc:
            raise self._fail(f"SUMO step at t={self.time:.1f} s failed", exc) from None
        self._steps += 1  # time from a step count, not a running sum: no float drift over long runs
        self.time = round(self._t_start + self._steps * self.scenario.step_length_s, 9)

    def ego_pose(self) -> tuple[float, float, float, float]:
        """The ego's centre (x, y) [m], yaw [rad] and speed [m/s] as SUMO has it."""
        ts = self.ts
        fx, fy = ts.vehicle.getPosition(EGO_ID)
        yaw = sumo_angle_to_yaw(ts.vehicle.getAngle(EGO_ID))
        half = 0.5 * self.ego_length
        return fx - half * math.cos(yaw), fy - half * math.sin(yaw), yaw, ts.vehicle.getSpeed(EGO_ID)

    def neighbours(self) -> Neighbours:
        """Vehicles within 200 m of the ego from the context subscription (ego excluded), body centres."""
        try:
            res = self.ts.vehicle.getContextSubscriptionResults(EGO_ID)
        except Exception as exc:
            raise self._fail("reading the neighbours failed", exc) from None
        c = self._const()
        if _step is not None:  # the compiled port (cosim/_step.c, bit-identical); None: a size not cached yet
            got = _step.neighbours(res, EGO_ID, self._sizes, c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED)
            if got is not None:
                return _new_neighbours(*got)
        return self._neighbours_py(res)

    def _neighbours_py(self, res: dict[str, Any]) -> Neighbours:
        """:meth:`neighbours` from the subscription's results, in Python (the reference and the fallback)."""
        res.pop(EGO_ID, None)
        if not res:
            return Neighbours.empty()
        c = self._const()
        p_, a_, s_ = c.VAR_POSITION, c.VAR_ANGLE, c.VAR_SPEED
        ids = tuple(res)
        xs, ys, yaws, spd, lns, wds = [], [], [], [], [], []
        sizes, cos, sin, rad = self._sizes, math.cos, math.sin, math.radians
        for vid in ids:
            r = res[vid]
            size = sizes.get(vid)
            if size is None:
                size = sizes[vid] = (self.ts.vehicle.getLength(vid), self.ts.vehicle.getWidth(vid))
            fx, fy = r[p_]
            yaw = rad(90.0 - r[a_])
            half = 0.5 * size[0]
            xs.append(fx - half * cos(yaw))
            ys.append(fy - half * sin(yaw))
            yaws.append(yaw)
            spd.append(r[s_])
            lns.append(size[0])
            wds.append(size[1])
        return Neighbours(ids, tuple(xs), tuple(ys), tuple(yaws), tuple(spd), tuple(lns), tuple(wds))

    def sumo_collisions(self) -> list[str]:
        """SUMO's own collision report this step (partners of the ego); a cross-check only."""
        out = []
        for col in self.ts.simulation.getCollisions():
            if col.collider == EGO_ID:
                out.append(col.victim)
            elif col.victim == EGO_ID:
                out.append(col.collider)
        return out

    # ----------------------------------------------------------------------------------------- events
    def change_lane(self, vid: str, lane: int, duration_s: float) -> None:
        self.ts.vehicle.changeLane(vid, lane, duration_s)

    def set_speed(self, vid: str, speed: float) -> None:
        """Hold ``speed`` [m/s]; SUMO reaches it within the vehicle's acceleration and braking limits."""
        self.ts.vehicle.setSpeed(vid, max(speed, 0.0))

    def brake(self, vid: str, decel_mps2: float, speed: float = 0.0) -> None:
        """Brake to ``speed`` [m/s] at ``decel_mps2`` [m/s^2] (its braking limit set to that deceleration)."""
        v = self.ts.vehicle
        v.setEmergencyDecel(vid, max(decel_mps2, 9.0))
        v.setDecel(vid, decel_mps2)
        v.setSpeed(vid, max(speed, 0.0))

    def close(self) -> None:
        """Close SUMO (safe to call twice) and remove the temporary route file."""
        global _libsumo_owner
        if self.running:
            try:
                self.ts.close()
            except Exception:  # noqa: BLE001 - a dead SUMO is closed already
                pass
            self.running = False
        if _libsumo_owner is self:
            _libsumo_owner = None
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __enter__(self) -> SumoSession:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
