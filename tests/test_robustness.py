"""Property tests: NaN, inf and extreme sensor values never give a non-finite or out-of-range command.

Controllers (APF, path tracking, fusion, the fused controller with a DDPG actor) and sensors are fed
hypothesis floats including NaN and +-inf; commands must stay finite and in [-1, 1] and the components must
say when an input was invalid. The world (real SUMO) sanitises NaN / inf commands and records it, and the
episode runner's trace counts it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from agents.apf import APFController, apf_paper
from agents.controllers import FusionController, tracking_for
from agents.ddpg import Actor, ActorInference, DDPGController
from agents.fusion import PAPER_WEIGHTS, fuse
from agents.tracking import PathTrackingController
from cosim.control import NOTHING_EXTRA, Command
from cosim.observation import gym_torcs_sensors, observation_layout, observation_vector
from cosim.registry import ControllerContext, register
from cosim.runner import run_episode
from cosim.scenario import Scenario
from cosim.sensors import N_SECTORS, SENSOR_RANGE_M, TRACK_ANGLES_DEG, TorcsSensors, opponent_sectors
from cosim.world import World

any_float = st.floats(allow_nan=True, allow_infinity=True)  # includes NaN, +-inf, +-1.8e308, subnormals
bad_float = st.sampled_from([math.nan, math.inf, -math.inf])
big = st.floats(min_value=-1e308, max_value=1e308)


def floats_array(n: int, elements: st.SearchStrategy[float] = any_float) -> st.SearchStrategy[np.ndarray]:
    return st.lists(elements, min_size=n, max_size=n).map(lambda v: np.asarray(v, dtype=float))


@st.composite
def sensors(draw: st.DrawFn, opponents: st.SearchStrategy[np.ndarray] | None = None) -> TorcsSensors:
    return TorcsSensors(
        angle=draw(any_float),
        track_pos=draw(any_float),
        track=draw(floats_array(len(TRACK_ANGLES_DEG))),
        opponents=draw(opponents if opponents is not None else floats_array(N_SECTORS)),
        speed_x=draw(any_float),
        speed_y=draw(any_float),
        speed_z=draw(any_float),
        rpm=draw(any_float),
        wheel_spin_vel=draw(floats_array(4)),
        gear=draw(st.integers(-1, 6)),
    )


def _finite(arr: np.ndarray) -> bool:
    return bool(np.isfinite(np.asarray(arr, dtype=float)).all())


def _tracking_inputs_bad(s: TorcsSensors) -> bool:
    return not (math.isfinite(s.angle) and math.isfinite(s.track_pos) and math.isfinite(s.speed_x)
                and _finite(s.wheel_spin_vel))


def assert_command_ok(cmd: Command) -> None:
    assert math.isfinite(cmd.steer) and -1.0 <= cmd.steer <= 1.0, cmd
    assert math.isfinite(cmd.accel) and -1.0 <= cmd.accel <= 1.0, cmd


# ------------------------------------------------------------------------------------------- APF
@settings(max_examples=300, deadline=None)
@given(floats_array(N_SECTORS))
def test_apf_outputs_are_finite_and_bad_readings_counted(opp: np.ndarray) -> None:
    r = apf_paper(opp)
    assert math.isfinite(r.delta_f) and math.isfinite(r.tau_f)
    n_bad = int(np.count_nonzero(~np.isfinite(opp) | (opp < 0)))
    assert r.n_invalid == n_bad
    assert r.invalid == (n_bad > 0)
    cmd = APFController().act(TorcsSensors(0.0, 0.0, np.full(19, 200.0), opp, 0.0, 0.0, 0.0, 0.0, np.zeros(4), 1))
    assert_command_ok(cmd)
    assert cmd.components["apf_invalid"] == float(n_bad)


# ------------------------------------------------------------------------------------------- tracking
@settings(max_examples=300, deadline=None)
@given(st.lists(sensors(), min_size=1, max_size=5))
def test_tracking_commands_stay_finite_and_flag_bad_input(seq: list[TorcsSensors]) -> None:
    ctrl = PathTrackingController()
    for s in seq:  # a sequence: the throttle state must not be poisoned by an earlier bad step
        cmd = ctrl.act(s)
        assert_command_ok(cmd)
        assert all(math.isfinite(v) for v in cmd.components.values()), cmd.components
        assert cmd.components["invalid_input"] == (1.0 if _tracking_inputs_bad(s) else 0.0)


def test_tracking_flags_a_nan_angle_and_recovers() -> None:
    ctrl = PathTrackingController()
    ok = TorcsSensors(0.1, 0.2, np.full(19, 200.0), np.full(36, 200.0), 50.0, 0.0, 0.0, 3000.0, np.zeros(4), 2)
    bad = TorcsSensors(math.nan, 0.2, ok.track, ok.opponents, 50.0, 0.0, 0.0, 3000.0, np.zeros(4), 2)
    assert ctrl.act(ok).components["invalid_input"] == 0.0
    c = ctrl.act(bad)
    assert c.components["invalid_input"] == 1.0
    assert c.steer == pytest.approx(-0.4)  # only the (finite) position term steers
    assert ctrl.act(ok).components["invalid_input"] == 0.0


# ------------------------------------------------------------------------------------------- fusion
@settings(max_examples=300, deadline=None)
@given(st.lists(any_float, min_size=6, max_size=6))
def test_fuse_is_finite_and_flags_non_finite_terms(terms: list[float]) -> None:
    cmd = fuse(*terms, PAPER_WEIGHTS)
    assert_command_ok(cmd)
    bad = any(not math.isfinite(t) for t in terms)
    assert cmd.components["invalid_input"] == (1.0 if bad else 0.0)


FUSION_CTRL: FusionController | None = None


def _fusion() -> FusionController:
    global FUSION_CTRL
    if FUSION_CTRL is None:
        policy = DDPGController(ActorInference.from_actor(Actor(29)), lambda s: observation_vector(s))
        ctx = ControllerContext(speed_limit_mps=20.0, target_speed_mps=16.0, step_length_s=0.1)
        FUSION_CTRL = FusionController("fusion_test", policy, tracking_for(ctx), PAPER_WEIGHTS)
    return FUSION_CTRL


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(sensors(opponents=floats_array(N_SECTORS, st.one_of(any_float, st.floats(0.0, 250.0)))))
def test_fused_controller_with_a_ddpg_actor_is_finite_and_flags_bad_input(s: TorcsSensors) -> None:
    ctrl = _fusion()
    ctrl.reset(0)
    with np.errstate(all="ignore"):
        cmd = ctrl.act(s)
    assert_command_ok(cmd)
    with np.errstate(all="ignore"):
        obs = observation_vector(s)
    opp_bad = bool((~np.isfinite(s.opponents) | (s.opponents < 0)).any())
    expect_flag = (not _finite(obs)) or opp_bad or _tracking_inputs_bad(s)
    if expect_flag:
        assert cmd.components["invalid_input"] == 1.0, cmd.components
    else:
        # all inputs finite and in range: the flag may only come from an overflowing actor output (NaN)
        lc = ctrl.policy.act(s).components  # type: ignore[union-attr]
        actor_bad = not (math.isfinite(lc["delta_l"]) and math.isfinite(lc["tau_l"]))
        assert cmd.components["invalid_input"] == (1.0 if actor_bad else 0.0)


def test_fused_controller_flags_one_nan_range_finder_only() -> None:
    ctrl = _fusion()
    ctrl.reset(0)
    track = np.full(19, 200.0)
    good = TorcsSensors(0.0, 0.0, track, np.full(36, 200.0), 40.0, 0.0, 0.0, 3000.0, np.zeros(4), 2)
    assert ctrl.act(good).components["invalid_input"] == 0.0
    track = track.copy()
    track[3] = math.nan
    c = ctrl.act(TorcsSensors(0.0, 0.0, track, np.full(36, 200.0), 40.0, 0.0, 0.0, 3000.0, np.zeros(4), 2))
    assert c.components["invalid_input"] == 1.0
    assert_command_ok(c)


# ------------------------------------------------------------------------------------------- sensors
@settings(max_examples=500, deadline=None)
@given(any_float, any_float, any_float, st.lists(st.tuples(any_float, any_float), max_size=12))
def test_opponent_sectors_never_raise_and_stay_in_range(ex: float, ey: float, yaw: float,
                                                        cars: list[tuple[float, float]]) -> None:
    xs = np.array([c[0] for c in cars], dtype=float)
    ys = np.array([c[1] for c in cars], dtype=float)
    out = opponent_sectors(ex, ey, yaw, xs, ys)
    assert out.shape == (N_SECTORS,)
    if not (math.isfinite(ex) and math.isfinite(ey) and math.isfinite(yaw)):
        assert np.isnan(out).all()  # no valid reading: the APF then flags every sector invalid
        assert apf_paper(out).n_invalid == N_SECTORS
    elif not cars:
        assert (out == SENSOR_RANGE_M).all()
    else:
        assert ((out >= 0.0) & (out <= SENSOR_RANGE_M)).all()


def test_opponent_sectors_unchanged_for_ordinary_input() -> None:
    # a car 20 m straight ahead, one 10 m to the left; a NaN car is ignored
    out = opponent_sectors(0.0, 0.0, 0.3, np.array([20 * math.cos(0.3), -10 * math.sin(0.3), math.nan]),
                           np.array([20 * math.sin(0.3), 10 * math.cos(0.3), 1.0]))
    assert out[18] == pytest.approx(20.0) and out[9] == pytest.approx(10.0)
    assert np.count_nonzero(out < 200.0) == 2
    # a huge yaw is wrapped: same sectors as the yaw it is equivalent to (within rounding)
    far = opponent_sectors(0.0, 0.0, 0.3 + 2 * math.pi * 1e6, np.array([20 * math.cos(0.3)]),
                           np.array([20 * math.sin(0.3)]))
    assert np.count_nonzero(far < 200.0) == 1


@settings(max_examples=300, deadline=None)
@given(sensors(), st.booleans())
def test_observation_vector_is_finite_exactly_when_its_inputs_are(s: TorcsSensors, opponents: bool) -> None:
    with np.errstate(all="ignore"):
        v = observation_vector(s, gym_torcs_sensors(False, opponents))
    assert v.dtype == np.float32
    assert v.shape == (len(observation_layout(gym_torcs_sensors(False, opponents))),)
    raw = np.concatenate([[s.angle / math.pi], s.track / 200.0, [s.track_pos, s.speed_x / 300.0, s.speed_y / 300.0,
                          s.speed_z / 300.0], s.wheel_spin_vel / 100.0, [s.rpm / 10000.0],
                          s.opponents / 200.0 if opponents else []])
    representable = np.isfinite(raw) & (np.abs(raw) <= np.finfo(np.float32).max)
    assert (np.isfinite(v) == representable).all()
    # what the DDPG controller does with it: never a non-finite observation into the actor, and flagged
    ctrl = DDPGController(lambda o: (assert_finite_obs(o), np.zeros(2, np.float32))[1],
                          lambda x: observation_vector(x, gym_torcs_sensors(False, opponents)))
    with np.errstate(all="ignore"):
        c = ctrl.act(s)
    assert c.components["invalid_obs"] == (0.0 if representable.all() else 1.0)


def assert_finite_obs(o: np.ndarray) -> None:
    assert np.isfinite(o).all()


# ------------------------------------------------------------------------------------------- world
def _scenario(**kw: object) -> Scenario:
    base: dict[str, object] = {"name": "robust", "track": "oval", "duration_s": 3.0,
                               "traffic": {"count": 6}, "ego": {"start_s_m": 100.0, "speed_mps": 10.0}}
    base.update(kw)
    return Scenario.model_validate(base)


def _state_finite(snap) -> bool:  # noqa: ANN001
    e = snap.ego
    vals = [e.x, e.y, e.yaw, e.speed, e.vx, e.vy, snap.proj.s, snap.proj.e, snap.sensors.angle,
            snap.sensors.track_pos, snap.progress_m]
    return all(math.isfinite(v) for v in vals) and _finite(snap.sensors.track) and _finite(snap.sensors.opponents)


def test_world_step_with_nan_and_inf_keeps_the_state_finite_and_records_it() -> None:
    w = World(_scenario(), seed=1)
    try:
        snap = w.reset()
        assert not snap.invalid_input
        for steer, accel in [(math.nan, math.inf), (-math.inf, math.nan), (math.nan, 0.2), (0.0, -math.inf)]:
            snap = w.step(steer, accel)
            assert snap.invalid_input
            assert _state_finite(snap)
            assert -1.0 <= snap.steer <= 1.0 and -1.0 <= snap.accel <= 1.0
        snap = w.step(1e300, -1e300)  # huge but finite: clipped, not invalid
        assert not snap.invalid_input and (snap.steer, snap.accel) == (1.0, -1.0)
        snap = w.step(0.0, 0.0)
        assert not snap.invalid_input and _state_finite(snap)
    finally:
        w.close()


class NanEveryThird:
    """Test-only controller: holds the lane, but emits NaN / inf commands on every third step."""

    name = "test_nan_every_third"
    requirements = NOTHING_EXTRA

    def __init__(self) -> None:
        self.k = 0

    def reset(self, seed: int | None = None) -> None:
        self.k = 0

    def act(self, sensors: TorcsSensors) -> Command:
        self.k += 1
        steer = 3.18 * sensors.angle - 2.0 * sensors.track_pos
        if self.k % 3 == 0:
            return Command(math.nan, math.inf if self.k % 2 else 0.1, {"emitted_bad": 1.0})
        return Command(max(-1.0, min(1.0, steer)), 0.1, {"emitted_bad": 0.0})


@register("test_nan_every_third", "test only: NaN / inf commands on every third step")
def _make_nan_every_third(ctx: ControllerContext) -> NanEveryThird:
    return NanEveryThird()


def test_run_episode_stops_at_the_first_invalid_command() -> None:
    """A NaN / inf command is never driven on as if fine (issue 25): the run stops there, status invalid."""
    res = run_episode(_scenario(duration_s=3.0), "test_nan_every_third", seed=0)
    tr = res.trace
    assert len(tr) == 2  # the third command is the first NaN one
    assert res.summary["status"] == "invalid"
    assert "step 2" in res.summary["error"] and "steer = nan" in res.summary["error"]
    assert int(tr["emitted_bad"].sum()) == 0 == int(tr["invalid_input"].sum())
    for col in ("x", "y", "yaw", "speed", "steer", "accel", "track_pos"):
        assert np.isfinite(tr[col].to_numpy(dtype=float)).all(), col
