"""Hunt–Crossley foot–ground contact, as Hyfydy computes it (`contact_force_hunt_crossley` and
`contact_force_hunt_crossley_sb`), for the four foot spheres of H0914 against the ground plane.

Facts (Hyfydy user manual, "Contact Forces"; Simbody's HuntCrossleyForce):
- Materials combine as k = k₁k₂/(k₁ + k₂), c = (c₁ + c₂)/2, μ = √(μ₁μ₂). Both the spheres and the
  plane carry the hfd's `default_material` (stiffness 5975.21, damping 1 s/m, friction 0.9), so
  k = 2987.6, c = 1, μ = 0.9.
- Hyfydy folds the sphere radius into the stiffness, k_hfd = (4/3·√r·k_osim)^(2/3) (5975.21 is
  OpenSim's 2·10⁶ N/m^(3/2)... for r = 0.03 m), so the normal force is
      F_n = (k·d)^(3/2) · (1 + 3/2·c·ḋ),  clamped at ≥ 0,
  with d the penetration depth (m) and ḋ its rate (m/s, positive while sinking) — Simbody's
  (4/3)·k_osim·√r·d^(3/2)·(1 + 3/2·c·ḋ) for the same parameters.
- Friction along −v̂_t (v_t the tangential velocity of the contact point, m/s):
  `hunt_crossley`:    F_t = min(η·|v_t|, μ_s·F_n), η = `viscosity` (N·s/m);
  `hunt_crossley_sb`: Simbody's Stribeck form (attributed to Hollars), with w = |v_t|/v_trans,
      F_t = F_n·(min(w, 1)·(μ_d + 2(μ_s − μ_d)/(1 + w²)) + μ_v·|v_t|).
- The contact point is half-way into the overlap: (x_c, y_c, −d/2) for a sphere centre (x_c, y_c, z_c)
  of radius r over the plane z = 0 (d = r − z_c). Its velocity is that of the foot's material point
  there, from MuJoCo's body velocity `cvel` (rotation, translation at the root's subtree COM):
  v = v_lin + ω × (p − subtree_com[root]) — exact, no finite differences.

Forces are applied to the foot bodies through `xfrc_applied` (force and torque about the body COM
`xipos`, world frame); MuJoCo's own contacts for these spheres are switched off (sim.py).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

# contact laws (PhysicsConfig.contact)
MUJOCO, HUNT_CROSSLEY, HUNT_CROSSLEY_SB = 0, 1, 2
CONTACT_LAWS = {"mujoco": MUJOCO, "hunt_crossley": HUNT_CROSSLEY, "hunt_crossley_sb": HUNT_CROSSLEY_SB}

# layout of the contact parameter vector (ContactParams.vector)
P_LAW, P_STIFFNESS, P_DAMPING, P_MU_STATIC, P_MU_DYNAMIC, P_MU_VISCOUS, P_VISCOSITY, P_TRANSITION = range(8)
N_CONTACT_PARAMS = 8


def combine_materials(k1: float, k2: float, c1: float, c2: float, mu1: float, mu2: float) -> tuple[float, float, float]:
    """Hyfydy's combination of two materials: (stiffness, damping, friction) of the contact."""
    return k1 * k2 / (k1 + k2), 0.5 * (c1 + c2), math.sqrt(mu1 * mu2)


@dataclass(frozen=True)
class ContactParams:
    """One contact law with its combined material (defaults: H0914's default_material on both
    sides, `contact_force_hunt_crossley { viscosity = 1e3 }` as HfdConfig*Planar.zml sets it)."""

    law: str = "hunt_crossley"  # "hunt_crossley", "hunt_crossley_sb" or "mujoco" (MuJoCo's soft contact)
    stiffness: float = 5975.21 / 2  # hfd units (N^(2/3)/m), combined
    damping: float = 1.0  # s/m, combined
    static_friction: float = 0.9
    dynamic_friction: float = 0.9
    viscous_friction: float = 0.0  # s/m (the _sb law's μ_v)
    viscosity: float = 1e3  # N·s/m (the plain law's η)
    transition_velocity: float = 0.15  # m/s (the _sb law)

    def __post_init__(self):
        if self.law not in CONTACT_LAWS:
            raise ValueError(f"contact law {self.law!r} unknown; expected one of {sorted(CONTACT_LAWS)}")
        if self.stiffness <= 0 or self.transition_velocity <= 0 or self.viscosity <= 0:
            raise ValueError("contact stiffness, viscosity and transition_velocity must be > 0")

    @property
    def vector(self) -> np.ndarray:
        """The float vector the compiled kernels read (P_* layout)."""
        v = np.zeros(N_CONTACT_PARAMS)
        v[P_LAW] = CONTACT_LAWS[self.law]
        v[P_STIFFNESS], v[P_DAMPING] = self.stiffness, self.damping
        v[P_MU_STATIC], v[P_MU_DYNAMIC], v[P_MU_VISCOUS] = self.static_friction, self.dynamic_friction, self.viscous_friction
        v[P_VISCOSITY], v[P_TRANSITION] = self.viscosity, self.transition_velocity
        return v


