"""Write the H0914 MJCF (`h0914.xml`) from SCONE's `H0914.hfd`.

    python -m exo_gait.physics.model.build third_party/scone-h0914/H0914.hfd exo_gait/physics/model/h0914.xml

Conventions (docs/notebook/gaits.md, "The previous physics"):
- hfd frames are x forward, y up, z right; MuJoCo is z up: (x, y, z)_hfd -> (x, -z, y)_mj, so the
  hfd's z rotations become hinges about `0 -1 0` (positive = hip flexion, knee extension,
  ankle dorsiflexion, pelvis tilt nose-up... as in SCONE).
- `pelvis_ty` is the absolute height of the pelvis origin (the slide joint's `ref` is its initial
  height), `pelvis_tx` the forward position.
- hfd body coordinates are relative to the body's centre of mass. Each MuJoCo body frame sits at
  its joint (the pelvis frame at the OpenSim pelvis origin, 0.0707 m in front of the pelvis COM,
  so `pelvis_tx/ty` mean what they mean in SCONE's initial-state files).
- The torso is welded to the pelvis (the hfd locks the back joint).
- Joint limits are soft and applied by the simulator (exo_gait.physics.sim), not as MuJoCo constraints;
  their stiffness/damping are written into the model as `user` data of each joint.
- Muscles are spatial tendons through sites, driven by `general` tendon actuators with gear -1, so
  the control value is the (positive, pulling) tendon force in N. Four exoskeleton motors act on the
  hip and knee hinges; their control is the torque in N·m, limited to ±50.
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from exo_gait.physics.model.hfd import load_hfd, vec3

DEFAULT_LIMIT_STIFFNESS = 500.0  # N·m/rad, hfd model_options.joint_limit_stiffness
PELVIS_DOFS = ("pelvis_tx", "pelvis_ty", "pelvis_tilt")
HFD_JOINT_TO_DOF = {"hip": "hip_flexion", "knee": "knee_angle", "ankle": "ankle_angle"}
EXO_JOINTS = ("hip_flexion_r", "knee_angle_r", "hip_flexion_l", "knee_angle_l")
EXO_TORQUE_LIMIT = 50.0  # N·m


def mj(p: tuple[float, float, float]) -> tuple[float, float, float]:
    """hfd (x fwd, y up, z right) -> MuJoCo (x fwd, y left, z up)."""
    x, y, z = p
    return (x, -z, y)


def add(a, b):
    return tuple(ai + bi for ai, bi in zip(a, b))


def neg(a):
    return tuple(-ai for ai in a)


def fmt(v) -> str:
    return " ".join(f"{x:.6g}" if abs(x) > 1e-12 else "0" for x in v)


def build_mjcf(hfd_path: str | Path) -> str:
    """Return the MJCF text of the H0914 model described by the hfd file."""
    hfd = load_hfd(hfd_path)
    bodies = {b["name"]: b for b in hfd["body"]}
    material = hfd.get("material", [{}])[0]
    friction = float(material.get("static_friction", 0.9))
    default_limit_k = float(hfd.get("model_options", [{}])[0].get("joint_limit_stiffness", DEFAULT_LIMIT_STIFFNESS))

    # Frame of each body relative to its COM (in MuJoCo axes): joint location in the child's COM frame.
    # com_in_frame[b] is where body b's COM sits in b's MuJoCo frame.
    com_in_frame = {"pelvis": mj(vec3(bodies["pelvis"].get("pos")))}
    children: dict[str, list[str]] = {}
    for name, body in bodies.items():
        joint = body.get("joint")
        if joint is None:
            continue
        children.setdefault(joint["parent"], []).append(name)
        com_in_frame[name] = neg(mj(vec3(joint["pos_in_child"])))

    def site_pos(body: str, p_hfd) -> tuple[float, float, float]:
        return add(com_in_frame[body], mj(p_hfd))

    sites: dict[str, list[str]] = {}
    tendons: list[str] = []
    for muscle in hfd["point_path_muscle"]:
        points = []
        for k, point in enumerate(muscle["path"]):
            sname = f"{muscle['name']}_p{k}"
            sites.setdefault(point["body"], []).append(
                f'<site name="{sname}" pos="{fmt(site_pos(point["body"], vec3(point["pos"])))}" size="0.004"/>'
            )
            points.append(f'<site site="{sname}"/>')
        tendons.append(
            f'    <spatial name="{muscle["name"]}" width="0.003">\n      ' + "\n      ".join(points) + "\n    </spatial>"
        )
    geoms: dict[str, list[str]] = {}
    for geom in hfd["geometry"]:
        if geom.get("type") != "sphere":
            continue
        pos = site_pos(geom["body"], vec3(geom["pos"]))
        geoms.setdefault(geom["body"], []).append(
            f'<geom name="{geom["name"]}" class="contact" size="{geom["radius"]:.6g}" pos="{fmt(pos)}"/>'
        )
        # touch sensors need a site volume around the contact sphere
        sites.setdefault(geom["body"], []).append(
            f'<site name="{geom["name"]}_touch" type="sphere" size="{geom["radius"] + 0.005:.6g}" pos="{fmt(pos)}" group="4"/>'
        )

    def inertial(name: str) -> str:
        b = bodies[name]
        ix, iy, iz = vec3(b["inertia"])
        return (
            f'<inertial pos="{fmt(com_in_frame[name])}" mass="{b["mass"]:.6g}" '
            f'diaginertia="{fmt((ix, iz, iy))}"/>'
        )

    def joint_xml(name: str, joint: dict) -> str:
        side = name.rsplit("_", 1)[-1]
        dof = f"{HFD_JOINT_TO_DOF[joint['name'].rsplit('_', 1)[0]]}_{side}"
        lo, hi = joint["limits"]["z"]
        k = float(joint.get("limit_stiffness", default_limit_k))
        d = float(joint.get("limit_damping", 0.0))
        return (
            f'<joint name="{dof}" type="hinge" axis="0 -1 0" range="{lo:.6g} {hi:.6g}" limited="false" '
            f'user="{math.radians(lo):.8g} {math.radians(hi):.8g} {k:.6g} {d:.6g}"/>'
        )

    def body_xml(name: str, depth: int) -> list[str]:
        pad = "  " * depth
        body = bodies[name]
        joint = body["joint"]
        parent = joint["parent"]
        pos = add(com_in_frame[parent], mj(vec3(joint["pos_in_parent"])))
        lines = [f'{pad}<body name="{name}" pos="{fmt(pos)}">', f"{pad}  {inertial(name)}"]
        if joint["name"] != "back":
            lines.append(f"{pad}  {joint_xml(name, joint)}")
        lines.append(f'{pad}  <geom class="bone" fromto="0 0 0 {fmt(com_in_frame[name])}"/>')
        lines += [f"{pad}  {g}" for g in geoms.get(name, [])]
        lines += [f"{pad}  {s}" for s in sites.get(name, [])]
        for child in children.get(name, []):
            lines += body_xml(child, depth + 1)
        lines.append(f"{pad}</body>")
        return lines

    pelvis_lines = [
        '    <body name="pelvis" pos="0 0 0.95">',
        f"      {inertial('pelvis')}",
        '      <joint name="pelvis_tx" type="slide" axis="1 0 0" limited="false"/>',
        '      <joint name="pelvis_ty" type="slide" axis="0 0 1" ref="0.95" limited="false"/>',
        '      <joint name="pelvis_tilt" type="hinge" axis="0 -1 0" limited="false"/>',
        f'      <geom class="bone" fromto="0 0 0 {fmt(com_in_frame["pelvis"])}"/>',
    ]
    pelvis_lines += [f"      {s}" for s in sites.get("pelvis", [])]
    for child in children["pelvis"]:
        pelvis_lines += body_xml(child, 3)
    pelvis_lines.append("    </body>")

    muscles = [m["name"] for m in hfd["point_path_muscle"]]
    actuators = [
        f'    <general name="{m}" tendon="{m}" gear="-1" ctrllimited="false"/>' for m in muscles
    ] + [
        f'    <motor name="exo_{j}" joint="{j}" gear="1" ctrllimited="true" '
        f'ctrlrange="{-EXO_TORQUE_LIMIT:g} {EXO_TORQUE_LIMIT:g}"/>'
        for j in EXO_JOINTS
    ]
    contact_geoms = [g["name"] for g in hfd["geometry"] if g.get("type") == "sphere"]
    sensors = [f'    <touch name="{g}" site="{g}_touch"/>' for g in contact_geoms]

    return "\n".join(
        [
            "<!-- H0914 planar musculoskeletal model (9 DoF, 14 muscles) with a hip/knee exoskeleton.",
            "     Generated by `python -m exo_gait.physics.model.build` from SCONE's H0914.hfd (Apache-2.0);",
            "     see exo_gait/physics/model/build.py for the frame conventions. -->",
            '<mujoco model="h0914">',
            '  <compiler angle="degree" autolimits="true"/>',
            '  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler"/>',
            "  <size nuser_jnt=\"4\" nuserdata=\"3\"/>",
            "  <default>",
            '    <geom contype="0" conaffinity="0" group="1"/>',
            '    <default class="bone"><geom type="capsule" size="0.02" rgba="0.9 0.85 0.75 1" mass="0"/></default>',
            f'    <default class="contact"><geom type="sphere" contype="1" conaffinity="0" condim="3" '
            f'friction="{friction:g} 0.005 0.0001" group="0" rgba="0.2 0.4 0.8 1" mass="0"/></default>',
            "  </default>",
            "  <worldbody>",
            f'    <geom name="ground" type="plane" size="0 0 1" contype="0" conaffinity="1" condim="3" friction="{friction:g} 0.005 0.0001" group="0" rgba="0.5 0.5 0.5 1"/>',
            *pelvis_lines,
            "  </worldbody>",
            "  <tendon>",
            *tendons,
            "  </tendon>",
            "  <actuator>",
            *actuators,
            "  </actuator>",
            "  <sensor>",
            *sensors,
            "  </sensor>",
            "</mujoco>",
            "",
        ]
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description="Convert SCONE's H0914.hfd into the exo_gait MJCF.")
    parser.add_argument("hfd", type=Path, help="path to H0914.hfd")
    parser.add_argument("out", type=Path, help="MJCF file to write")
    args = parser.parse_args(argv)
    args.out.write_text(build_mjcf(args.hfd))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
