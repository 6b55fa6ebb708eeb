"""The compiled step arithmetic (cosim/_step.c) gives exactly the Python versions' results (0 ulp).

Each compiled function is a port of a Python function kept as the reference and the fallback: the single-track
step, the contacts, the opponent sectors, the nearby rows and the projection walk. They are compared on
random inputs (including touching and overlapping bodies, standstill, wheel spin, off-road points) and on a
real 30-vehicle SUMO episode, run once with the extension and once without it: every snapshot is equal.
"""

from __future__ import annotations

import dataclasses
import math
import random

import numpy as np
import pytest

from cosim import collisions, dynamics, sensors, session, world
from cosim.collisions import Box
from cosim.geometry import frame
from cosim.session import Neighbours
from cosim.tracks import load_track

MODULES = (dynamics, collisions, sensors, world, frame, session)


def without_extension(monkeypatch: pytest.MonkeyPatch) -> None:
    for mod in MODULES:
        monkeypatch.setattr(mod, "_step", None)


def test_the_extension_is_built() -> None:
    assert all(mod._step is not None for mod in MODULES), "cosim._step not built: pip install -e . compiles it"


def test_hypot_is_pythons() -> None:
    from cosim import _step

    rng = random.Random(3)
    for _ in range(100_000):
        a, b = (rng.uniform(-300, 300) * 10.0 ** rng.randint(-4, 4) for _ in range(2))
        assert _step.hypot(a, b) == math.hypot(a, b), (a, b)
    for a, b in ((0.0, 0.0), (-0.0, 3.0), (math.inf, math.nan), (math.nan, 1.0), (1e-320, 3e-321), (3.0, 4.0)):
        assert repr(_step.hypot(a, b)) == repr(math.hypot(a, b))


def test_neighbour_read_is_the_python_one() -> None:
    from types import SimpleNamespace

    rng = random.Random(4)
    c = SimpleNamespace(VAR_POSITION=0x42, VAR_ANGLE=0x43, VAR_SPEED=0x40)
    s = SimpleNamespace(_sizes={}, _const=lambda: c)
    for n in (0, 1, 12, 60):
        res = {f"bg{i}": {0x42: (rng.uniform(-500, 500), rng.uniform(-500, 500)), 0x43: rng.uniform(0, 360),
                          0x40: rng.uniform(0, 40)} for i in range(n)}
        res["ego"] = {0x42: (0.0, 0.0), 0x43: 0.0, 0x40: 0.0}
        s._sizes.update({vid: (rng.choice([4.5, 12.0]), 1.8) for vid in res})
        fast = session._step.neighbours(dict(res), "ego", s._sizes, 0x42, 0x43, 0x40)
        assert fast is not None and session.Neighbours(*fast) == session.SumoSession._neighbours_py(s, dict(res))
    assert session._step.neighbours({"new": {0x42: (1.0, 2.0), 0x43: 0.0, 0x40: 0.0}}, "ego", {}, 0x42, 0x43,
                                    0x40) is None  # size unknown: the Python version asks SUMO


def random_state(rng: random.Random) -> dynamics.VehicleState:
    return dynamics.VehicleState(
        rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-4, 4),
        rng.choice([0.0, rng.uniform(0, 3), rng.uniform(3, 6), rng.uniform(0, 70)]), rng.uniform(-3, 3),
        rng.uniform(-1.5, 1.5), rng.randint(-1, 8), 1000.0, tuple(rng.uniform(0, 250) for _ in range(4)),
        rng.uniform(-0.4, 0.4))


def test_single_track_step_is_the_python_one() -> None:
    rng = random.Random(0)
    params = [dynamics.VehicleParams(), dynamics.VehicleParams(mu=0.4, mass=1100.0, gear_ratios=(3.0, 2.0, 1.4),
                                                               torque_curve_rpm=(900.0, 7000.0),
                                                               torque_curve_nm=(100.0, 120.0))]
    for _ in range(20_000):
        p, s = rng.choice(params), random_state(rng)
        steer, accel = rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)
        dt = rng.choice([0.01, 0.02, 0.05, 0.1, 0.2, 0.37])
        assert dynamics.step(p, s, steer, accel, dt) == dynamics._step_py(p, s, steer, accel, dt)
    p = params[0]
    a = b = dynamics.initial_state(p, 0.0, 0.0, 0.3, 0.0)
    for k in range(3000):  # a trajectory: launch, spin, braking, full lock
        cmd = (math.sin(k / 50), math.cos(k / 70))
        a, b = dynamics.step(p, a, *cmd, 0.05), dynamics._step_py(p, b, *cmd, 0.05)
        assert a == b
    for bad in (math.nan, math.inf):  # commands: sanitised alike
        assert dynamics.step(p, a, bad, bad, 0.05) == dynamics._step_py(p, a, bad, bad, 0.05)


