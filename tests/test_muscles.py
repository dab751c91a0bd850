"""Geyer–Herr 2010 MTU: closed forms, equilibrium, and the integration scheme's stability."""
from __future__ import annotations

import math

import numpy as np
import pytest

from exo_gait.physics.model import MUSCLE_NAMES
from exo_gait.physics.muscles import (
    EPS_REF,
    K_CURV,
    N_ECC,
    MuscleParams,
    Muscles,
    W,
    force_length,
    force_velocity,
    force_velocity_inverse,
    parallel_minus_buffer_force,
    tendon_force,
)


def test_force_length_is_one_at_lopt_and_005_at_width():
    assert force_length(1.0) == pytest.approx(1.0)
    assert force_length(1.0 + W) == pytest.approx(0.05)
    assert force_length(1.0 - W) == pytest.approx(0.05)
    assert force_length(1.2) < 1.0 and force_length(0.8) < 1.0


def test_force_velocity_closed_forms():
    assert force_velocity(0.0) == pytest.approx(1.0)
    assert force_velocity(-1.0) == pytest.approx(0.0)  # v_ce = −v_max
    assert force_velocity(-0.5) == pytest.approx(0.5 / (1 + K_CURV * 0.5))  # Hill hyperbola
    limit = N_ECC + (N_ECC - 1) / (7.56 * K_CURV)
    assert force_velocity(1e9) == pytest.approx(limit, rel=1e-6)
    assert force_velocity(1e9) == pytest.approx(N_ECC, rel=0.01)  # the lengthening branch tends to ≈ N
    v = np.linspace(-1, 3, 200)
    assert np.all(np.diff(force_velocity(v)) > 0)  # monotone, continuous through 0


def test_force_velocity_inverse_round_trips():
    v = np.linspace(-1.0, 1.0, 101)
    np.testing.assert_allclose(force_velocity_inverse(force_velocity(v)), v, atol=1e-12)
    assert force_velocity_inverse(-0.3) == pytest.approx(-1.0)  # f clipped at 0 -> −v_max
    assert force_velocity_inverse(2.0) == pytest.approx(force_velocity_inverse(N_ECC))  # clipped at N


def test_tendon_force_is_fmax_at_reference_strain_and_zero_when_slack():
    lslack = 0.25
    assert tendon_force(lslack * (1 + EPS_REF), lslack) == pytest.approx(1.0)
    assert tendon_force(lslack * 0.99, lslack) == 0.0
    assert tendon_force(lslack * (1 + EPS_REF / 2), lslack) == pytest.approx(0.25)


def test_parallel_and_buffer_elements_engage_only_outside_the_normal_range():
    assert parallel_minus_buffer_force(1.0) == 0.0
    assert parallel_minus_buffer_force(0.8) == 0.0
    assert parallel_minus_buffer_force(1.0 + W) == pytest.approx(1.0)  # PE = F_max at l_opt(1+w)
    lmin = 1 - W
    assert parallel_minus_buffer_force(lmin - W / 2) == pytest.approx(-1.0)  # BE = F_max at ε_be


def _muscles(nsub=4, dt=0.001, activation=0.5, stretch=1.0):
    params = MuscleParams.h0914(1)
    m = Muscles(params, dt=dt, nsub=nsub)
    l_mtu = params.lslack + stretch * params.lopt * np.cos(params.pennation)
    m.equilibrate(l_mtu, activation=activation)
    return m, l_mtu


