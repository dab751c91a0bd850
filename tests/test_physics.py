"""The Hyfydy physics layer (exo_gait/physics: contact, activation, joint limits, M2012, the SCONE
reader) against values computed by routes independent of its code.

Contact reference (how, and why):
- OpenSim (PyPI `opensim` 4.6, test-only, 222 MB, installs from the wheel with numpy only): a
  sphere on a free joint over a `ContactHalfSpace`, `HuntCrossleyForce` on both, forces read with
  `getRecordValues` at set depths, sinking rates, slips and spins. OpenSim's stiffness k_osim per
  material that gives Hyfydy's law for a sphere of radius r is the manual's conversion,
  k_osim = 3/(4·√r)·k_hfd^(3/2) (Hyfydy user manual, "Contact Stiffness Conversion"); with equal
  materials on both sides, Hyfydy's harmonic combination of k_hfd and Simbody's harmonic combination
  of k_osim^(2/3) (HuntCrossleyForceImpl.h stores pow(stiffness, 2/3)) agree, as do the damping
  (mean / stiffness-weighted mean) and friction (geometric / harmonic mean) combinations. OpenSim
  runs Simbody's Stribeck friction, so it checks `hunt_crossley_sb` in full, and the normal force
  and contact point (half-way into the overlap: the friction of a spinning sphere and the torque
  about its centre) of both laws. When opensim is not installed those tests skip and the rest
  still check the same law:
- Simbody's HuntCrossleyForce.cpp written out here line by line (fH = 4/3·k·d·√(R·k·d) with
  k = k₁s₁ the combined stored stiffness, f = fH·(1 + 1.5·c·v), Hollars/Stribeck friction), in
  OpenSim units;
- physical checks: no force out of contact, damping raises the force while sinking and lowers it
  while rising, friction opposes slip and saturates at μ·F_n, and H0914 (74.5 kg) standing on four
  spheres sinks ≈ 1.1 cm, on one sphere at 1.5 BW ≈ 3.6 cm: the 1–3.6 cm of Hyfydy's contact.

The contact point velocity of the running simulator (BatchSim, from MuJoCo's cvel) is checked
against a central difference of MuJoCo positions of the same material point, read back from the
forces; the applied xfrc (force, torque about xipos) against Jᵀ·F at the contact point.
"""
from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import mujoco
import numpy as np
import pytest

from exo_gait.physics import m2012
from exo_gait.physics.activation import ActivationParams, activation_update
from exo_gait.physics.contact import ContactParams, combine_materials, normal_force, sphere_plane_force
from exo_gait.physics.hyfydy import PhysicsConfig, read_scone_physics
from exo_gait.physics.joint_limits import LINEAR, PNLD, joint_limit_row
from exo_gait.physics.model import DOF_NAMES, GRAVITY

REPO = Path(__file__).resolve().parents[1]
SCONE = REPO / "third_party" / "scone-h0914"
BENCHMARK = SCONE / "Benchmark_230119.H0914.GH2010.D30.config.scone"
GAIT10 = SCONE / "Gait_-_H0914_-_Hyfydy.scone"
ZML_GH2010 = SCONE / "HfdConfigGH2010Planar.zml"
ZML_M2012 = SCONE / "HfdConfigM2012Planar.zml"

K_HFD = 5975.21  # H0914.hfd default_material stiffness (per material)
R_SPHERE = 0.03  # m, H0914's four foot spheres


def k_osim(k_hfd: float, r: float) -> float:
    """OpenSim's stiffness of one material for Hyfydy's k_hfd on a sphere of radius r (manual)."""
    return 3.0 / (4.0 * math.sqrt(r)) * k_hfd ** 1.5


# ------------------------------------------------------------------------------ references --
def simbody_hunt_crossley(depth, v_normal, v_tangent, r, k1, k2, c1, c2, mus, mud, muv, v_trans):
    """Simbody's HuntCrossleyForceImpl::calcForce for a sphere (surface 2) on a half-space
    (surface 1), with OpenSim-unit stiffnesses k1, k2 (stored as k^(2/3) by Parameters).
    v_normal: velocity of surface 1 relative to 2 along the normal (positive: approaching, the
    sphere sinking); v_tangent (2,): the plane's velocity relative to the sphere's contact point.
    Returns (normal force on the sphere, tangent force (2,) on the sphere)."""
    if depth <= 0:
        return 0.0, np.zeros(2)
    k1, k2 = k1 ** (2 / 3), k2 ** (2 / 3)
    s1 = k2 / (k1 + k2)
    s2 = 1 - s1
    k = k1 * s1
    c = c1 * s1 + c2 * s2
    fH = (4.0 / 3.0) * k * depth * math.sqrt(r * k * depth)
    f = fH * (1 + 1.5 * c * v_normal)
    fn = f if f > 0 else 0.0
    vt = np.asarray(v_tangent, dtype=float)
    vslip = float(np.linalg.norm(vt))
    ft = np.zeros(2)
    if vslip != 0:
        us = 2 * mus * mus / (mus + mus)
        ud = 2 * mud * mud / (mud + mud)
        uv = 2 * muv * muv / (muv + muv) if muv else 0.0
        vrel = vslip / v_trans
        ffriction = f * (min(vrel, 1.0) * (ud + 2 * (us - ud) / (1 + vrel * vrel)) + uv * vslip)
        ft = ffriction * vt / vslip  # force on body 2 (the sphere) along v1 − v2
    return fn, ft


def hfd_params(law, k_hfd=K_HFD, damping=1.0, mus=0.9, mud=0.9, muv=0.0, viscosity=1e3, v_trans=0.15):
    """exo_gait's parameter vector for equal materials of stiffness k_hfd on sphere and plane."""
    k, c, mu = combine_materials(k_hfd, k_hfd, damping, damping, mus, mus)
    _, _, mu_d = combine_materials(k_hfd, k_hfd, damping, damping, mud, mud)
    return ContactParams(law=law, stiffness=k, damping=c, static_friction=mu, dynamic_friction=mu_d,
                         viscous_friction=muv, viscosity=viscosity, transition_velocity=v_trans).vector