def random_neighbours(rng: random.Random, ex: float, ey: float, n: int) -> Neighbours:
    xs, ys = [], []
    for _ in range(n):
        r = rng.choice([rng.uniform(0, 6), rng.uniform(0, 20), rng.uniform(0, 250)])
        a = rng.uniform(-math.pi, math.pi)
        xs.append(ex + r * math.cos(a))
        ys.append(ey + r * math.sin(a))
    return Neighbours(tuple(f"v{i}" for i in range(n)), tuple(xs), tuple(ys),
                      tuple(rng.uniform(-4, 4) for _ in range(n)), tuple(rng.uniform(0, 40) for _ in range(n)),
                      tuple(rng.choice([4.5, 4.5, 12.0, 3.0]) for _ in range(n)),
                      tuple(rng.choice([1.8, 1.8, 2.5]) for _ in range(n)))


def python_sectors(ex: float, ey: float, eyaw: float, nb: Neighbours) -> np.ndarray:
    """opponent_sectors with the compiled port switched off for the call."""
    saved, sensors._step = sensors._step, None
    try:
        return sensors.opponent_sectors(ex, ey, eyaw, nb.x, nb.y)
    finally:
        sensors._step = saved


def test_contacts_sectors_and_nearby_are_the_python_ones() -> None:
    from cosim import _step

    rng = random.Random(1)
    touching = handed_back = in_contact = 0
    for _ in range(4000):
        ex, ey, eyaw = rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-4, 4)
        nb = random_neighbours(rng, ex, ey, rng.randint(0, 40))
        if nb.ids and rng.random() < 0.1:  # a body exactly touching the ego's front: the Python path decides
            nb = Neighbours(nb.ids, (ex + 4.5 * math.cos(eyaw), *nb.x[1:]), (ey + 4.5 * math.sin(eyaw), *nb.y[1:]),
                            (eyaw, *nb.yaw[1:]), nb.speed, (4.5, *nb.length[1:]), (1.8, *nb.width[1:]))
            touching += 1
        ego = Box(ex, ey, eyaw, rng.choice([4.5, 5.0]), rng.choice([1.8, 2.0]))
        evx, evy = rng.uniform(-40, 40), rng.uniform(-5, 5)
        for margin in (10.0, 0.5):
            fast = collisions.check_contacts(ego, evx, evy, nb, margin)
            assert fast == collisions._check_contacts_py(ego, evx, evy, nb, margin)
            handed_back += _step.contacts(ego.x, ego.y, ego.yaw, ego.length, ego.width, evx, evy, nb.x, nb.y, nb.yaw,
                                          nb.speed, nb.length, nb.width, margin) is None
            in_contact += bool(fast.partners)
        fast_s = sensors.opponent_sectors(ex, ey, eyaw, nb.x, nb.y)
        assert fast_s.tobytes() == python_sectors(ex, ey, eyaw, nb).tobytes()
        st = dynamics.VehicleState(ex, ey, eyaw, evx, evy)
        assert world._nearby(st, nb, fast.gaps) == world._nearby_py(st, nb, fast.gaps)
    # touching bodies go to the Python reference; overlapping ones are found by the port itself
    assert touching > 100 and handed_back > 10 and in_contact > handed_back


def test_sector_and_contact_guards_behave_as_before(monkeypatch: pytest.MonkeyPatch) -> None:
    nb = Neighbours(("a", "b"), (1.0, math.nan), (2.0, 3.0), (0.0, 0.0), (1.0, 1.0), (4.5, 4.5), (1.8, 1.8))
    cases = [(0.0, 0.0, 0.0), (math.nan, 0.0, 0.0), (0.0, 0.0, 5e3), (0.0, 0.0, math.inf)]
    fast = [sensors.opponent_sectors(*c, nb.x, nb.y) for c in cases]
    without_extension(monkeypatch)
    slow = [sensors.opponent_sectors(*c, nb.x, nb.y) for c in cases]
    for f, s in zip(fast, slow, strict=True):
        assert f.tobytes() == s.tobytes()


