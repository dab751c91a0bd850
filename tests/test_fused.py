"""The walker's step kernel (exo_gait/rollout/kernel.py) fused into MuJoCo's step (rollout/fused.py)
against the same kernel run before each one-step batch call (the stepped path)."""
import mujoco
import numpy as np
import pytest

from exo_gait.control.reflex_params import GH2010, load_params, reflex_file_for
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, walk

CONDITIONS = ["healthy", "short_hamstring", "weak_hamstring", "healthy", "weak_iliopsoas", "healthy"]


def walker(persistent=True, delay_jitter=0.0, nthread=2, fused=True) -> Walker:
    params = np.stack([load_params(reflex_file_for(c)) for c in CONDITIONS])
    params[3, GH2010.index("liftoff_fade_load")] = 0.4  # one walk with the trailing vasti fading
    config = WalkConfig(init_noise=0.01, sim=SimConfig(nthread=nthread, persistent=persistent),
                        delay_jitter=delay_jitter, jitter_seed=5, fused=fused)
    w = Walker(CONDITIONS, params, config)
    w.reset(None, np.random.default_rng(3))
    w.push([1, 4], 0.4, [15.0, -15.0])
    return w


def state(w: Walker) -> dict:
    s = w.sim
    return {"qpos": s._qpos.copy(), "qvel": s._qvel.copy(), "lce": s.muscles.state.lce.copy(),
            "act": s.muscles.state.act.copy(), "history": w.state.history.copy(),
            "leg_state": w.state.leg_state.copy(), "excitation": s.excitation.copy(),
            "ctrl": s._ctrl.copy(), "time": s.time}


def torques(k: int) -> np.ndarray:
    return np.random.default_rng(k).normal(0.0, 8.0, (len(CONDITIONS), 4))


def test_a_fused_period_is_bit_identical_to_ten_steps():
    fused, stepped = walker(), walker(fused=False)
    for k in range(80):  # 0.8 s: pushes, gait-state changes, exo torques
        fused.advance(torques(k), 10)
        for _ in range(10):
            stepped.step(torques(k))
    assert fused._fused and stepped._fused is False  # each path ran
    walking = ~stepped.fallen
    assert walking.sum() >= 3
    a, b = state(fused), state(stepped)
    for key in a:
        assert np.array_equal(a[key][walking], b[key][walking]), key
    assert np.array_equal(fused.fallen, stepped.fallen)
    assert np.array_equal(fused.fall_time, stepped.fall_time, equal_nan=True)
    assert mujoco.get_mjcb_control() is None  # the callback is only installed during the call


def test_a_non_finite_torque_fails_only_its_simulation():
    fused, stepped = walker(), walker(fused=False)
    bad = torques(0)
    bad[2, 1] = np.nan
    fell = fused.advance(bad, 10)
    for _ in range(10):
        stepped.step(bad)
    assert list(fell) == [2] and fused.fallen[2]
    others = np.arange(len(CONDITIONS)) != 2
    assert np.array_equal(state(fused)["qpos"][others], state(stepped)["qpos"][others])
    assert np.isfinite(fused.sim._qpos).all()


def test_a_non_finite_excitation_neutralizes_the_torque_too_on_both_paths():
    """A NaN gain makes one simulation's excitations NaN: on both paths it gets minimal
    excitations and no exoskeleton torque, is reported as diverged, and the others go on."""
    walkers = []
    for fused in (True, False):
        w = walker(fused=fused)
        params = w.params.copy()
        params[2, GH2010.index("S00111.soleus.KF")] = np.nan
        w.set_params(params)
        fell = w.advance(np.full((len(CONDITIONS), 4), 20.0), 10)
        assert list(fell) == [2] and w.fallen[2]
        assert np.all(w.sim.exo_torque[2] == 0.0) and np.all(w.sim._ctrl[2, 14:] == 0.0)
        assert np.all(w.sim.excitation[2] == 0.01)
        assert np.all(w.sim.exo_torque[np.arange(len(CONDITIONS)) != 2] == 20.0)
        walkers.append(w)
    others = np.arange(len(CONDITIONS)) != 2
    a, b = (state(w) for w in walkers)
    for key in a:
        assert np.array_equal(a[key][others], b[key][others]), key