def exo_force(depth, sink, slip=(0.0, 0.0), spin=(0.0, 0.0, 0.0), r=R_SPHERE, p=None):
    """exo_gait's force on a sphere of radius r with its bottom `depth` below z = 0, its centre
    moving at (slip_x, slip_y, −sink) and spinning at `spin` (world, rad/s). Returns the force (3,)
    and the torque (3,) about the centre."""
    center = np.array([0.1, -0.2, r - depth])
    vel = np.array([slip[0], slip[1], -sink])
    out = sphere_plane_force(center, r, vel, np.asarray(spin, dtype=float), center, p)
    f = np.array(out[:3])
    point = np.array(out[3:])
    torque = np.cross(point - center, f) if f.any() else np.zeros(3)
    return f, torque


# ------------------------------------------------------------------------------ 1. contact --
class OpenSimSphere:
    """A 1 kg sphere on a free joint over OpenSim's ground half-space (y up), with one
    HuntCrossleyForce on both geometries."""

    def __init__(self, osim, r, k, c, mus, mud, muv, v_trans):
        self.r = r
        m = osim.Model()
        body = osim.Body("ball", 1.0, osim.Vec3(0), osim.Inertia(0.01, 0.01, 0.01))
        m.addBody(body)
        self.joint = osim.FreeJoint("free", m.getGround(), body)
        m.addJoint(self.joint)
        m.addContactGeometry(osim.ContactSphere(r, osim.Vec3(0), body, "sphere"))
        # a half-space's normal is its frame's −x: rotated −90° about z, it points up (+y)
        m.addContactGeometry(osim.ContactHalfSpace(osim.Vec3(0), osim.Vec3(0, 0, -0.5 * math.pi), m.getGround(), "floor"))
        hc = osim.HuntCrossleyForce()
        hc.setName("hc")
        hc.addGeometry("sphere")
        hc.addGeometry("floor")
        hc.setStiffness(k)
        hc.setDissipation(c)
        hc.setStaticFriction(mus)
        hc.setDynamicFriction(mud)
        hc.setViscousFriction(muv)
        hc.setTransitionVelocity(v_trans)
        m.addForce(hc)
        self.model, self.force, self.state = m, hc, m.initSystem()
        labels = hc.getRecordLabels()
        names = [labels.get(i) for i in range(labels.size())]
        self.cols = [names.index(f"hc.ball.{q}.{a}") for q in ("force", "torque") for a in "XYZ"]

    def force_mj(self, depth, sink, slip=(0.0, 0.0), spin=(0.0, 0.0, 0.0)):
        """Force and torque about the centre on the sphere, in MuJoCo's axes: the state given in
        MuJoCo's axes (x forward, y left, z up) maps to OpenSim's as (x, y, z)_mj = (x, −z, y)_osim."""
        coord = [self.joint.get_coordinates(i) for i in range(6)]  # rx ry rz tx ty tz
        for c in coord:
            c.setValue(self.state, 0.0, False)
        coord[4].setValue(self.state, self.r - depth, False)
        lin_osim = (slip[0], -sink, -slip[1])  # (x, z, −y)_mj
        rot_osim = (spin[0], spin[2], -spin[1])
        for i in range(3):  # at zero orientation the rotation speeds are the angular velocity
            coord[i].setSpeedValue(self.state, rot_osim[i])
            coord[3 + i].setSpeedValue(self.state, lin_osim[i])
        self.model.realizeDynamics(self.state)
        v = self.force.getRecordValues(self.state)
        f, t = (np.array([v.get(self.cols[3 * q + a]) for a in range(3)]) for q in range(2))
        to_mj = lambda x: np.array([x[0], -x[2], x[1]])  # noqa: E731
        return to_mj(f), to_mj(t)


# two parameter sets: H0914's (the benchmark config's _sb law) and one with μ_s ≠ μ_d, viscous
# friction and another radius, so every branch of the Stribeck form is reached
MATERIALS = {
    "h0914": dict(r=0.03, k_hfd=K_HFD, damping=1.0, mus=0.9, mud=0.9, muv=0.0, v_trans=0.15),
    "stribeck": dict(r=0.05, k_hfd=4000.0, damping=0.5, mus=1.0, mud=0.6, muv=0.2, v_trans=0.1),
}
DEPTHS = (0.0002, 0.004, 0.0107, 0.02, 0.029)
SINKS = (-0.3, 0.0, 0.45)  # m/s, positive sinking
SLIPS = ((0.0, 0.0), (0.01, 0.0), (0.05, -0.02), (0.1, 0.0), (0.3, 0.1), (-1.2, 0.5))


@pytest.fixture(scope="module")
def opensim():
    return pytest.importorskip("opensim")


def test_the_manuals_stiffness_conversion_gives_h0914s_opensim_stiffness():
    """5975.21 is OpenSim's H0914 k = 2e6 for r = 0.03 m; the two formulas are inverses."""
    assert k_osim(K_HFD, 0.03) == pytest.approx(2e6, rel=2e-6)
    assert (4 / 3 * math.sqrt(0.03) * k_osim(K_HFD, 0.03)) ** (2 / 3) == pytest.approx(K_HFD, rel=1e-12)
    assert combine_materials(K_HFD, K_HFD, 1.0, 1.0, 0.9, 0.9) == pytest.approx((K_HFD / 2, 1.0, 0.9))
    assert ContactParams().stiffness == pytest.approx(2987.6, abs=0.01)