@pytest.mark.parametrize("name", ["oval", "roadcourse", "narrow"])
def test_projection_walk_is_the_python_one(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    track = load_track(name)
    rng = np.random.default_rng(5)
    cases = []
    for _ in range(3000):
        s = float(rng.uniform(0, track.length))
        x, y, h = track.pose_at(s, float(rng.uniform(-2.5, 2.5)) * track.width)
        hint = (s + float(rng.choice([0.0, rng.normal(0, 5), rng.normal(0, 60)]))) % track.length
        cases.append((x, y, h, hint))
    fast = [track.project(*c) for c in cases]
    without_extension(monkeypatch)
    assert [track.project(*c) for c in cases] == fast


def episode(steps: int) -> list:
    from benchmarks.cosim_speed import bench_scenario
    from cosim.registry import make_controller
    from cosim.runner import controller_context

    scn = bench_scenario(30, steps)
    ctrl = make_controller("fusion", controller_context(scn))
    w = world.World(scn, seed=3, requirements=ctrl.requirements)
    out = []
    try:
        snap = w.reset()
        ctrl.reset(3)
        for _ in range(steps):
            cmd = ctrl.act(snap.sensors)
            snap = w.step(cmd.steer, cmd.accel)
            out.append(snap)
    finally:
        w.close()
    return out


def same_snapshot(a: world.Snapshot, b: world.Snapshot) -> bool:
    sa, sb = a.sensors, b.sensors
    arrays = ("track", "opponents", "wheel_spin_vel")
    return (all(getattr(sa, k).tobytes() == getattr(sb, k).tobytes() for k in arrays)
            and all(getattr(sa, k) == getattr(sb, k) for k in sa.__slots__ if k not in (*arrays, "focus", "readings"))
            and (a.ego, a.proj, a.neighbours, a.contact, a.new_collision, a.progress_m)
            == (b.ego, b.proj, b.neighbours, b.contact, b.new_collision, b.progress_m))


def test_a_sumo_episode_is_identical_with_and_without_the_extension(monkeypatch: pytest.MonkeyPatch) -> None:
    fast = episode(400)
    without_extension(monkeypatch)
    slow = episode(400)
    assert len(fast) == len(slow) == 400
    assert all(same_snapshot(a, b) for a, b in zip(fast, slow, strict=True))
    assert any(s.sensors.nearby for s in fast) and any(s.contact.gaps for s in fast)


def test_fast_record_constructors_build_the_classes_objects(monkeypatch: pytest.MonkeyPatch) -> None:
    import pickle

    from cosim import records
    from cosim.geometry import Projection
    from cosim.sensors import Frame, TorcsSensors

    st = dynamics.VehicleState(1.0, 2.0, 0.3, 4.0, 0.1, 0.01, 2, 3000.0, (1.0, 2.0, 3.0, 4.0), 0.05)
    nb = Neighbours(("a",), (1.0,), (2.0,), (0.1,), (3.0,), (4.5,), (1.8,))
    proj = Projection(10.0, 0.5, 0.01, 0.002, 3)
    contact = collisions.Contact(("a",), 0.0, "a", 1.5, (2.0,), (0.0,), ("side",))
    sensors_kw = dict(angle=0.1, track_pos=0.2, track=np.zeros(19), opponents=np.zeros(36), speed_x=1.0,
                      speed_y=0.0, speed_z=0.0, rpm=1000.0, wheel_spin_vel=np.zeros(4), gear=1)
    cases = [
        (dynamics.VehicleState, (1.0, 2.0, 0.3), {"vx": 4.0, "gear": 3}),  # defaults filled alike
        (Neighbours, tuple(getattr(nb, k) for k in nb.__slots__), {}),
        (Projection, (10.0, 0.5, 0.01, 0.002, 3), {}),
        (collisions.Contact, (("a",), 0.0, "a", 1.5, (2.0,)), {}),
        (TorcsSensors, (), sensors_kw),
        (Frame, (0.5, st, proj, None, nb, contact), {}),
    ]
    for cls, args, kw in cases:
        make = records.constructor(cls)
        assert make is not cls  # the compiled builder is in use
        a, b = make(*args, **kw), cls(*args, **kw)
        assert type(a) is cls and repr(a) == repr(b)
        assert pickle.loads(pickle.dumps(a)).__repr__() == repr(b)
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(a, cls.__slots__[0], 1)
    s1, s2 = records.constructor(TorcsSensors)(**sensors_kw), records.constructor(TorcsSensors)(**sensors_kw)
    assert s1.extras == {} and s1.extras is not s2.extras  # default factories: a fresh one each time
    with pytest.raises(TypeError):
        records.constructor(TorcsSensors)(angle=0.1)  # missing fields: the class's own error kind
    monkeypatch.setattr(records, "_step", None)
    assert records.constructor(TorcsSensors) is TorcsSensors  # no extension: the class itself



def test_the_observation_of_built_in_sensors_is_the_encoded_one(monkeypatch: pytest.MonkeyPatch) -> None:
    from cosim import observation as ob
    from cosim.sensors import FOCUS, OPPONENTS, TorcsSensors

    rng = np.random.default_rng(2)
    layouts = [ob.BASE_SENSORS, ob.gym_torcs_sensors(focus=True, opponents=True), (OPPONENTS, FOCUS),
               list(ob.BASE_SENSORS)]

    def random_sensors(k: int) -> TorcsSensors:
        def arr(n: int) -> np.ndarray:
            a = rng.normal(0, 300, n)
            a[rng.random(n) < 0.1] = rng.choice([np.nan, np.inf, -np.inf, -0.0])
            return a
        focus = None if k % 3 == 0 else arr(5)
        return TorcsSensors(
            angle=float(rng.normal()) if k % 5 else np.float64(rng.normal()), track_pos=float(rng.normal()),
            track=arr(19) if k % 7 else arr(19).astype(np.float32), opponents=arr(36), speed_x=float(rng.normal(0, 90)),
            speed_y=float(rng.normal()), speed_z=0.0, rpm=float(rng.uniform(1000, 7000)) if k % 4 else 3000,
            wheel_spin_vel=arr(4) if k % 11 else arr(3), gear=1, focus=focus)

    cases = [random_sensors(k) for k in range(600)]
    fast = [[ob.observation_vector(c, layout) for layout in layouts] for c in cases]
    monkeypatch.setattr(ob, "_step", None)
    monkeypatch.setattr(ob, "_PLANS", {})
    for c, got in zip(cases, fast, strict=True):
        for layout, f in zip(layouts, got, strict=True):
            slow = ob.observation_vector(c, layout)
            assert f.dtype == slow.dtype == np.float32 and f.shape == slow.shape and f.tobytes() == slow.tobytes()


def test_the_paper_apf_sums_are_the_python_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    from agents import apf
    from cosim import kernels

    rng = np.random.default_rng(3)
    params = [apf.PAPER_APF, apf.APFParams(eta=2.0, min_distance_m=0.1, k_fx=3.0)]
    cases = []
    for _ in range(3000):
        d = np.full(36, 200.0)
        k = rng.integers(0, 12)
        d[rng.choice(36, k, replace=False)] = rng.choice([rng.uniform(0, 200), rng.uniform(0, 2), 0.0, -1.0, np.nan,
                                                          np.inf, 250.0], k)
        cases.append(d)
    fast = [apf.apf_paper(d, p) for d in cases for p in params]
    monkeypatch.setattr(kernels, "_step", None)
    assert fast == [apf.apf_paper(d, p) for d in cases for p in params]
    assert any(r.n_vehicles for r in fast) and any(r.n_invalid for r in fast)


def test_all_finite_is_numpys() -> None:
    from cosim import _step

    rng = np.random.default_rng(4)
    for dtype in (np.float32, np.float64):
        for n in (0, 1, 29, 100):
            a = rng.normal(0, 1e3, n).astype(dtype)
            if n and rng.random() < 0.7:
                a[rng.integers(n)] = rng.choice([np.nan, np.inf, -np.inf])
            assert _step.all_finite(a) == bool(np.isfinite(a).all())
    assert _step.all_finite(np.zeros(3, dtype=np.int64)) is None  # other dtypes: numpy decides
    assert _step.all_finite(np.zeros((3, 2))[:, 0]) is None  # not contiguous
