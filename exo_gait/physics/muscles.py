"""Muscle–tendon units, vectorized over `(nsim, 14)`: Geyer–Herr (2010), or Hyfydy's M2012
(Millard 2013, m2012.py), selected by the muscle law vector (`muscle_law`).

What follows describes the Geyer–Herr model; M2012 shares the state (fibre length, activation),
the sub-stepping and the sensed values.

Each MTU is a contractile element (CE) with a parallel elastic element (PE) and a buffer elastic
element (BE), in series with a compliant tendon (SE), at a fixed pennation angle φ:

    F_se = (F_ce + F_pe − F_be)·cos φ,   l_mtu = l_se + l_ce·cos φ
    F_ce = A·F_max·f_l(l_ce)·f_v(v_ce)

Conventions and choices (docs/notebook/gaits.md, "The previous physics"; M2012: docs/physics.md):
- v_ce > 0 is lengthening (SCONE's sign). Velocities are normalized by v_max = `vmax`·l_opt, with
  `vmax` = 12 l_opt/s (6 for soleus, as in Geyer & Herr 2010).
- f_l(l) = exp(c·|(l − l_opt)/(w·l_opt)|³), w = 0.56, c = ln 0.05.
- f_v follows Geyer & Herr 2010 (not the thesis's eq. 3.3, whose lengthening branch differs):
  shortening (v < 0, v in v_max units) f_v = (1 + v)/(1 − K·v); lengthening
  f_v = N + (N − 1)(v − 1)/(7.56·K·v + 1); K = 5, N = 1.5. The lengthening branch tends to
  N + (N − 1)/(7.56 K) ≈ 1.513 ≈ N.
- Tendon F_se = F_max·(ε/ε_ref)² for ε > 0, ε_ref = 0.04. PE = F_max·((l − l_opt)/(w·l_opt))² above
  l_opt; BE = F_max·((l_min − l)/(l_opt·w/2))² below l_min = (1 − w)·l_opt.
- Activation: Hyfydy's da/dt = (u − a)(c₁u + c₂) or Geyer–Herr's τ·dA/dt = u − A, τ = 0.01 s
  (activation.py; `Muscles(activation=...)`), updated once per sub-step.
- The CE velocity comes from inverting f_v at the force balance; the inverted f_v is clipped to
  [0, N] (|v_ce| ≤ v_max) and the CE force denominator A·f_l is floored at `MIN_ACT_FL`.

Integration scheme (part of the model, fixed here and tested): each physics step of `dt` is split
into `nsub` explicit-Euler sub-steps of the CE length (default 4 × 0.25 ms under 1 ms physics), the
MTU length moving linearly with the MTU velocity over the step; the force applied during the step is
the mean of the sub-step tendon forces. Plain explicit Euler at 1 ms chatters (docs/notebook/gaits.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from exo_gait.physics import m2012
from exo_gait.physics.activation import N_ACTIVATION_PARAMS, ActivationParams, activation_update
from exo_gait.physics.model import MUSCLE_GROUPS, MUSCLE_NAMES

W = 0.56  # width of the force–length curve (l_opt units)
C = math.log(0.05)  # force–length residual at l_opt·(1 ± w)
N_ECC = 1.5  # eccentric force enhancement
K_CURV = 5.0  # force–velocity curvature
EPS_REF = 0.04  # tendon reference strain (F_se = F_max at ε_ref)
MIN_ACT_FL = 1e-3  # floor of A·f_l when inverting the force–velocity relation
MIN_ACTIVATION = 0.01
VMAX_DEFAULT = 12.0  # l_opt/s
VMAX_SOLEUS = 6.0  # l_opt/s

# H0914 values from SCONE's H0914.hfd, per muscle group (both sides equal).
_HFD = {  # fmax N, lopt m, lslack m, pennation rad
    "hamstrings": (2594.0, 0.109, 0.31, 0.0),
    "glut_max": (1944.0, 0.147, 0.127, 0.0),
    "iliopsoas": (2342.0, 0.1, 0.163, 0.139626),
    "vasti": (4530.0, 0.087, 0.136, 0.0523599),
    "gastroc": (2241.0, 0.06, 0.39, 0.296706),
    "soleus": (3549.0, 0.05, 0.25, 0.436332),
    "tib_ant": (1759.0, 0.098, 0.223, 0.0872665),
}


GH2010, M2012 = 0, 1
MUSCLE_MODELS = {"gh2010": GH2010, "m2012": M2012}
# the muscle law vector: ActivationParams.vector (A_* slots), then these
L_MODEL, L_XI, L_VMAX, L_EQ_PENNATION = N_ACTIVATION_PARAMS + np.arange(4)
N_LAW = N_ACTIVATION_PARAMS + 4


def muscle_law(activation: ActivationParams, model: str = "gh2010", xi: float = 0.1, v_max: float = 10.0,
               pennation_in_equilibrium: bool = False) -> np.ndarray:
    """The float vector the compiled kernels read: activation law, muscle model, and M2012's fibre
    damping ξ, v_max (l_opt/s) and whether equilibration uses the pennation angle."""
    if model not in MUSCLE_MODELS:
        raise ValueError(f"muscle model {model!r} unknown; expected one of {sorted(MUSCLE_MODELS)}")
    if xi <= 0 or v_max <= 0:
        raise ValueError("M2012 needs xi > 0 and v_max > 0")
    return np.concatenate([activation.vector, [MUSCLE_MODELS[model], xi, v_max, float(pennation_in_equilibrium)]])


@dataclass(frozen=True)
class MuscleParams:
    """Per-simulation MTU parameters, each `(nsim, 14)` in MUSCLE_NAMES order."""

    fmax: np.ndarray  # N, maximum isometric force
    lopt: np.ndarray  # m, optimal CE length
    lslack: np.ndarray  # m, tendon slack length
    pennation: np.ndarray  # rad, fixed pennation angle
    vmax: np.ndarray  # l_opt/s, maximum shortening velocity

    @property
    def nsim(self) -> int:
        return self.fmax.shape[0]

    @staticmethod
    def h0914(nsim: int = 1) -> "MuscleParams":
        """The healthy H0914 values, repeated for `nsim` simulations."""
        rows = np.array([_HFD[name.rsplit("_", 1)[0]] for name in MUSCLE_NAMES])
        vmax = np.array([VMAX_SOLEUS if n.startswith("soleus") else VMAX_DEFAULT for n in MUSCLE_NAMES])
        tile = lambda v: np.ascontiguousarray(np.tile(v, (nsim, 1)), dtype=np.float64)  # noqa: E731
        return MuscleParams(tile(rows[:, 0]), tile(rows[:, 1]), tile(rows[:, 2]), tile(rows[:, 3]), tile(vmax))

    def select(self, ids) -> "MuscleParams":
        return MuscleParams(*(np.ascontiguousarray(getattr(self, f)[ids]) for f in self.__dataclass_fields__))

    @staticmethod
    def stack(rows: "list[MuscleParams]") -> "MuscleParams":
        return MuscleParams(*(np.concatenate([getattr(r, f) for r in rows]) for f in MuscleParams.__dataclass_fields__))


assert tuple(g for g in MUSCLE_GROUPS) == tuple(_HFD)  # one table, one order


# ---------------------------------------------------------------- curves (scalar, compiled) --
@nb.njit(cache=True, inline="always")
def _fl(l_norm: float) -> float:
    return math.exp(C * abs((l_norm - 1.0) / W) ** 3)


@nb.njit(cache=True, inline="always")
def _fv(v_norm: float) -> float:
    if v_norm < 0.0:
        v = max(v_norm, -1.0)
        return (1.0 + v) / (1.0 - K_CURV * v)
    return N_ECC + (N_ECC - 1.0) * (v_norm - 1.0) / (7.56 * K_CURV * v_norm + 1.0)


@nb.njit(cache=True, inline="always")
def _fv_inverse(f: float) -> float:
    """Normalized CE velocity (v_max units) giving f_v = f; f clipped to [0, N]."""
    if f < 1.0:
        f = max(f, 0.0)
        return (f - 1.0) / (1.0 + K_CURV * f)
    f = min(f, N_ECC)
    return (f - 1.0) / ((N_ECC - 1.0) - 7.56 * K_CURV * (f - N_ECC))


@nb.njit(cache=True, inline="always")
def _tendon(l_se: float, lslack: float) -> float:
    """Tendon force / F_max."""
    eps = (l_se - lslack) / lslack
    return (eps / EPS_REF) ** 2 if eps > 0.0 else 0.0


@nb.njit(cache=True, inline="always")
def _pe_minus_be(l_norm: float) -> float:
    """(F_pe − F_be) / F_max at normalized CE length."""
    out = 0.0
    if l_norm > 1.0:
        out += ((l_norm - 1.0) / W) ** 2
    lmin = 1.0 - W
    if l_norm < lmin:
        out -= ((lmin - l_norm) / (0.5 * W)) ** 2
    return out


@nb.vectorize(["float64(float64)"], cache=True)
def force_length(l_norm):
    """f_l at CE length l_norm = l_ce/l_opt (dimensionless)."""
    return _fl(l_norm)


@nb.vectorize(["float64(float64)"], cache=True)
def force_velocity(v_norm):
    """f_v at CE velocity v_norm = v_ce/(v_max·l_opt); negative is shortening."""
    return _fv(v_norm)


@nb.vectorize(["float64(float64)"], cache=True)
def force_velocity_inverse(f):
    """v_ce/(v_max·l_opt) at which f_v equals f (f clipped to [0, N])."""
    return _fv_inverse(f)


@nb.vectorize(["float64(float64, float64)"], cache=True)
def tendon_force(l_se, lslack):
    """Tendon force / F_max at tendon length l_se (m) for slack length lslack (m)."""
    return _tendon(l_se, lslack)


@nb.vectorize(["float64(float64)"], cache=True)
def parallel_minus_buffer_force(l_norm):
    """(F_pe − F_be)/F_max at l_norm = l_ce/l_opt."""
    return _pe_minus_be(l_norm)


# ------------------------------------------------------------------------- state and kernels --
@nb.njit(cache=True, inline="always")
def _substep(lm, lce, act, fmax, lopt, lslack, cos_p, vmax, h):
    """One explicit-Euler sub-step of one MTU. Returns (lce_next, F_se N, v_ce m/s)."""
    f_se = _tendon(lm - lce * cos_p, lslack)
    l_norm = lce / lopt
    denom = max(act * _fl(l_norm), MIN_ACT_FL)
    f_v = (f_se / cos_p - _pe_minus_be(l_norm)) / denom
    v_ce = _fv_inverse(f_v) * vmax * lopt
    lce_next = max(lce + v_ce * h, 0.05 * lopt)
    return lce_next, f_se * fmax, v_ce


@nb.njit(cache=True)
def muscle_row(
    l_mtu, v_mtu, excitation, lce, act, fmax, lopt, lslack, cos_p, vmax, dt, nsub, law,
    force_out, force_norm_out, lce_norm_out, vce_norm_out,
):
    """Advance the 14 MTUs of one simulation by dt (s) in `nsub` sub-steps, in place; every
    argument but dt, nsub and law (`muscle_law`) is a (14,) row of the arrays `muscle_step`
    describes (M2012 reads its v_max from the law, not the `vmax` row)."""
    h = dt / nsub
    millard = law[L_MODEL] == M2012
    for j in range(lce.shape[0]):
        u = min(max(excitation[j], MIN_ACTIVATION), 1.0)
        a = act[j]
        l = lce[j]
        total = 0.0
        f = 0.0
        v = 0.0
        for k in range(nsub):
            a = activation_update(u, a, h, law)
            lm = l_mtu[j] + v_mtu[j] * (k + 1) * h
            if millard:
                sin_opt = math.sqrt(max(1.0 - cos_p[j] * cos_p[j], 0.0))
                l, f, v = m2012.substep(lm, l, a, lopt[j], lslack[j], sin_opt, law[L_VMAX], law[L_XI], h)
                f *= fmax[j]
            else:
                l, f, v = _substep(lm, l, a, fmax[j], lopt[j], lslack[j], cos_p[j], vmax[j], h)
            total += f
        act[j] = a
        lce[j] = l
        force_out[j] = total / nsub
        force_norm_out[j] = f / fmax[j]
        lce_norm_out[j] = l / lopt[j]
        vce_norm_out[j] = v / lopt[j]


@nb.njit(cache=True)
def muscle_step(
    l_mtu, v_mtu, excitation, lce, act, fmax, lopt, lslack, cos_p, vmax, dt, nsub, law,
    force_out, force_norm_out, lce_norm_out, vce_norm_out,
):
    """Advance every MTU of every simulation by dt (s) in `nsub` sub-steps, in place.

    l_mtu, v_mtu (nsim, 14): MTU length (m) and velocity (m/s) at the start of the step.
    excitation (nsim, 14): neural excitation, clipped to [0.01, 1] here.
    lce, act (nsim, 14): CE length (m) and activation — the state, updated in place.
    force_out (nsim, 14): mean tendon force over the step (N), to apply during the physics step.
    force_norm_out, lce_norm_out, vce_norm_out: F_se/F_max, l_ce/l_opt, v_ce/l_opt (1/s) at the end.
    """
    for i in range(lce.shape[0]):
        muscle_row(
            l_mtu[i], v_mtu[i], excitation[i], lce[i], act[i], fmax[i], lopt[i], lslack[i], cos_p[i], vmax[i],
            dt, nsub, law, force_out[i], force_norm_out[i], lce_norm_out[i], vce_norm_out[i],
        )


@nb.njit(cache=True)
def equilibrium_lce(l_mtu, act, lopt, lslack, cos_p, law, out):
    """CE length (m) at static equilibrium (v_ce = 0) for MTU length l_mtu (m) and activation act.

    Geyer–Herr: solves F_se(l_mtu − l_ce·cos φ) = (A·f_l(l_ce) + f_pe − f_be)·cos φ; M2012:
    m2012.equilibrium_residual = 0; by bisection on l_ce, the bracket running from 0.05·l_opt to
    the length at which the tendon goes slack.
    """
    nsim, nm = l_mtu.shape
    millard = law[L_MODEL] == M2012
    pennation = law[L_EQ_PENNATION] != 0.0
    for i in range(nsim):
        for j in range(nm):
            lo_ = 0.05 * lopt[i, j]
            hi = max((l_mtu[i, j] - lslack[i, j]) / (cos_p[i, j] if not millard or pennation else 1.0), lo_)
            sin_opt = math.sqrt(max(1.0 - cos_p[i, j] * cos_p[i, j], 0.0))
            for _ in range(80):
                mid = 0.5 * (lo_ + hi)
                ln = mid / lopt[i, j]
                if millard:
                    g = m2012.equilibrium_residual(l_mtu[i, j], mid, act[i, j], lopt[i, j], lslack[i, j], sin_opt, pennation)
                else:
                    g = _tendon(l_mtu[i, j] - mid * cos_p[i, j], lslack[i, j]) - (
                        act[i, j] * _fl(ln) + _pe_minus_be(ln)
                    ) * cos_p[i, j]
                if g > 0.0:  # tendon pulls harder than the fibre: the fibre is too short
                    lo_ = mid
                else:
                    hi = mid
            out[i, j] = 0.5 * (lo_ + hi)


@dataclass
class MuscleState:
    """CE length (m) and activation of every MTU, `(nsim, 14)` each."""

    lce: np.ndarray
    act: np.ndarray


class Muscles:
    """The 14 MTUs of `nsim` simulations: parameters, state and the compiled step.

    `step()` writes the mean tendon forces of the step into `self.force` (N) and the sensed values
    `force_norm`, `lce_norm`, `vce_norm` (F/F_max, l_ce/l_opt, v_ce/l_opt in 1/s).
    """

    def __init__(
        self, params: MuscleParams, dt: float = 0.001, nsub: int = 4,
        activation: ActivationParams = ActivationParams(law="first_order"),
        law: np.ndarray | None = None,
    ):
        """law: a `muscle_law` vector (default: Geyer–Herr with `activation`)."""
        self.params = params
        self.dt = float(dt)
        self.nsub = int(nsub)
        self.law = np.ascontiguousarray(law if law is not None else muscle_law(activation), dtype=np.float64)
        if self.law.shape != (N_LAW,):
            raise ValueError(f"muscle law vector must have shape ({N_LAW},), got {self.law.shape}")
        self.millard = self.law[L_MODEL] == M2012
        self.cos_pennation = np.ascontiguousarray(np.cos(params.pennation))
        shape = params.fmax.shape
        self.state = MuscleState(params.lopt.copy(), np.full(shape, MIN_ACTIVATION))
        self.force = np.zeros(shape)
        self.force_norm = np.zeros(shape)
        self.lce_norm = np.ones(shape)
        self.vce_norm = np.zeros(shape)

    def set_params(self, params: MuscleParams, ids=None) -> None:
        """Replace the parameters of simulations `ids` (all when None)."""
        ids = slice(None) if ids is None else ids
        for name in MuscleParams.__dataclass_fields__:
            getattr(self.params, name)[ids] = getattr(params, name)
        self.cos_pennation[ids] = np.cos(params.pennation)

    def equilibrate(self, l_mtu: np.ndarray, ids=None, activation: float | np.ndarray = MIN_ACTIVATION) -> None:
        """Put the CE of simulations `ids` at static equilibrium for the MTU lengths `l_mtu`
        (nsim, 14) m with activation `activation` (a number, or (len(ids), 14)), which becomes
        their activation state."""
        ids = np.arange(self.force.shape[0]) if ids is None else np.asarray(ids)
        p = self.params
        act = np.ascontiguousarray(np.broadcast_to(np.asarray(activation, dtype=np.float64), (len(ids), l_mtu.shape[1])))
        out = np.empty_like(act)
        equilibrium_lce(np.ascontiguousarray(l_mtu[ids]), act, p.lopt[ids], p.lslack[ids], self.cos_pennation[ids],
                        self.law, out)
        self.state.lce[ids] = out
        self.state.act[ids] = activation
        self.lce_norm[ids] = out / p.lopt[ids]
        self.vce_norm[ids] = 0.0
        if self.millard:
            cos_a = np.sqrt(1.0 - np.minimum(p.lopt[ids] * np.sin(p.pennation[ids]) / out, m2012.MAX_SIN_PENNATION) ** 2)
            if not self.law[L_EQ_PENNATION]:
                cos_a = np.ones_like(out)
            l_t = l_mtu[ids] - out * cos_a
            eps = np.maximum((l_t - p.lslack[ids]) / p.lslack[ids], 0.0)
            self.force_norm[ids] = (m2012.C_T1 * eps + m2012.C_T2) * eps
        else:
            self.force_norm[ids] = tendon_force(l_mtu[ids] - out * self.cos_pennation[ids], p.lslack[ids])
        self.force[ids] = self.force_norm[ids] * p.fmax[ids]

    def step(self, l_mtu: np.ndarray, v_mtu: np.ndarray, excitation: np.ndarray) -> np.ndarray:
        """Advance by dt; returns the mean tendon force of the step, (nsim, 14) N."""
        p = self.params
        muscle_step(
            l_mtu, v_mtu, excitation, self.state.lce, self.state.act,
            p.fmax, p.lopt, p.lslack, self.cos_pennation, p.vmax, self.dt, self.nsub, self.law,
            self.force, self.force_norm, self.lce_norm, self.vce_norm,
        )
        return self.force
