"""The physics of a walk, as SCONE configures Hyfydy: `PhysicsConfig`, and its reader from
SCONE's `.scone` scenarios and `.zml` include files (`ModelHyfydy { composite_force { ... }
error_control_integrator_psem { ... } fixed_control_step_size = ... }`).

    physics = read_scone_physics("third_party/scone-h0914/Gait_-_H0914_-_Hyfydy.scone")

SCONE's files are `key = value` pairs and `key { ... }` blocks (the hfd syntax, model/hfd.py), with
`# comments` and `<< path >>` includes resolved relative to the including file (SCONE also looks in
its `data/` folder: a `data/NAME` include that is missing is looked up next to the file). What is read:
- `composite_force`: `contact_force_hunt_crossley { viscosity }` or
  `contact_force_hunt_crossley_sb { transition_velocity }`; `planar_joint_force_pnld` (else the
  linear `_pd` form); `muscle_force_gh2010` or `muscle_force_m2012fast { xi, v_max,
  use_pennation_during_equilibration }`;
- the integrator block's `activation_rate`, `deactivation_rate`;
- `fixed_control_step_size` (s): the controller updates at this period and holds its excitations.
The contact material comes from the model (H0914.hfd's default_material on both sides).
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from exo_gait.physics.activation import ActivationParams
from exo_gait.physics.contact import ContactParams
from exo_gait.physics.joint_limits import JOINT_LIMIT_LAWS
from exo_gait.physics.model.hfd import as_dict, parse_hfd
from exo_gait.physics.muscles import MUSCLE_MODELS, muscle_law


@dataclass(frozen=True)
class M2012Params:
    """Hyfydy's `muscle_force_m2012fast` options."""

    xi: float = 0.1  # fibre damping (F_max per l_opt/s)
    v_max: float = 10.0  # l_opt/s
    use_pennation_during_equilibration: bool = False


@dataclass(frozen=True)
class PhysicsConfig:
    """Which law computes each force of the body. `PhysicsConfig()` is Hyfydy's as the GH2010
    scenario configures it (HfdConfigGH2010Planar.zml): Hunt–Crossley contact, Hyfydy's
    activation, pnld joint limits, Geyer–Herr muscles. `PhysicsConfig.mujoco()` is the previous
    physics (MuJoCo's soft contact, τ = 10 ms activation, linear limits), kept for comparison."""

    contact: ContactParams = field(default_factory=ContactParams)
    activation: ActivationParams = field(default_factory=ActivationParams)
    joint_limits: str = "pnld"  # "pnld" or "linear"
    muscle: str = "gh2010"  # "gh2010" or "m2012"
    m2012: M2012Params = field(default_factory=M2012Params)
    control_step: float = 0.0  # s: controller update period (0: every physics step)
    equilibration_activation: float = 0.05  # muscles are first equilibrated at this activation (SCONE's default)
    activations_from_controller: bool = True  # then re-equilibrated at the controller's first excitations (SCONE)
    source: str = ""  # where it was read from (a .scone file), for records
    dt: float = 0.0005  # s: the physics (and reflex) step; part of the model (params/physics.yaml)
    muscle_substeps: int = 1  # muscle sub-steps per physics step
    name: str = ""  # its name in params/physics.yaml, when it has one

    def __post_init__(self):
        if self.joint_limits not in JOINT_LIMIT_LAWS:
            raise ValueError(f"joint_limits {self.joint_limits!r} unknown; expected one of {sorted(JOINT_LIMIT_LAWS)}")
        if self.muscle not in MUSCLE_MODELS:
            raise ValueError(f"muscle model {self.muscle!r} unknown; expected one of {sorted(MUSCLE_MODELS)}")
        if not 0.0 < self.equilibration_activation <= 1.0:
            raise ValueError(f"equilibration_activation must be in (0, 1], got {self.equilibration_activation}")
        if self.dt <= 0 or self.muscle_substeps < 1:
            raise ValueError(f"physics needs dt > 0 s and muscle_substeps >= 1, got {self.dt}, {self.muscle_substeps}")
        if self.control_step < 0:
            raise ValueError(f"control_step must be >= 0 s, got {self.control_step}")

    def muscle_law(self):
        """Its muscle and activation laws as muscles.Muscles takes them (a muscles.muscle_law vector)."""
        return muscle_law(self.activation, self.muscle, self.m2012.xi, self.m2012.v_max,
                          self.m2012.use_pennation_during_equilibration)

    @staticmethod
    def mujoco() -> "PhysicsConfig":
        """The previous physics: MuJoCo's contact, first-order activation, linear joint limits, 1 ms."""
        return PhysicsConfig(ContactParams(law="mujoco"), ActivationParams(law="first_order"), "linear", "gh2010",
                             equilibration_activation=0.01, activations_from_controller=False, dt=0.001,
                             muscle_substeps=4, name="mujoco")

    @staticmethod
    def named(name: "str | PhysicsConfig | None" = None) -> "PhysicsConfig":
        """A physics by its name in params/physics.yaml (None or "": the file's `default`), or a
        path to a .scone / .zml file whose ModelHyfydy block sets it. A PhysicsConfig is returned
        as it is."""
        if isinstance(name, PhysicsConfig):
            return name
        return _named(str(name or ""))