@pytest.mark.parametrize("material", sorted(MATERIALS))
def test_stribeck_contact_matches_opensims_hunt_crossley_force(opensim, material):
    m = MATERIALS[material]
    ref = OpenSimSphere(opensim, m["r"], k_osim(m["k_hfd"], m["r"]), m["damping"], m["mus"], m["mud"], m["muv"], m["v_trans"])
    p = hfd_params("hunt_crossley_sb", m["k_hfd"], m["damping"], m["mus"], m["mud"], m["muv"], v_trans=m["v_trans"])
    n = 0
    for depth in DEPTHS:
        for sink in SINKS:
            for slip in SLIPS:
                f_ref, t_ref = ref.force_mj(depth, sink, slip)
                f, t = exo_force(depth, sink, slip, r=m["r"], p=p)
                assert f_ref[2] > 0  # in contact, pushing
                np.testing.assert_allclose(f, f_ref, rtol=1e-9, atol=1e-9 * f_ref[2], err_msg=f"{depth} {sink} {slip}")
                np.testing.assert_allclose(t, t_ref, rtol=1e-9, atol=1e-11 * f_ref[2], err_msg=f"{depth} {sink} {slip}")
                n += 1
    assert n == len(DEPTHS) * len(SINKS) * len(SLIPS)


@pytest.mark.parametrize("spin", [(0.0, 2.0, 0.0), (0.0, -7.0, 0.0), (3.0, 1.0, -4.0)])
def test_a_spinning_sphere_slips_at_the_point_half_way_into_the_overlap(opensim, spin):
    """Friction and torque of a sphere spinning in place: the slip is that of the material point
    at the contact location (Simbody's: half-way between the sphere's bottom and the plane)."""
    m = MATERIALS["stribeck"]
    ref = OpenSimSphere(opensim, m["r"], k_osim(m["k_hfd"], m["r"]), m["damping"], m["mus"], m["mud"], m["muv"], m["v_trans"])
    p = hfd_params("hunt_crossley_sb", m["k_hfd"], m["damping"], m["mus"], m["mud"], m["muv"], v_trans=m["v_trans"])
    for depth in (0.002, 0.01, 0.03):
        f_ref, t_ref = ref.force_mj(depth, 0.1, (0.02, 0.0), spin)
        f, t = exo_force(depth, 0.1, (0.02, 0.0), spin, r=m["r"], p=p)
        assert np.hypot(*f_ref[:2]) > 1.0  # the spin makes friction
        np.testing.assert_allclose(f, f_ref, rtol=1e-9, atol=1e-9 * f_ref[2])
        np.testing.assert_allclose(t, t_ref, rtol=1e-9, atol=1e-11 * f_ref[2])


def test_both_laws_normal_force_matches_opensim_and_is_zero_out_of_contact(opensim):
    ref = OpenSimSphere(opensim, R_SPHERE, k_osim(K_HFD, R_SPHERE), 1.0, 0.9, 0.9, 0.0, 0.15)
    for law in ("hunt_crossley", "hunt_crossley_sb"):
        p = hfd_params(law)
        for depth in DEPTHS:
            for sink in (-0.5, -0.2, 0.0, 0.3, 1.0):
                f_ref, _ = ref.force_mj(depth, sink)
                assert f_ref[2] > 0
                assert normal_force(depth, sink, p[1], p[2]) == pytest.approx(f_ref[2], rel=1e-10)
                assert exo_force(depth, sink, p=p)[0][2] == pytest.approx(f_ref[2], rel=1e-10)
        # rising faster than 1/(1.5 c) the force vanishes (never pulls)
        assert ref.force_mj(0.01, -0.8)[0][2] == 0.0 == exo_force(0.01, -0.8, p=p)[0][2]
        # out of contact (the sphere 1 mm above the plane)
        f_ref, _ = ref.force_mj(-0.001, 0.5, (0.3, 0.0))
        assert not f_ref.any()
        assert not exo_force(-0.001, 0.5, (0.3, 0.0), p=p)[0].any()


@pytest.mark.parametrize("material", sorted(MATERIALS))
def test_stribeck_contact_matches_simbodys_formula_written_out(material):
    """The same comparison without OpenSim: Simbody's calcForce as written in HuntCrossleyForce.cpp."""
    m = MATERIALS[material]
    ko = k_osim(m["k_hfd"], m["r"])
    p = hfd_params("hunt_crossley_sb", m["k_hfd"], m["damping"], m["mus"], m["mud"], m["muv"], v_trans=m["v_trans"])
    for depth in DEPTHS + (-0.001,):
        for sink in SINKS + (-0.8,):
            for slip in SLIPS:
                fn, ft = simbody_hunt_crossley(depth, sink, -np.asarray(slip), m["r"], ko, ko, m["damping"], m["damping"],
                                               m["mus"], m["mud"], m["muv"], m["v_trans"])
                if fn == 0.0:
                    ft = np.zeros(2)  # Simbody's friction from a negative f is not Hyfydy's (none)
                f, _ = exo_force(depth, sink, slip, r=m["r"], p=p)
                np.testing.assert_allclose(f, [ft[0], ft[1], fn], rtol=1e-9, atol=1e-9 * max(fn, 1.0))


def test_viscous_friction_law_is_min_of_viscosity_and_coulomb():
    """`contact_force_hunt_crossley`: F_t = −v̂_t·min(η|v_t|, μF_n) (manual, contact_force_pd)."""
    eta = 1e3
    p = hfd_params("hunt_crossley", viscosity=eta)
    for depth in (0.003, 0.0107, 0.025):
        for slip in ((1e-4, 0.0), (0.01, 0.02), (0.05, 0.0), (-0.3, 0.1), (2.0, -1.0)):
            f, _ = exo_force(depth, 0.1, slip, p=p)
            fn = (K_HFD / 2 * depth) ** 1.5 * (1 + 1.5 * 1.0 * 0.1)
            v = np.array(slip)
            expect = -v / np.linalg.norm(v) * min(eta * np.linalg.norm(v), 0.9 * fn)
            np.testing.assert_allclose(f, [*expect, 0.0] + np.array([0, 0, fn]), rtol=1e-12)