@pytest.mark.parametrize("activation", [0.05, 0.5, 1.0])
def test_isometric_equilibrium_tendon_force_equals_ce_plus_pe_minus_be(activation):
    m, l_mtu = _muscles(activation=activation, stretch=1.05)
    excitation = np.full((1, 14), activation)
    for _ in range(1000):  # 1 s at fixed length and constant excitation
        m.step(l_mtu, np.zeros_like(l_mtu), excitation)
    p = m.params
    lce_norm = m.state.lce / p.lopt
    ce = m.state.act * force_length(lce_norm)  # v_ce -> 0, f_v = 1
    balance = (ce + parallel_minus_buffer_force(lce_norm)) * np.cos(p.pennation)
    np.testing.assert_allclose(m.force_norm, balance, atol=2e-4)
    np.testing.assert_allclose(m.vce_norm, 0.0, atol=1e-3)
    # and the equilibrium initializer found the same state
    m2, _ = _muscles(activation=activation, stretch=1.05)
    np.testing.assert_allclose(m2.state.lce, m.state.lce, rtol=1e-3)


def _stretch_run(nsub: int, dt: float = 0.001, seconds: float = 1.0) -> np.ndarray:
    """Force (F/F_max) under a 2 Hz, ±1 cm MTU stretch at minimal excitation."""
    m, l0 = _muscles(nsub=nsub, dt=dt, activation=0.01)
    excitation = np.full((1, 14), 0.01)
    forces = []
    for k in range(int(round(seconds / dt))):
        t = k * dt
        l_mtu = l0 + 0.01 * math.sin(2 * math.pi * 2 * t)
        v_mtu = np.full_like(l0, 0.01 * 2 * math.pi * 2 * math.cos(2 * math.pi * 2 * t))
        m.step(l_mtu, v_mtu, excitation)
        forces.append(m.force_norm[0].copy())
    return np.array(forces)


def test_chosen_scheme_does_not_chatter_where_explicit_euler_at_1ms_does():
    smooth = _stretch_run(nsub=4)
    explicit = _stretch_run(nsub=1)
    assert np.abs(np.diff(smooth, axis=0)).max() < 0.01  # < 1 % F_max per 1 ms step
    assert np.abs(np.diff(explicit, axis=0)).max() > 0.05  # the failure mode docs/notebook/gaits.md, The previous physics, describes


def test_halving_the_step_barely_changes_the_force():
    coarse = _stretch_run(nsub=4)
    fine = _stretch_run(nsub=8)
    assert np.abs(coarse - fine).max() < 0.005


def test_activation_rises_with_10ms_time_constant():
    m, l_mtu = _muscles(activation=0.01)
    excitation = np.ones((1, 14))
    for _ in range(10):
        m.step(l_mtu, np.zeros_like(l_mtu), excitation)
    expected = 1 - (1 - 0.01) * math.exp(-1.0)
    np.testing.assert_allclose(m.state.act, expected, rtol=1e-9)


def _hfd_muscles(path) -> dict[str, dict[str, float]]:
    """Every point_path_muscle's scalar fields, read from the hfd text by a regex of its own."""
    import re

    text = path.read_text()
    out = {}
    for block in re.findall(r"point_path_muscle\s*\{(.*?)path\s*\[", text, flags=re.S):
        fields = dict(re.findall(r"(\w+)\s*=\s*([^\s]+)", block))
        name = fields.pop("name")
        out[name] = {k: float(v) for k, v in fields.items()}
    return out


def test_h0914_parameters_from_the_hfd(hfd_path):
    hfd = _hfd_muscles(hfd_path)
    assert set(hfd) == set(MUSCLE_NAMES)
    p = MuscleParams.h0914(2)
    assert p.fmax.shape == (2, 14)
    for i, name in enumerate(MUSCLE_NAMES):
        assert p.fmax[1, i] == hfd[name]["max_isometric_force"], name
        assert p.lopt[1, i] == hfd[name]["optimal_fiber_length"], name
        assert p.lslack[1, i] == hfd[name]["tendon_slack_length"], name
    # v_max is Geyer & Herr 2010's, not the hfd's: 12 l_opt/s, soleus 6 (slow fibres)
    assert p.vmax[0, MUSCLE_NAMES.index("soleus_r")] == 6.0 and p.vmax[0, 0] == 12.0