def physics_table() -> dict:
    """params/physics.yaml: {"default": name, "physics": {name: entry}}."""
    import yaml

    from exo_gait.resources import data_path

    table = yaml.safe_load(data_path("params", "physics.yaml").read_text())
    if not isinstance(table, dict) or not isinstance(table.get("physics"), dict) or table.get("default") not in table["physics"]:
        raise ValueError("params/physics.yaml must hold `default: NAME` and `physics: {NAME: ...}` with NAME among them")
    return table


@functools.cache
def _named(name: str) -> PhysicsConfig:
    table = physics_table()
    entries = table["physics"]
    key = name or table["default"]
    if key in entries:
        entry = dict(entries[key])
        if entry.pop("builtin", None) == "mujoco":
            base = PhysicsConfig.mujoco()
        elif "scone" in entry:
            from exo_gait.resources import input_path

            base = read_scone_physics(input_path(entry.pop("scone")))
        else:
            raise ValueError(f"params/physics.yaml: {key!r} needs `scone: FILE` or `builtin: mujoco`")
        fields = {f: type(getattr(base, f))(v) for f, v in entry.items() if f in ("control_step", "dt", "muscle_substeps")}
        contact = {f: float(v) for f, v in entry.items() if f in CONTACT_KEYS}
        unknown = set(entry) - set(fields) - set(contact) - set(PRODUCT_KEYS)
        if unknown:
            raise ValueError(f"params/physics.yaml: {key!r} has unknown keys {sorted(unknown)}; expected "
                             f"scone/builtin, control_step, dt, muscle_substeps, {', '.join(CONTACT_KEYS)}, reflex, bags")
        return replace(base, name=key, contact=replace(base.contact, **contact), **fields)
    if Path(key).suffix in (".scone", ".zml"):
        from exo_gait.resources import input_path

        return read_scone_physics(input_path(key))
    raise ValueError(f"physics {name!r} unknown: expected one of {sorted(entries)} (params/physics.yaml) "
                     "or a SCONE .scone/.zml file")


PRODUCT_KEYS = ("reflex", "bags")
CONTACT_KEYS = ("static_friction", "dynamic_friction")  # a model file's material, where it differs from the shipped H0914.hfd
PRODUCTS_OF_UNNAMED = "hyfydy"  # a physics given as a .scone file walks with hyfydy's reflex set and bags


@dataclass(frozen=True)
class Products:
    """What was made on a physics (params/physics.yaml): the reflex set every condition walks with
    unless told (`reflex`: a file, or a directory of per-condition sets with a healthy.yaml), and
    the folder of its gait bags (`bags`: <condition>/ bag directories; healthy is the reference)."""

    reflex: str
    bags: str


def physics_products(physics: "PhysicsConfig | str | None" = None) -> Products:
    """The reflex set and bags of a physics (by its name; an unnamed one takes hyfydy's)."""
    physics = PhysicsConfig.named(physics)
    entries = physics_table()["physics"]
    entry = entries.get(physics.name) or entries.get(PRODUCTS_OF_UNNAMED, {})
    if "reflex" not in entry or "bags" not in entry:
        raise ValueError(f"params/physics.yaml: {physics.name or PRODUCTS_OF_UNNAMED!r} needs `reflex:` and `bags:`")
    return Products(str(entry["reflex"]), str(entry["bags"]))