def test_the_physics_half_neutralizes_a_non_finite_excitation_as_the_walker_does():
    from exo_gait.physics.sim import BatchSim

    sim = BatchSim(2)
    excitation = np.full((2, 14), 0.05)
    excitation[1, 3] = np.nan
    assert sim.step(excitation, np.full((2, 4), 10.0)).tolist() == [1]
    assert np.all(sim.exo_torque[1] == 0.0) and np.all(sim.excitation[1] == 0.01)
    assert np.all(sim.exo_torque[0] == 10.0)


def test_delay_jitter_runs_fused_bit_identical_to_the_stepped_path():
    a, b = walker(delay_jitter=0.002), walker(delay_jitter=0.002, fused=False)
    for k in range(20):
        a.advance(torques(k), 10)
        for _ in range(10):
            b.step(torques(k))
    assert a._fused and b._fused is False
    sa, sb = state(a), state(b)
    for key in sa:
        assert np.array_equal(sa[key], sb[key]), key


def test_shared_mjdata_takes_the_stepped_path():
    a, b = walker(persistent=False), walker()
    for k in range(20):
        a.advance(torques(k), 10)
        b.advance(torques(k), 10)
    assert a._fused is False and b._fused
    assert np.array_equal(state(a)["qpos"], state(b)["qpos"])


def test_another_model_steps_untouched_beside_a_fused_walk_in_another_thread():
    """The callback is process-wide; a user's model stepped in another thread while a fused walk
    runs must neither crash (its userdata is not read: it has none) nor change."""
    import threading

    xml = '<mujoco><worldbody><body pos="0 0 1"><freejoint/><geom size="0.1" mass="1"/></body></worldbody></mujoco>'

    def fall(m, nstep=4000):
        d = mujoco.MjData(m)
        d.qvel[:] = [0.3, 0.0, 0.0, 0.1, 0.2, 0.0]
        for _ in range(nstep):
            mujoco.mj_step(m, d)
        return d.qpos.copy()

    m = mujoco.MjModel.from_xml_string(xml)
    alone = fall(m)
    beside = {}
    thread = threading.Thread(target=lambda: beside.update(q=fall(m)))
    a, b = walker(), walker(fused=False)
    thread.start()
    for k in range(30):
        a.advance(torques(k), 10)
        b.advance(torques(k), 10)
    thread.join()
    assert np.array_equal(beside["q"], alone)
    sa, sb = state(a), state(b)
    for key in sa:
        assert np.array_equal(sa[key], sb[key]), key
    assert mujoco.get_mjcb_control() is None


def test_a_callback_of_the_users_is_left_in_place_and_the_walk_steps():
    """A C control callback a user installed stays installed and keeps being called; the walk
    then takes the stepped path, with the same result."""
    import numba as nb
    from numba import types

    from exo_gait.rollout.kernel import i64_ptr

    calls = np.zeros(1, dtype=np.int64)
    address = calls.ctypes.data

    @nb.cfunc(types.void(types.intp, types.intp))
    def mine(m, d):
        nb.carray(i64_ptr(address), (1,))[0] += 1

    a, b = walker(), walker(fused=False)
    mujoco.set_mjcb_control(mine.ctypes)
    installed = mujoco.get_mjcb_control()
    try:
        for k in range(3):
            a.advance(torques(k), 10)
            b.advance(torques(k), 10)
        assert mujoco.get_mjcb_control() == installed
    finally:
        mujoco.set_mjcb_control(None)
    assert calls[0] == 2 * 3 * 10 * len(CONDITIONS)  # every physics step of both walkers
    assert np.array_equal(state(a)["qpos"], state(b)["qpos"])