def test_friction_opposes_slip_and_saturates_at_mu_fn():
    for law in ("hunt_crossley", "hunt_crossley_sb"):
        p = hfd_params(law)
        fn = exo_force(0.01, 0.0, p=p)[0][2]
        assert not exo_force(0.01, 0.0, (0.0, 0.0), p=p)[0][:2].any()  # no slip, no friction
        for slip in ((0.001, 0.0), (0.2, -0.1), (-3.0, 2.0), (50.0, 0.0)):
            f, _ = exo_force(0.01, 0.0, slip, p=p)
            assert f[2] == pytest.approx(fn)  # friction leaves the normal force alone
            assert np.dot(f[:2], slip) < 0  # opposes the slip
            assert f[0] * slip[1] - f[1] * slip[0] == pytest.approx(0.0, abs=1e-9 * fn)  # along it
            assert np.hypot(*f[:2]) <= 0.9 * fn * (1 + 1e-12)
        assert np.hypot(*exo_force(0.01, 0.0, (50.0, 0.0), p=p)[0][:2]) == pytest.approx(0.9 * fn, rel=1e-12)


def test_damping_raises_the_force_while_sinking_and_lowers_it_while_rising():
    p = hfd_params("hunt_crossley")
    for depth in (0.002, 0.01, 0.03):
        still = exo_force(depth, 0.0, p=p)[0][2]
        assert still == pytest.approx((K_HFD / 2 * depth) ** 1.5)
        assert exo_force(depth, 0.2, p=p)[0][2] > still > exo_force(depth, -0.2, p=p)[0][2] > 0.0
        assert exo_force(depth, -2.0, p=p)[0][2] == 0.0
    # the force is continuous at first touch (no jump: zero at zero depth whatever the velocity)
    assert exo_force(1e-9, 2.0, p=p)[0][2] < 1e-6


@pytest.mark.parametrize("spheres,load_bw,lo,hi", [(4, 1.0, 0.010, 0.012), (2, 1.0, 0.016, 0.018), (1, 1.5, 0.034, 0.036)])
def test_static_sinking_of_h0914_lands_in_hyfydys_one_to_three_point_six_cm(spheres, load_bw, lo, hi):
    """74.5 kg standing on four spheres, on one foot, and on one sphere at 1.5 BW (SCONE's GRF
    penalty threshold): equilibrium depth by bisection on the normal force."""
    from exo_gait.physics.model import ModelInfo, load_model

    mass = ModelInfo(load_model()).total_mass
    assert mass == pytest.approx(74.5, abs=0.1)
    p = ContactParams()
    target = load_bw * mass * GRAVITY / spheres
    a, b = 0.0, 0.1
    for _ in range(100):
        mid = 0.5 * (a + b)
        a, b = (mid, b) if normal_force(mid, 0.0, p.stiffness, p.damping) < target else (a, mid)
    assert lo < a < hi
    assert 0.01 <= a <= 0.036


# ------------------------------------------------------------- 2. contact in the simulator --
def _sim(contact: ContactParams):
    from exo_gait.physics.sim import BatchSim, SimConfig

    return BatchSim(1, config=SimConfig(physics=PhysicsConfig(contact=contact)))


def _states():
    """Poses with the feet near flat and lowered into the ground, and brisk joint velocities."""
    rng = np.random.default_rng(29)
    q = np.zeros(len(DOF_NAMES))
    idx = {n: i for i, n in enumerate(DOF_NAMES)}
    for k in range(4):
        q = q.copy()
        q[idx["pelvis_tilt"]] = 0.05 * (k - 1.5)
        q[idx["hip_flexion_r"]], q[idx["knee_angle_r"]] = 0.3, -0.4
        q[idx["hip_flexion_l"]], q[idx["knee_angle_l"]] = -0.1, -0.2
        q[idx["ankle_angle_r"]] = 0.1 - q[idx["pelvis_tilt"]]
        q[idx["ankle_angle_l"]] = 0.3 - q[idx["pelvis_tilt"]]
        qd = rng.normal(0.0, 0.6, len(DOF_NAMES))
        yield q, qd


def _lowered(sim, q, qd, depth=0.015):
    """Reset `sim` at pose q (pelvis_ty chosen so the lowest sphere sinks `depth`), velocity qd."""
    ty = DOF_NAMES.index("pelvis_ty")
    q = q.copy()
    q[ty] = 1.0
    sim.reset(qpos=q, qvel=qd)
    spheres = sim.contact_spheres
    z = sim._geom_xpos[0, spheres[:, 0].astype(int), 2] - spheres[:, 4]
    q[ty] = 1.0 - z.min() - depth
    sim.reset(qpos=q, qvel=qd)
    return q


def _mjdata(sim):
    d = mujoco.MjData(sim.model)
    d.qpos[:] = sim._qpos[0]
    d.qvel[:] = sim._qvel[0]
    mujoco.mj_forward(sim.model, d)
    return d


def test_contact_point_velocity_from_cvel_matches_a_finite_difference_of_positions():
    """BatchSim's contact (cvel-based) against a central difference of the contact material
    point's MuJoCo position. Small viscosity and damping keep the friction viscous and the normal
    force positive, so the velocity is read back exactly from the forces:
    v_t = −F_t/η, ḋ = (F_n/(k·d)^1.5 − 1)/(1.5·c)."""
    eta, c = 1.0, 0.1
    contact = ContactParams(viscosity=eta, damping=c)
    sim = _sim(contact)
    m = sim.model
    k = contact.stiffness
    eps = 1e-6
    checked = 0
    for q, qd in _states():
        _lowered(sim, q, qd)
        d = _mjdata(sim)
        np.testing.assert_array_equal(d.geom_xpos, sim._geom_xpos[0])  # the same state
        for s, (g, b, _, _, r) in enumerate(sim.contact_spheres):
            g, b = int(g), int(b)
            center = d.geom_xpos[g]
            depth = r - center[2]
            f = sim._grf[0, s]
            if depth <= 0:
                assert not f.any()
                continue
            point = np.array([center[0], center[1], -0.5 * depth])
            local = d.xmat[b].reshape(3, 3).T @ (point - d.xpos[b])
            ends = []
            for sign in (1.0, -1.0):
                dq = d.qpos.copy()
                mujoco.mj_integratePos(m, dq, d.qvel, sign * eps)
                d2 = mujoco.MjData(m)
                d2.qpos[:] = dq
                mujoco.mj_kinematics(m, d2)
                ends.append(d2.xpos[b] + d2.xmat[b].reshape(3, 3) @ local)
            v_fd = (ends[0] - ends[1]) / (2 * eps)
            assert f[2] > 0
            v_t = -f[:2] / eta
            sink = (f[2] / (k * depth) ** 1.5 - 1.0) / (1.5 * c)
            assert np.abs(v_fd).max() > 0.05  # the point moves: the check has teeth
            np.testing.assert_allclose(v_t, v_fd[:2], atol=2e-7)
            assert sink == pytest.approx(-v_fd[2], abs=2e-7)
            checked += 1
    assert checked >= 8