def default_physics() -> PhysicsConfig:
    """The physics every command uses unless told (params/physics.yaml's `default`)."""
    return _named("")


_INCLUDE = re.compile(r"<<\s*(.+?)\s*>>")


def expand_includes(path: str | Path, _depth: int = 0) -> str:
    """The text of a SCONE file with its `<< file >>` includes replaced by their (expanded) text."""
    path = Path(path)
    if _depth > 16:
        raise ValueError(f"{path}: includes nested deeper than 16 (a cycle?)")
    if not path.is_file():
        raise FileNotFoundError(f"SCONE file {path} not found")

    def include(m: re.Match) -> str:
        name = m.group(1).strip().strip('"')
        for candidate in (path.parent / name, path.parent / Path(name).name):
            if candidate.is_file():
                return expand_includes(candidate, _depth + 1)
        raise FileNotFoundError(f"{path}: include {name!r} not found (looked in {path.parent})")

    return _INCLUDE.sub(include, path.read_text())


def _find(block: list[tuple[str, Any]], key: str) -> list[tuple[str, Any]] | None:
    """The first block named `key`, searched depth-first."""
    for k, v in block:
        if k == key and isinstance(v, list):
            return v
        if isinstance(v, list) and v and isinstance(v[0], tuple):
            found = _find(v, key)
            if found is not None:
                return found
    return None


def physics_from_blocks(model_block: dict[str, Any], source: str = "") -> PhysicsConfig:
    """PhysicsConfig from a parsed ModelHyfydy block (as_dict form), or a bare config (.zml) holding
    `composite_force` and an integrator block."""
    forces = model_block.get("composite_force")
    if not isinstance(forces, dict):
        raise ValueError(f"{source or 'SCONE model'}: no composite_force block (is it a ModelHyfydy scenario?)")
    contact = ContactParams()
    if "contact_force_hunt_crossley_sb" in forces:
        opts = forces["contact_force_hunt_crossley_sb"]
        opts = opts if isinstance(opts, dict) else {}
        contact = replace(contact, law="hunt_crossley_sb", transition_velocity=float(opts.get("transition_velocity", 0.1)))
    elif "contact_force_hunt_crossley" in forces:
        opts = forces["contact_force_hunt_crossley"]
        opts = opts if isinstance(opts, dict) else {}
        contact = replace(contact, law="hunt_crossley", viscosity=float(opts.get("viscosity", 1e3)))
    else:
        raise ValueError(f"{source}: composite_force has no Hunt–Crossley contact force; found {sorted(forces)}")
    limits = "pnld" if any(k in forces for k in ("planar_joint_force_pnld", "joint_force_pnld")) else "linear"
    muscle, m2012 = "gh2010", M2012Params()
    if "muscle_force_m2012fast" in forces:
        opts = forces["muscle_force_m2012fast"]
        opts = opts if isinstance(opts, dict) else {}
        muscle = "m2012"
        m2012 = M2012Params(float(opts.get("xi", 0.1)), float(opts.get("v_max", 10.0)),
                            bool(float(opts.get("use_pennation_during_equilibration", 0))))
    elif "muscle_force_gh2010" not in forces:
        raise ValueError(f"{source}: composite_force has no muscle force (muscle_force_gh2010 or muscle_force_m2012fast)")
    integrator = next((v for k, v in model_block.items() if k.endswith("integrator") or k.endswith("integrator_psem")), {})
    integrator = integrator if isinstance(integrator, dict) else {}
    activation = ActivationParams(
        "hyfydy", float(integrator.get("activation_rate", 100.0)), float(integrator.get("deactivation_rate", 25.0))
    )
    return PhysicsConfig(contact, activation, limits, muscle, m2012,
                         float(model_block.get("fixed_control_step_size", 0.0)),
                         float(model_block.get("initial_equilibration_activation", 0.05)),
                         bool(float(model_block.get("initialize_activations_from_controller", 1))), source)


def read_scone_physics(path: str | Path) -> PhysicsConfig:
    """PhysicsConfig of a SCONE scenario (.scone, its ModelHyfydy block) or config (.zml)."""
    tree = parse_hfd(expand_includes(path))
    model = _find(tree, "ModelHyfydy")
    block = as_dict(model if model is not None else tree)
    return physics_from_blocks(block, str(path))