def test_two_walkers_in_two_threads_share_the_callback():
    import threading

    a, b = walker(nthread=1), walker(nthread=1)
    ref = walker(fused=False, nthread=1)
    for k in range(20):
        ref.advance(torques(k), 10)
    threads = [threading.Thread(target=lambda w=w: [w.advance(torques(k), 10) for k in range(20)]) for w in (a, b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for w in (a, b):
        assert np.array_equal(state(w)["qpos"], state(ref)["qpos"])
    assert mujoco.get_mjcb_control() is None


@pytest.mark.parametrize("nthread", [1, 2])
def test_walk_records_the_same_gait_fused_and_stepped(nthread):
    """walk() advances one record period per call, fused or stepped."""
    runs = [walk(walker(fused=f, nthread=nthread), 1.5, exo_policy=lambda obs: 5.0 * np.tanh(obs[:, 3:7]))
            for f in (True, False)]
    fast, slow = runs
    assert np.array_equal(fast.fall_time, slow.fall_time, equal_nan=True)
    walking = ~fast.fell
    assert walking.sum() >= 3
    assert np.array_equal(fast.q[walking], slow.q[walking])
    assert np.array_equal(fast.exo_torque[walking], slow.exo_torque[walking])


def test_an_unknown_mjdata_layout_falls_back_to_the_step_path_with_a_warning(monkeypatch):
    import exo_gait.rollout.fused as fused

    def unknown():
        raise RuntimeError("fused step: mjData fields ['qpos'] not found")

    monkeypatch.setattr(fused, "mjdata_offsets", unknown)
    a, b = walker(), walker(fused=False)
    with pytest.warns(UserWarning, match="walking on the stepped path instead"):
        a.advance(torques(0), 10)
    b.advance(torques(0), 10)
    assert a._fused is False
    assert np.array_equal(state(a)["qpos"], state(b)["qpos"])


# The mjData layout: MuJoCo's public header, the version it was validated on, and the probe check

@pytest.fixture
def fresh_layout():
    """The validated offsets are cached per process: recompute them in this test and after it."""
    import exo_gait.rollout.fused as fused

    fused._validated_offsets.cache_clear()
    yield fused
    fused._validated_offsets.cache_clear()


def advance_or_step(fused_walker, stepped_walker, periods=5):
    for k in range(periods):
        fused_walker.advance(torques(k), 10)
        for _ in range(10):
            stepped_walker.step(torques(k))


def assert_falls_back_to_the_stepped_path() -> None:
    """A fused walker that cannot trust the mjData layout warns, takes the stepped path and walks
    exactly as a stepped walker does."""
    a, b = walker(), walker(fused=False)
    with pytest.warns(UserWarning, match="walking on the stepped path instead"):
        advance_or_step(a, b)
    assert a._fused is False
    sa, sb = state(a), state(b)
    for key in sa:
        assert np.array_equal(sa[key], sb[key]), key


def test_the_offsets_are_the_public_headers_layout(fresh_layout):
    import ctypes

    fused = fresh_layout
    assert fused.check_mujoco_version() == mujoco.__version__
    layout = fused.mjdata_layout()
    header = fused._header_field_names()
    assert header is not None and list(layout) == header  # the wheel's include/mujoco/mjdata.h, in order
    offsets = fused.mjdata_offsets()
    names = list(fused.FIELDS) + ["time"]
    assert offsets == tuple(layout[f][0] for f in names)
    assert all(layout[f][2] == "pointer" for f in fused.FIELDS)
    assert max(offsets) < ctypes.sizeof(fused._c_struct("mjData"))
    d = mujoco.MjData(fused.load_model())  # the header's offsets hold the bindings' arrays
    for f, offset in zip(fused.FIELDS, offsets):
        assert ctypes.c_void_p.from_address(d._address + offset).value == getattr(d, f).ctypes.data, f


def test_an_unvalidated_mujoco_version_walks_the_step_path_reading_nothing(fresh_layout, monkeypatch):
    fused = fresh_layout
    monkeypatch.setattr(fused, "VALIDATED_VERSIONS", frozenset({"3.3.7"}))

    def no_probe(*args):
        raise AssertionError("an unvalidated MuJoCo's memory was read")

    monkeypatch.setattr(fused, "_check_probe", no_probe)
    monkeypatch.setattr(fused, "mjdata_layout", no_probe)
    with pytest.raises(RuntimeError, match="not a version"):
        fused.mjdata_offsets()
    assert_falls_back_to_the_stepped_path()
    assert mujoco.get_mjcb_control() is None


def test_a_layout_the_probe_refutes_walks_the_step_path(fresh_layout, monkeypatch):
    fused = fresh_layout
    real = fused.mjdata_layout

    def swapped():  # another MuJoCo's struct: qpos and qvel trade places
        layout = dict(real())
        layout["qpos"], layout["qvel"] = layout["qvel"], layout["qpos"]
        return layout

    monkeypatch.setattr(fused, "mjdata_layout", swapped)
    with pytest.raises(RuntimeError, match="mjData.qpos is not at byte"):
        fused.mjdata_offsets()
    assert_falls_back_to_the_stepped_path()


def test_userdata_holds_a_context_slot_not_an_address():
    import exo_gait.rollout.fused as fused

    w = walker()
    w.advance(torques(0), 10)
    assert w._fused
    ud = w.sim.batch.bind("userdata")
    assert np.all(ud[:, 0] == 0.0)  # untagged between calls: a stray mj_step does nothing
    assert np.all((ud[:, 2] >= 0) & (ud[:, 2] < fused.N_SLOTS) & (ud[:, 2] == np.rint(ud[:, 2])))
    assert np.array_equal(ud[:, 1], np.arange(w.nsim))
    assert not fused._SLOTS.any()  # the slot is released after the call


# The drive inside the fused step (exo_gait.control.actuator.drive_row), against stepping it

def _drive(kind: str, w: Walker, seed: int = 7):
    """A drive for walker `w`: "realistic" (params/actuator/realistic.yaml: 20 ms latency, longer than
    a 10 ms period, 15 Hz, 1000 N·m/s, friction), or "randomized" (params/train/wearable.yaml's
    ranges around it, drawn per simulation: latencies 10-30 ms) with its draw function."""
    from exo_gait.control import actuator
    from exo_gait.learning.randomization import RandomizeConfig, RandomizedDrive

    real = actuator.load_actuator("realistic")
    dt = w.sim.config.dt
    if kind == "realistic":
        return actuator.init_state(real, w.nsim, dt), None
    ranges = RandomizeConfig(latency_s=(0.01, 0.03), bandwidth_hz=(10.0, 30.0), rate_limit_nm_per_s=(600.0, 2000.0),
                             friction_scale=(0.5, 2.0))
    drive = RandomizedDrive(real, ranges, w.nsim, dt)
    rng = np.random.default_rng(seed)
    drive.draw(np.arange(w.nsim), rng)
    return drive.state, lambda ids: drive.draw(ids, rng)


@pytest.mark.parametrize("kind", ["realistic", "randomized"])
def test_a_drive_in_the_fused_step_is_bit_identical_to_stepping_it(kind):
    """Control periods through a drive as one compiled call each (actuator.advance) against one
    actuator.step and one single-step advance per physics step (actuator.advance_by_steps): the
    same q, qd, applied torque and drive state, across a latency longer than a period, a reset of
    some simulations in mid-walk, and periods with only some simulations active."""
    from exo_gait.control import actuator

    fused, stepped = walker(), walker(fused=False)
    (fd, fdraw), (sd, sdraw) = _drive(kind, fused), _drive(kind, stepped)
    period = int(round(0.01 / fused.sim.config.dt))
    assert fd.lag.max() > period  # commands still in flight at a period's end
    if kind == "randomized":
        assert len(set(fd.lag)) > 1 and len(set(fd.params[:, 0])) == fused.nsim
    applied = []
    for k in range(12):
        if k == 5:  # a reset in mid-walk: new draws, the drive and the walk of two simulations restart
            for w, d, draw in ((fused, fd, fdraw), (stepped, sd, sdraw)):
                if draw is not None:
                    draw(np.array([1, 3]))
                w.reset([1, 3], np.random.default_rng(11))
                actuator.reset(d, [1, 3])
        active = np.array([0, 2, 3, 5]) if k in (8, 9) else None
        command = torques(k) * 2.0
        actuator.advance(fused, fd, command, period, active)
        actuator.advance_by_steps(stepped, sd, command, period, active)
        a, b = state(fused), state(stepped)
        for key in a:
            assert np.array_equal(a[key], b[key]), (k, key)
        assert np.array_equal(fused.sim.q, stepped.sim.q) and np.array_equal(fused.sim.qd, stepped.sim.qd), k
        assert np.array_equal(fused.sim.exo_torque, stepped.sim.exo_torque), k
        for name in ("ring", "head", "filtered", "last"):
            assert np.array_equal(getattr(fd, name), getattr(sd, name)), (k, name)
        applied.append(fused.sim.exo_torque.copy())
    assert fused._fused  # the fused path ran
    assert np.array_equal(fused.fallen, stepped.fallen)
    applied = np.array(applied)
    assert np.all(np.abs(applied[0]) < 3.0)  # the first period: no command arrived yet, friction alone
    assert np.abs(applied[-1]).max() > 5.0  # the commands arrived
    assert mujoco.get_mjcb_control() is None


def test_a_non_finite_drive_torque_fails_only_its_simulation_on_both_paths():
    from exo_gait.control import actuator

    fused, stepped = walker(), walker(fused=False)
    (fd, _), (sd, _) = _drive("realistic", fused), _drive("realistic", stepped)
    bad = torques(0)
    bad[2, 1] = np.nan
    period = int(round(0.01 / fused.sim.config.dt))
    for k in range(4):  # the NaN arrives after the 20 ms latency
        a = actuator.advance(fused, fd, bad, period)
        b = actuator.advance_by_steps(stepped, sd, bad, period)
        assert list(a) == list(b) == ([2] if k == 2 else []), k
    assert fused.fallen[2] and stepped.fallen[2] and fused.fallen.sum() == 1
    others = np.arange(len(CONDITIONS)) != 2
    assert np.array_equal(fused.sim._qpos[others], stepped.sim._qpos[others])
    assert np.isfinite(fused.sim._qpos).all() and np.isfinite(fused.sim.exo_torque).all()


def test_an_ideal_drive_keeps_the_walkers_own_path(monkeypatch):
    from exo_gait.control import actuator

    calls = []
    original = Walker.advance

    def spy(self, *args, **kwargs):
        calls.append(kwargs.get("drive"))
        return original(self, *args, **kwargs)

    monkeypatch.setattr(Walker, "advance", spy)
    a, b = walker(), walker()
    ideal = actuator.init_state(actuator.ActuatorConfig(), a.nsim, a.sim.config.dt)
    for k in range(5):
        actuator.advance(a, ideal, torques(k), 10)
        original(b, torques(k), 10)
    assert calls == [None] * 5  # Walker.advance(command, nstep, active) itself, no drive passed
    sa, sb = state(a), state(b)
    for key in sa:
        assert np.array_equal(sa[key], sb[key]), key
    assert not ideal.last.any()  # and the ideal state untouched, as before


@pytest.mark.parametrize("make", [lambda: walker(fused=False), lambda: walker(persistent=False)])
def test_a_drive_without_the_fused_step_walks_the_stepped_path(make):
    from exo_gait.control import actuator

    a, b = make(), make()
    (da, _), (db, _) = _drive("realistic", a), _drive("realistic", b)
    for k in range(4):
        actuator.advance(a, da, torques(k), 10)
        actuator.advance_by_steps(b, db, torques(k), 10)
    assert a._fused is False
    assert np.array_equal(state(a)["qpos"], state(b)["qpos"]) and np.array_equal(da.last, db.last)