def test_applied_xfrc_equals_the_jacobian_transpose_of_the_contact_forces():
    """xfrc_applied (force, torque about the body COM) generalizes to the same qfrc as Jᵀ·F with
    J the translation Jacobian at each contact point; leg load is |ΣF|/BW per leg."""
    sim = _sim(ContactParams())
    m = sim.model
    for q, qd in _states():
        _lowered(sim, q, 0.2 * qd)
        d = _mjdata(sim)
        xfrc = sim._xfrc[0]
        via_xfrc = np.zeros(m.nv)
        via_jac = np.zeros(m.nv)
        feet = set()
        for s, (g, b, _, _, r) in enumerate(sim.contact_spheres):
            g, b = int(g), int(b)
            feet.add(b)
            center = d.geom_xpos[g]
            depth = r - center[2]
            if depth <= 0:
                continue
            point = np.array([center[0], center[1], -0.5 * depth])
            jacp = np.zeros((3, m.nv))
            mujoco.mj_jac(m, d, jacp, None, point, b)
            via_jac += jacp.T @ sim._grf[0, s]
        for b in feet:
            out = np.zeros(m.nv)
            mujoco.mj_applyFT(m, d, xfrc[b, :3].copy(), xfrc[b, 3:].copy(), d.xipos[b].copy(), b, out)
            via_xfrc += out
        others = [b for b in range(m.nbody) if b not in feet]
        assert not xfrc[others].any()
        assert np.abs(via_jac).max() > 10.0
        np.testing.assert_allclose(via_xfrc, via_jac, rtol=1e-10, atol=1e-9 * np.abs(via_jac).max())
        legs = sim.contact_spheres[:, 3].astype(int)
        load = [np.linalg.norm(sim._grf[0, legs == leg].sum(axis=0)) / sim.info.body_weight for leg in (0, 1)]
        np.testing.assert_allclose(sim.leg_load[0], load, rtol=1e-12)
        np.testing.assert_allclose(sim.grf[0], [sim._grf[0, legs == leg].sum(axis=0) for leg in (0, 1)])
    # lifted clear of the ground: no force anywhere
    q = next(_states())[0].copy()
    q[DOF_NAMES.index("pelvis_ty")] = 1.5
    sim.reset(qpos=q)
    assert not sim._xfrc.any() and not sim._grf.any() and not sim.leg_load.any()


# ------------------------------------------------------------------------------- 3. M2012 --
def fv_manual(v):
    """Hyfydy's f_V as the manual prints it."""
    if v <= -1:
        return 0.0
    if v < 0:
        return 0.227 * (v + 1) / (0.227 - v)
    return (1.6 * v + 0.110) / (0.110 + v)


def test_m2012_force_length_vanishes_at_the_manuals_roots_and_peaks_at_one():
    roots = np.sort(np.roots([1.5, -2.75, 0.0, 1.0]).real) + 1.0  # 1.5x³ − 2.75x² + 1 = 0, l = x + 1
    assert roots[0] == pytest.approx(0.46899, abs=1e-5) and roots[1] == pytest.approx(1.80528, abs=1e-5)
    assert m2012.L_MIN == 0.46899 and m2012.L_MAX == 1.80528
    assert m2012.active_force_length(1.0) == 1.0
    for edge in (0.46899, 1.80528):
        assert abs(m2012.active_force_length(edge)) < 1e-4
        assert abs(m2012.active_force_length(edge + 1e-4)) < 1e-3 and abs(m2012.active_force_length(edge - 1e-4)) < 1e-3
    for l in (0.2, 0.46, 1.81, 2.5):
        assert m2012.active_force_length(l) == 0.0
    grid = np.linspace(0.47, 1.80, 400)
    fl = np.array([m2012.active_force_length(l) for l in grid])
    assert fl.max() == pytest.approx(1.0, abs=1e-4) and abs(grid[fl.argmax()] - 1.0) < 0.01
    assert (fl > 0).all()


def test_m2012_force_velocity_points():
    fv = m2012.force_velocity
    assert fv(-1.0) == 0.0 and fv(-3.0) == 0.0
    assert fv(0.0) == pytest.approx(1.0, abs=1e-15) and fv(-1e-12) == pytest.approx(1.0, abs=1e-10)
    assert fv(1e6) == pytest.approx(1.6, abs=1e-6)
    assert fv(10.0) < 1.6
    for v in np.linspace(-1.5, 5, 131):
        assert fv(v) == pytest.approx(fv_manual(v), abs=1e-15)
    # the Newton slope is the derivative of f_V on both branches
    for v in (-0.9, -0.5, -0.1, 0.05, 0.3, 2.0):
        h = 1e-6
        assert m2012.force_velocity_slope(v) == pytest.approx((fv(v + h) - fv(v - h)) / (2 * h), rel=1e-6)
    vs = np.linspace(-0.999, 5, 300)
    assert (np.diff([fv(v) for v in vs]) > 0).all()