@nb.njit(cache=True, inline="always")
def normal_force(depth: float, depth_rate: float, stiffness: float, damping: float) -> float:
    """Hunt–Crossley normal force (N) at penetration `depth` (m) sinking at `depth_rate` (m/s)."""
    if depth <= 0.0:
        return 0.0
    f = (stiffness * depth) ** 1.5 * (1.0 + 1.5 * damping * depth_rate)
    return f if f > 0.0 else 0.0


@nb.njit(cache=True, inline="always")
def friction_magnitude(slip: float, fn: float, p) -> float:
    """Friction force magnitude (N) at tangential slip speed `slip` (m/s) under normal force fn (N)."""
    if fn <= 0.0 or slip <= 0.0:
        return 0.0
    if p[P_LAW] == HUNT_CROSSLEY_SB:
        w = slip / p[P_TRANSITION]
        mu_s, mu_d = p[P_MU_STATIC], p[P_MU_DYNAMIC]
        return fn * (min(w, 1.0) * (mu_d + 2.0 * (mu_s - mu_d) / (1.0 + w * w)) + p[P_MU_VISCOUS] * slip)
    return min(p[P_VISCOSITY] * slip, p[P_MU_STATIC] * fn)


@nb.njit(cache=True, inline="always")
def sphere_plane_force(center, radius, vel_lin, vel_rot, origin, p):
    """Contact force of a sphere (centre (3,) m, radius m) over the ground plane z = 0.

    vel_lin, vel_rot (3,): the body's velocity at `origin` (3,) (MuJoCo cvel: m/s at the root's
    subtree COM, rad/s). Returns (fx, fy, fz, px, py, pz): the force on the sphere (N, world) and
    the contact point (m); all zero without contact. Allocates nothing (it runs inside MuJoCo's
    control callback: exo_gait.rollout.fused)."""
    depth = radius - center[2]
    if depth <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    px, py, pz = center[0], center[1], -0.5 * depth
    rx, ry, rz = px - origin[0], py - origin[1], pz - origin[2]
    vx = vel_lin[0] + vel_rot[1] * rz - vel_rot[2] * ry
    vy = vel_lin[1] + vel_rot[2] * rx - vel_rot[0] * rz
    vz = vel_lin[2] + vel_rot[0] * ry - vel_rot[1] * rx
    fn = normal_force(depth, -vz, p[P_STIFFNESS], p[P_DAMPING])
    slip = math.sqrt(vx * vx + vy * vy)
    ft = friction_magnitude(slip, fn, p)
    fx = -ft * vx / slip if ft > 0.0 else 0.0
    fy = -ft * vy / slip if ft > 0.0 else 0.0
    return fx, fy, fn, px, py, pz


@nb.njit(cache=True)
def contact_row(geom_xpos, cvel, subtree_com, xipos, spheres, p, body_weight, xfrc, grf, leg_load):
    """The foot contacts of one simulation: forces into `xfrc` (nbody, 6) (the foot bodies' rows
    overwritten), per-sphere forces into `grf` (4, 3) N, per-leg load |Σ F|/body weight into
    `leg_load` (2,). Allocates nothing.

    spheres (4, 5): geom id, body id, root body id, leg (0 right, 1 left), radius (m) per sphere
    (BatchSim's `contact_spheres`). p: ContactParams.vector."""
    for s in range(spheres.shape[0]):
        b = int(spheres[s, 1])
        for j in range(6):
            xfrc[b, j] = 0.0
    for leg in range(2):
        leg_load[leg] = 0.0
    for leg in range(2):
        sx = sy = sz = 0.0
        for s in range(spheres.shape[0]):
            if int(spheres[s, 3]) != leg:
                continue
            g, b, root = int(spheres[s, 0]), int(spheres[s, 1]), int(spheres[s, 2])
            fx, fy, fz, px, py, pz = sphere_plane_force(geom_xpos[g], spheres[s, 4], cvel[b, 3:6], cvel[b, 0:3], subtree_com[root], p)
            grf[s, 0], grf[s, 1], grf[s, 2] = fx, fy, fz
            if fz <= 0.0:
                continue
            rx, ry, rz = px - xipos[b, 0], py - xipos[b, 1], pz - xipos[b, 2]
            xfrc[b, 0] += fx
            xfrc[b, 1] += fy
            xfrc[b, 2] += fz
            xfrc[b, 3] += ry * fz - rz * fy
            xfrc[b, 4] += rz * fx - rx * fz
            xfrc[b, 5] += rx * fy - ry * fx
            sx += fx
            sy += fy
            sz += fz
        leg_load[leg] = math.sqrt(sx * sx + sy * sy + sz * sz) / body_weight