def test_m2012_tendon_reaches_fmax_at_the_strain_of_its_quadratic():
    c1, c2 = 260.972, 7.9706
    eps = (-c2 + math.sqrt(c2 * c2 + 4 * c1)) / (2 * c1)  # c1 ε² + c2 ε = 1
    assert eps == pytest.approx(0.0485, abs=1e-4)
    ls = 0.31
    assert m2012.tendon(ls * (1 + eps), ls) == pytest.approx(1.0, rel=1e-12)
    assert m2012.tendon(ls * (1 + 0.5 * eps), ls) == pytest.approx(c1 * (eps / 2) ** 2 + c2 * eps / 2, rel=1e-12)
    assert m2012.tendon(ls, ls) == 0.0 and m2012.tendon(0.9 * ls, ls) == 0.0


def test_m2012_passive_force_is_one_at_seventy_percent_strain():
    assert m2012.passive_force_length(1.7) == pytest.approx(1.0, abs=0.01)
    assert m2012.passive_force_length(1.7) == pytest.approx(1.08027 * 0.7 ** 3 + 1.27368 * 0.7 ** 2, rel=1e-12)
    assert m2012.passive_force_length(1.0) == 0.0 and m2012.passive_force_length(0.8) == 0.0


@pytest.mark.parametrize("xi", [0.1, 0.05, 0.3])
def test_m2012_fibre_velocity_solves_the_force_balance(xi):
    """a·f_L·f_V(v) + ξv = target to 1e-9 (f_V as printed in the manual), including a = 0."""
    n = 0
    for afl in (0.0, 1e-9, 1e-5, 1e-3, 0.02, 0.1, 0.35, 0.7, 1.0):
        for target in np.linspace(-1.5, 3.0, 181):
            v = m2012.fibre_velocity(target, afl, xi)
            assert abs(afl * fv_manual(v) + xi * v - target) < 1e-9, (afl, target, v)
            n += 1
        assert m2012.fibre_velocity(0.4, 0.0, xi) == pytest.approx(0.4 / xi, rel=1e-15)
    # isometric balance gives v = 0; more load lengthens, less shortens
    assert m2012.fibre_velocity(0.5, 0.5, xi) == pytest.approx(0.0, abs=1e-9)
    assert m2012.fibre_velocity(0.6, 0.5, xi) > 0 > m2012.fibre_velocity(0.4, 0.5, xi)
    assert n == 9 * 181


# -------------------------------------------------------------------------- 4. activation --
def test_one_activation_substep_is_hyfydys_update():
    p = ActivationParams().vector
    c2 = 25.0
    c1 = 100.0 - c2
    for u in (0.0, 0.01, 0.3, 1.0):
        for a in (0.01, 0.2, 0.9, 1.0):
            for h in (1e-4, 2.5e-4, 1e-3):
                assert activation_update(u, a, h, p) == pytest.approx(a + h * (u - a) * (c1 * u + c2), rel=1e-15, abs=1e-18)
    q = ActivationParams(activation_rate=60.0, deactivation_rate=10.0).vector
    assert activation_update(1.0, 0.0, 1e-3, q) == pytest.approx(0.06)
    assert activation_update(0.0, 1.0, 1e-3, q) == pytest.approx(1.0 - 0.01)


@pytest.mark.parametrize("u,a0,rate", [(1.0, 0.01, 100.0), (0.0, 1.0, 25.0), (0.0, 0.5, 25.0), (0.5, 0.01, 62.5)])
def test_activation_steps_follow_the_exponential_of_constant_excitation(u, a0, rate):
    """For constant u, da/dt = (u − a)(c1u + c2) is linear: a(t) = u + (a0 − u)·exp(−(c1u + c2)t);
    a rise to full excitation at 100 /s, a fall to none at 25 /s."""
    p = ActivationParams().vector
    assert 75.0 * u + 25.0 == pytest.approx(rate)
    h = 1e-6
    a, t = a0, 0.0
    for t_check in (0.005, 0.02, 0.06):
        while t < t_check - h / 2:
            a = activation_update(u, a, h, p)
            t += h
        exact = u + (a0 - u) * math.exp(-rate * t_check)
        assert a == pytest.approx(exact, abs=2e-4 * abs(a0 - u))


def test_the_muscles_integrate_activation_once_per_substep():
    """Muscles.step with nsub sub-steps of h: activation after k steps is the formula iterated
    k·nsub times, and tracks the exponential to explicit Euler's error."""
    from exo_gait.physics.muscles import MuscleParams, Muscles, muscle_law

    params = MuscleParams.h0914(1)
    dt, nsub = 0.001, 4
    mus = Muscles(params, dt=dt, nsub=nsub, law=muscle_law(ActivationParams()))
    l_mtu = params.lopt + params.lslack
    mus.equilibrate(l_mtu, activation=0.01)
    u = np.ones_like(l_mtu)
    u[0, 7:] = 0.01  # the left side stays at the minimal excitation
    h = dt / nsub
    a = 0.01
    for _ in range(20):
        mus.step(l_mtu, np.zeros_like(l_mtu), u)
        for _ in range(nsub):
            a = a + h * (1.0 - a) * 100.0
    np.testing.assert_allclose(mus.state.act[0, :7], a, rtol=1e-13)
    np.testing.assert_allclose(mus.state.act[0, 7:], 0.01, rtol=1e-13)
    exact = 1.0 - 0.99 * math.exp(-100.0 * 20 * dt)
    assert a == pytest.approx(exact, abs=0.01)


# ------------------------------------------------------------------------ 5. joint limits --
def _limit_torque(law, q, w, lo=-0.5, hi=0.7, k=500.0, d=2.0):
    qpos = np.array([9.9, q])
    qvel = np.array([9.9, w])
    limits = np.array([[lo, hi, k, d, 1.0, 1.0]])
    qfrc = np.full(2, -7.0)
    joint_limit_row(qpos, qvel, limits, law, qfrc)
    assert qfrc[0] == -7.0  # other DoFs untouched
    return qfrc[1]


def test_pnld_limit_torque():
    """τ = −kθ(1 + k_ω·rate into the limit), zero inside, never pulling into the limit."""
    k, d = 500.0, 2.0
    for law in (PNLD, LINEAR):
        for q in (-0.5, -0.2, 0.0, 0.7):  # inside and on the range's ends
            assert _limit_torque(law, q, 3.0) == 0.0
    for q, theta in ((0.8, 0.1), (0.75, 0.05), (-0.6, -0.1), (-0.52, -0.02)):
        into = math.copysign(1.0, theta)  # a velocity of +1 rad/s into the limit
        for w, rate_in in ((0.0, 0.0), (0.3 * into, 0.3), (-0.2 * into, -0.2)):
            tau = _limit_torque(PNLD, q, w, k=k, d=d)
            assert tau == pytest.approx(-k * theta * (1 + d * rate_in), rel=1e-12)
            assert tau * theta < 0  # pushes out of the limit
        # moving out faster than 1/k_ω: the damping would pull into the limit; clamped to zero
        assert _limit_torque(PNLD, q, -1.0 * into, k=k, d=d) == 0.0
        assert _limit_torque(PNLD, q, -5.0 * into, k=k, d=d) == 0.0
        # both sides push away from the range
    assert _limit_torque(PNLD, 0.8, 0.0) < 0 < _limit_torque(PNLD, -0.6, 0.0)
    # no damping (hip and ankle in H0914): pure spring
    assert _limit_torque(PNLD, 0.8, 9.0, k=500.0, d=0.0) == pytest.approx(-50.0)


def test_linear_limit_torque():
    """The previous law: τ = −kθ − dω beyond the range, on both sides."""
    k, d = 114.592, 2.86479
    for q, theta in ((0.8, 0.1), (-0.6, -0.1)):
        for w in (-2.0, 0.0, 1.5):
            assert _limit_torque(LINEAR, q, w, k=k, d=d) == pytest.approx(-k * theta - d * w, rel=1e-12)


# ------------------------------------------------------------------------ 6. SCONE reader --
def _text_of(path: Path) -> str:
    """The file with its `<< data/X >>` includes replaced by the file X beside it, comments cut."""
    text = re.sub(r"<<\s*(\S+)\s*>>", lambda m: _text_of(path.parent / Path(m[1]).name), path.read_text())
    return re.sub(r"#[^\n]*", "", text)


def _number(text: str, key: str, default: float) -> float:
    m = re.search(rf"\b{key}\s*=\s*\"?([-+0-9.eE]+)", text)
    return float(m[1]) if m else default


SHIPPED = {  # file: (contact law, muscle, limits, activation rate, deactivation rate, control step s)
    BENCHMARK: ("hunt_crossley_sb", "m2012", "pnld", 100.0, 25.0, 0.005),
    GAIT10: ("hunt_crossley", "m2012", "pnld", 100.0, 25.0, 0.0),
    ZML_GH2010: ("hunt_crossley", "gh2010", "pnld", 100.0, 25.0, 0.0),
    ZML_M2012: ("hunt_crossley", "m2012", "pnld", 100.0, 25.0, 0.0),
}


@pytest.mark.parametrize("path", list(SHIPPED), ids=lambda p: p.name)
def test_the_scone_reader_reads_what_the_shipped_files_say(path):
    text = _text_of(path)
    law = ("hunt_crossley_sb" if re.search(r"\bcontact_force_hunt_crossley_sb\b", text)
           else "hunt_crossley" if re.search(r"\bcontact_force_hunt_crossley\b", text) else None)
    muscle = {"m2012fast": "m2012", "gh2010": "gh2010"}[re.search(r"\bmuscle_force_(m2012fast|gh2010)\b", text)[1]]
    limits = "pnld" if re.search(r"\b(planar_)?joint_force_pnld\b", text) else "linear"
    facts = (law, muscle, limits, _number(text, "activation_rate", 100.0), _number(text, "deactivation_rate", 25.0),
             _number(text, "fixed_control_step_size", 0.0))
    assert facts == SHIPPED[path]  # the files say what this table says

    cfg = read_scone_physics(path)
    assert (cfg.contact.law, cfg.muscle, cfg.joint_limits, cfg.activation.activation_rate,
            cfg.activation.deactivation_rate, cfg.control_step) == facts
    assert cfg.activation.law == "hyfydy"
    if law == "hunt_crossley_sb":
        assert cfg.contact.transition_velocity == _number(text, "transition_velocity", 0.1) == 0.15
    else:
        assert cfg.contact.viscosity == _number(text, "viscosity", 1e3) == 1e3
    if muscle == "m2012":
        assert cfg.m2012.xi == _number(text, "xi", 0.1)
        assert cfg.m2012.v_max == _number(text, "v_max", 10.0)
        assert cfg.m2012.use_pennation_during_equilibration == bool(_number(text, "use_pennation_during_equilibration", 0))
    assert cfg.m2012.use_pennation_during_equilibration == (path == BENCHMARK)
    # the material is H0914.hfd's default_material on both sides
    hfd = (SCONE / "H0914.hfd").read_text()
    k_mat = _number(hfd, "stiffness", 0.0)
    mu = _number(hfd, "static_friction", 0.0)
    assert cfg.contact.stiffness == pytest.approx(k_mat / 2, rel=1e-6)
    assert cfg.contact.static_friction == pytest.approx(mu) and cfg.contact.damping == _number(hfd, "damping", 0.0)


def test_physics_named_takes_a_scone_path():
    assert PhysicsConfig.named(str(BENCHMARK)).control_step == 0.005
    assert PhysicsConfig.named(str(ZML_GH2010)).muscle == "gh2010"


def test_a_missing_include_names_it(tmp_path):
    f = tmp_path / "x.scone"
    f.write_text("ModelHyfydy {\n  << data/NoSuchConfig.zml >>\n}\n")
    with pytest.raises(FileNotFoundError, match="NoSuchConfig.zml"):
        read_scone_physics(f)
    with pytest.raises(FileNotFoundError, match="not found"):
        read_scone_physics(tmp_path / "absent.scone")


GOOD = ("ModelHyfydy {\n composite_force {\n  planar_joint_force_pnld = \"\"\n"
        "  contact_force_hunt_crossley { viscosity = 1e3 }\n  muscle_force_gh2010 {}\n }\n"
        " fixed_control_step_size = 0.005\n}\n")


def test_malformed_files_give_clear_errors(tmp_path):
    f = tmp_path / "m.scone"
    f.write_text(GOOD)
    assert read_scone_physics(f).control_step == 0.005  # the well-formed one reads
    f.write_text(GOOD.replace("viscosity = 1e3", "viscosity 1e3"))  # a key without '='
    with pytest.raises(ValueError, match="parse error"):
        read_scone_physics(f)
    f.write_text("ModelHyfydy { fixed_control_step_size = 0.005 }\n")  # no forces at all
    with pytest.raises(ValueError, match="composite_force"):
        read_scone_physics(f)
    f.write_text(GOOD.replace("contact_force_hunt_crossley { viscosity = 1e3 }", ""))
    with pytest.raises(ValueError, match="Hunt"):
        read_scone_physics(f)


@pytest.mark.parametrize("broken", ["unclosed", "stray_brace", "dangling_equals"])
def test_unbalanced_or_truncated_files_are_parse_errors(tmp_path, broken):
    text = {
        "unclosed": GOOD.rstrip()[:-1],  # the last '}' missing
        "stray_brace": GOOD.replace(" fixed_control_step_size", "}\n fixed_control_step_size"),  # read as 0 s
        "dangling_equals": GOOD.rstrip()[:-1] + " initial_equilibration_activation =",
    }[broken]
    f = tmp_path / "b.scone"
    f.write_text(text)
    try:
        read_scone_physics(f)
    except ValueError as exc:
        message = str(exc).replace(str(f), "FILE")
        assert any(w in message for w in ("parse error", "unbalanced", "unmatched", "brace")), message
    else:
        raise AssertionError(f"{broken}: read without error")


# ------------------------------------------------------------------ 7. fused == stepped --
def _walker(physics: PhysicsConfig, reflex: Path):
    from exo_gait.control.reflex_params import load_params
    from exo_gait.physics.sim import SimConfig
    from exo_gait.rollout.walker import WalkConfig, Walker

    conditions = ["healthy", "short_hamstring", "healthy"]  # the patient may fall: compared while it walks
    config = WalkConfig(init_noise=0.01, sim=SimConfig(nthread=2, physics=physics))
    w = Walker(conditions, load_params(reflex), config)
    w.reset(None, np.random.default_rng(7))
    w.push([2], 0.5, 8.0)
    return w


def _walk_state(w) -> dict:
    s = w.sim
    return {"qpos": s._qpos.copy(), "qvel": s._qvel.copy(), "lce": s.muscles.state.lce.copy(),
            "act": s.muscles.state.act.copy(), "excitation": s.excitation.copy(), "ctrl": s._ctrl.copy(),
            "xfrc": s._xfrc.copy(), "grf": s._grf.copy(), "leg_load": s.leg_load, "time": s.time,
            "history": w.state.history.copy(), "leg_state": w.state.leg_state.copy()}


@pytest.mark.parametrize("physics,reflex", [
    (lambda: PhysicsConfig.named(str(BENCHMARK)), SCONE / "Benchmark_230119.H0914.GH2010.D30.par"),
    (lambda: PhysicsConfig(), REPO / "params" / "reflex" / "healthy.yaml"),
], ids=["benchmark_5ms_control_step", "hyfydy_default"])
def test_fused_and_stepped_walks_are_bit_identical_under_hyfydy_physics(physics, reflex):
    """Walker.advance (one compiled MuJoCo call) against as many Walker.step calls, ~1.5 s with
    exoskeleton torques and a push; periods of 10, 7 and 13 steps so that a 5 ms control step
    falls inside periods as well as on their edges."""
    physics = physics()
    fused, stepped = _walker(physics, reflex), _walker(physics, reflex)
    dt = fused.sim.config.dt
    assert fused.control_every == max(1, round(physics.control_step / dt))
    n, total, k = 0, int(round(1.5 / dt)), 0
    while n < total:
        nstep = (10, 7, 13)[k % 3]
        torque = np.random.default_rng(k).normal(0.0, 3.0, (fused.nsim, 4))
        fused.advance(torque, nstep)
        for _ in range(nstep):
            stepped.step(torque)
        n += nstep
        k += 1
    assert fused._fused not in (None, False)  # the fused path ran
    walking = ~stepped.fallen
    assert walking.sum() >= 2
    a, b = _walk_state(fused), _walk_state(stepped)
    assert np.abs(a["grf"][walking]).max() > 100.0  # standing on Hunt–Crossley contact
    for key in a:
        assert np.array_equal(a[key][walking], b[key][walking]), key
    assert np.array_equal(fused.fallen, stepped.fallen)
    assert np.array_equal(fused.fall_time, stepped.fall_time, equal_nan=True)


def test_a_named_physics_may_set_its_model_files_friction(tmp_path, monkeypatch):
    """params/physics.yaml's `benchmark`: the D30 config with dynamic friction 0.6 (its own model
    file's), everything else as the config reads; an unknown key is refused, naming the known ones."""
    bench, d30 = PhysicsConfig.named("benchmark"), read_scone_physics(BENCHMARK)
    assert bench.contact.dynamic_friction == 0.6 and d30.contact.dynamic_friction == 0.9
    assert dataclasses.replace(bench.contact, dynamic_friction=0.9) == d30.contact
    assert bench.control_step == d30.control_step == 0.005 and bench.muscle == d30.muscle
    import exo_gait.physics.hyfydy as hy

    table = {"default": "x", "physics": {"x": {"builtin": "mujoco", "dynamic_frction": 0.6}}}
    monkeypatch.setattr(hy, "physics_table", lambda: table)
    hy._named.cache_clear()
    try:
        with pytest.raises(ValueError, match="dynamic_frction.*dynamic_friction"):
            hy._named("x")
    finally:
        hy._named.cache_clear()
