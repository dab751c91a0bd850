"""The walker's step (rollout.kernel.walker_row) run inside MuJoCo's step: the fused path.

Stepped, a control period of 10 ms is twenty round trips through Python (one `Batch.step` per
physics step), and between the batch's multi-threaded MuJoCo calls the kernel runs on one core.
`FusedStep` runs `walker_row` from MuJoCo's control callback (`mjcb_control`, a numba `cfunc`), so
that one `Batch.step(nstep)` runs whole physics steps of every simulation on the batch's threads:
per mj_step of simulation i, after MuJoCo's position and velocity stages, walker_row on its state;
then MuJoCo's actuation, acceleration, constraint and integration stages. The stepped path runs the
same walker_row before each one-step `Batch.step`, so the two give bit-identical states
(tests/test_fused.py).

How the callback finds its data: the batch keeps one mjData per simulation (`persistent`), whose
`userdata` (3 values, model/h0914.xml) holds a tag, the simulation's index and the index of a slot
of a module-level table (`_SLOTS`) that holds the address of the call's StepContext array. It
checks the model before anything else: a model with fewer than 3 userdata (any model but ours) is
left alone before its mjData is read, so a user's model may step in the same process and thread
pool; then the tag, the slot, and the model's sizes against the context's. The callback's
signature is MuJoCo's documented mjfGeneric; the mjData and mjModel members it reads are at their
byte offsets in the structs of MuJoCo's public headers (include/mujoco/mjdata.h, mjmodel.h, as
mujoco.introspect describes them, laid out by ctypes: `mjdata_layout`, `_c_struct`). MuJoCo's
Python API offers no other route to them from inside a step (bound arrays are the batch's state
rows and copies, `rollout` takes open-loop controls). Before the callback is made, a MuJoCo version
the layout was not validated on is refused (VALIDATED_VERSIONS) and the layout is checked on probe
MjData and the H0914 MjModel without reading past the members it uses; a refusal is a
RuntimeError, on which the walker takes the stepped path.
"""
from __future__ import annotations

import ctypes
import re
import sys
import threading
from functools import cache
from pathlib import Path

import mujoco
import numba as nb
import numpy as np
from numba import types

from exo_gait.physics.model import load_model
from exo_gait.physics.sim import NMUSCLE
from exo_gait.rollout.kernel import (
    C_NBODY,
    C_NGEOM,
    C_NQ,
    C_NSENSORDATA,
    C_NSIM,
    C_NU,
    C_NV,
    N_CONTEXT,
    f64_ptr,
    i32_ptr,
    i64_ptr,
    walker_row,
)

TAG = 7321.0  # userdata[0] of a simulation set up for the fused step
FIELDS = ("qpos", "qvel", "ctrl", "qfrc_applied", "ten_length", "ten_velocity", "xipos", "sensordata", "userdata",
          "geom_xpos", "cvel", "subtree_com", "xfrc_applied")

# The context table: userdata[2] of a simulation in a fused call holds the index of a slot here
# (a small integer, exact as a float64), whose value is the address of that call's context array.
# The table is never reallocated: the compiled callback holds its address.
N_SLOTS = 64
_SLOTS = np.zeros(N_SLOTS, dtype=np.int64)
_SLOTS_LOCK = threading.Lock()


def _claim_slot(address: int) -> int:
    with _SLOTS_LOCK:
        free = np.flatnonzero(_SLOTS == 0)
        if not free.size:
            raise RuntimeError(f"fused step: all {N_SLOTS} context slots are in use")
        slot = int(free[0])
        _SLOTS[slot] = address
        return slot


def _release_slot(slot: int) -> None:
    with _SLOTS_LOCK:
        _SLOTS[slot] = 0


# MuJoCo versions whose mjData layout this module was checked on: the public header
# include/mujoco/mjdata.h of the wheel, its description in mujoco.introspect, and the probe check
# below all agree there. Another version is refused before any of its memory is read.
VALIDATED_VERSIONS = frozenset({"4.0.1"})

# C types of mjData's scalar members (mjtype.h; sizes asserted by mjassert.h)
_C_TYPES = {"int": ctypes.c_int, "mjtSize": ctypes.c_int64, "size_t": ctypes.c_size_t, "uintptr_t": ctypes.c_size_t,
            "uint64_t": ctypes.c_uint64, "mjtBool": ctypes.c_bool, "mjtNum": ctypes.c_double}


def check_mujoco_version() -> str:
    """The installed MuJoCo's version, if the fused step was validated on it; else RuntimeError.

    Both the Python bindings' version and the loaded library's (mj_versionString) must be one of
    VALIDATED_VERSIONS."""
    versions = {mujoco.__version__, mujoco.mj_versionString()}
    if len(versions) != 1 or not versions <= VALIDATED_VERSIONS:
        raise RuntimeError(f"fused step: MuJoCo {'/'.join(sorted(versions))} is not a version its mjData layout "
                           f"was validated on ({', '.join(sorted(VALIDATED_VERSIONS))})")
    return mujoco.__version__


def _header_field_names() -> list[str] | None:
    """mjData's member names in declaration order, read from the wheel's include/mujoco/mjdata.h
    (None where the wheel ships no header)."""
    path = Path(mujoco.__file__).parent / "include" / "mujoco" / "mjdata.h"
    if not path.is_file():
        return None
    found = re.search(r"typedef struct mjData_ \{(.*?)\} mjData;", path.read_text(), re.S)
    if found is None:
        raise RuntimeError(f"fused step: no mjData struct in {path}")
    body = re.sub(r"//[^\n]*|/\*.*?\*/", "", found.group(1), flags=re.S)
    names = []
    for decl in body.split(";"):
        if decl.strip():
            name = re.search(r"(\w+)\s*(\[[^\]]*\]\s*)*$", decl.strip())
            if name is None:
                raise RuntimeError(f"fused step: unreadable mjData member {decl.strip()!r} in {path}")
            names.append(name.group(1))
    return names


@cache
def _c_struct(name: str, last: str | None = None) -> type[ctypes.Structure]:
    """MuJoCo's struct `name` as a ctypes Structure, from the public header's declarations as
    mujoco.introspect describes them: ctypes lays members out by the platform's C rules. With
    `last`, only its members up to and including that one (a prefix has the whole struct's layout)."""
    from mujoco.introspect import ast_nodes, structs

    def c_type(t):
        if isinstance(t, ast_nodes.PointerType):
            return ctypes.c_void_p
        if isinstance(t, ast_nodes.ArrayType):
            inner = c_type(t.inner_type)
            for n in reversed(t.extents):
                inner = inner * n
            return inner
        if isinstance(t, ast_nodes.ValueType) and t.name in _C_TYPES:
            return _C_TYPES[t.name]
        if isinstance(t, ast_nodes.ValueType) and t.name in structs.STRUCTS:
            return _c_struct(t.name)
        raise RuntimeError(f"fused step: {name} has a member of type {t}, unknown to this module")

    decl = structs.STRUCTS.get(name)
    if decl is None or not all(isinstance(f, ast_nodes.StructFieldDecl) for f in decl.fields):
        raise RuntimeError(f"fused step: mujoco.introspect does not describe {name} member by member")
    members = list(decl.fields)
    if last is not None:
        names = [f.name for f in members]
        if last not in names:
            raise RuntimeError(f"fused step: MuJoCo {mujoco.__version__}'s {name} has no {last}")
        members = members[: names.index(last) + 1]
    return type(f"{name}_{last}" if last else name, (ctypes.Structure,),
                {"_fields_": [(f.name, c_type(f.type)) for f in members]})


MODEL_FIELDS = ("nq", "nv", "nu", "nuserdata")  # the mjModel sizes the callback checks before it reads any mjData


def mjmodel_offsets() -> tuple[tuple[int, int], ...]:
    """(byte offset, byte size) in the mjModel struct of each of MODEL_FIELDS, from the public
    header's layout, checked on the H0914 model (each reads as the bindings' value); RuntimeError
    where they do not, or on a MuJoCo version not validated (check_mujoco_version)."""
    check_mujoco_version()
    return _validated_model_offsets()


@cache
def _validated_model_offsets() -> tuple[tuple[int, int], ...]:
    struct = _c_struct("mjModel", MODEL_FIELDS[-1])
    out = tuple((getattr(struct, f).offset, getattr(struct, f).size) for f in MODEL_FIELDS)
    model = load_model()
    raw = ctypes.string_at(model._address, ctypes.sizeof(struct))
    for f, (offset, size) in zip(MODEL_FIELDS, out):
        if size not in (4, 8) or int.from_bytes(raw[offset:offset + size], sys.byteorder, signed=True) != getattr(model, f):
            raise RuntimeError(f"fused step: mjModel.{f} is not at byte {offset} of MuJoCo {mujoco.__version__}'s struct")
    return out


def mjdata_layout() -> dict[str, tuple[int, int, str]]:
    """mjData's members: name -> (byte offset, byte size, kind: 'pointer', 'array' or 'value'),
    for the installed MuJoCo, from its public header (include/mujoco/mjdata.h, via
    mujoco.introspect; where the wheel ships the header, the two must name the same members in the
    same order). Raises RuntimeError where they differ or a member's type is unknown."""
    from mujoco.introspect import ast_nodes, structs

    fields = structs.STRUCTS["mjData"].fields
    header = _header_field_names()
    if header is not None and header != [f.name for f in fields]:
        raise RuntimeError("fused step: mujoco.introspect's mjData differs from include/mujoco/mjdata.h")
    struct = _c_struct("mjData")
    kinds = {f.name: "pointer" if isinstance(f.type, ast_nodes.PointerType)
             else "array" if isinstance(f.type, ast_nodes.ArrayType) else "value" for f in fields}
    return {name: (getattr(struct, name).offset, getattr(struct, name).size, kinds[name]) for name, _ in struct._fields_}


def _check_probe(d: mujoco.MjData, layout: dict, end: int) -> set[str]:
    """Check the layout against one MjData, reading only its struct's first `end` bytes, which lie
    inside the struct by the layout: every member there that the bindings expose must be where the
    layout puts it (a pointer holds the address of the bindings' array, an inline array is at its
    offset, a value reads as the bindings' value). Returns the members checked; RuntimeError on a
    mismatch."""
    raw = ctypes.string_at(d._address, end)
    checked = set()
    for name, (offset, size, kind) in layout.items():
        if offset + size > end or name not in d._all_fields:
            continue
        value = getattr(d, name)
        if kind == "pointer":
            if not isinstance(value, np.ndarray) or value.size == 0:
                continue  # an empty array's numpy address need not be MuJoCo's pointer
            ok = int.from_bytes(raw[offset:offset + 8], sys.byteorder) == value.ctypes.data
        elif kind == "array":
            if not isinstance(value, np.ndarray):
                continue  # arrays of structs (solver, warning, timer): their neighbours are checked
            ok = value.ctypes.data == d._address + offset and value.nbytes == size
        elif isinstance(value, (bool, np.bool_)):
            ok = size == 1 and raw[offset] == int(value)
        elif isinstance(value, (int, np.integer)):
            ok = int.from_bytes(raw[offset:offset + size], sys.byteorder, signed=True) == value
        elif isinstance(value, float):
            ok = size == 8 and np.frombuffer(raw, np.float64, 1, offset)[0] == value
        else:
            continue
        if not ok:
            raise RuntimeError(f"fused step: mjData.{name} is not at byte {offset} of MuJoCo {mujoco.__version__}'s "
                               "struct (its header's layout)")
        checked.add(name)
    return checked


def mjdata_offsets() -> tuple[int, ...]:
    """Byte offsets in the mjData struct of the pointers of FIELDS, then of `time`.

    Refuses (RuntimeError) a MuJoCo version the fused step was not validated on, before reading
    any of its memory; then takes the offsets from the public header's layout (mjdata_layout) and
    checks them on two probe MjData of the H0914 model (_check_probe, reading no byte beyond the
    last member the callback uses): the pointers must hold the addresses of the bindings' arrays,
    `time` the values set there, and every other member up to there its bindings' value."""
    check_mujoco_version()
    return _validated_offsets()


@cache
def _validated_offsets() -> tuple[int, ...]:
    layout = mjdata_layout()
    names = list(FIELDS) + ["time"]
    missing = [f for f in names if f not in layout]
    if missing:
        raise RuntimeError(f"fused step: MuJoCo {mujoco.__version__}'s mjData has no {missing}")
    wrong = [f for f in FIELDS if layout[f][2] != "pointer"] + (["time"] if layout["time"][1:] != (8, "value") else [])
    if wrong:
        raise RuntimeError(f"fused step: mjData.{wrong} are not of the types the callback reads")
    end = max(layout[f][0] + layout[f][1] for f in names)
    model = load_model()
    for k in range(2):
        d = mujoco.MjData(model)
        d.time = 1234.5678 + k
        for f in FIELDS:
            a = getattr(d, f)
            if a.dtype != np.float64 or not a.flags.c_contiguous or a.size == 0:
                raise RuntimeError(f"fused step: mjData.{f} is not a non-empty float64 array")
        checked = _check_probe(d, layout, end)
        if not set(names) <= checked:
            raise RuntimeError(f"fused step: mjData fields {sorted(set(names) - checked)} could not be checked")
    return tuple(layout[f][0] for f in names)


@cache
def _callback(offsets: tuple[int, ...], model_offsets: tuple[tuple[int, int], ...]):
    """The compiled control callback for these mjData and mjModel offsets (compiled once per process)."""
    (o_qpos, o_qvel, o_ctrl, o_qfrc, o_tlen, o_tvel, o_xipos, o_sensor, o_user,
     o_gxpos, o_cvel, o_subcom, o_xfrc, o_time) = offsets
    (om_nq, s_nq), (om_nv, s_nv), (om_nu, s_nu), (om_nuser, s_nuser) = model_offsets
    nwords = max(offsets) // 8 + 1
    slots_address = _SLOTS.ctypes.data

    @nb.njit(inline="always")
    def model_size(m, offset, size):
        if size == 4:
            return np.int64(nb.carray(i32_ptr(m + offset), (1,))[0])
        return nb.carray(i64_ptr(m + offset), (1,))[0]

    @nb.cfunc(types.void(types.intp, types.intp))
    def control(m, d):
        # the model first: a model that is not one of ours (fewer than 3 userdata) is left alone
        # before any of its data is read, so other models may step in this process, any thread
        if m == 0 or d == 0 or model_size(m, om_nuser, s_nuser) < 3:
            return
        dw = nb.carray(i64_ptr(d), (nwords,))
        if dw[o_user // 8] == 0:
            return
        ud = nb.carray(f64_ptr(dw[o_user // 8]), (3,))
        if ud[0] != TAG or not (ud[2] >= 0 and ud[2] < N_SLOTS):
            return
        address = nb.carray(i64_ptr(slots_address), (N_SLOTS,))[int(ud[2])]
        if address == 0:
            return
        c = nb.carray(i64_ptr(address), (N_CONTEXT,))
        if (model_size(m, om_nq, s_nq) != c[C_NQ] or model_size(m, om_nv, s_nv) != c[C_NV]
                or model_size(m, om_nu, s_nu) != c[C_NU] or not (ud[1] >= 0 and ud[1] < c[C_NSIM])):
            return
        nbody = c[C_NBODY]
        walker_row(
            c, int(ud[1]), nb.carray(f64_ptr(d + o_time), (1,))[0],
            nb.carray(f64_ptr(dw[o_qpos // 8]), (c[C_NQ],)), nb.carray(f64_ptr(dw[o_qvel // 8]), (c[C_NV],)),
            nb.carray(f64_ptr(dw[o_ctrl // 8]), (c[C_NU],)), nb.carray(f64_ptr(dw[o_qfrc // 8]), (c[C_NV],)),
            nb.carray(f64_ptr(dw[o_tlen // 8]), (NMUSCLE,)), nb.carray(f64_ptr(dw[o_tvel // 8]), (NMUSCLE,)),
            nb.carray(f64_ptr(dw[o_xipos // 8]), (nbody, 3)), nb.carray(f64_ptr(dw[o_sensor // 8]), (c[C_NSENSORDATA],)),
            nb.carray(f64_ptr(dw[o_gxpos // 8]), (c[C_NGEOM], 3)), nb.carray(f64_ptr(dw[o_cvel // 8]), (nbody, 6)),
            nb.carray(f64_ptr(dw[o_subcom // 8]), (nbody, 3)), nb.carray(f64_ptr(dw[o_xfrc // 8]), (nbody, 6)),
        )

    return control


# MuJoCo's control callback is one per process. The fused calls of every walker (any thread) share
# one installation of ours, counted under a lock: installed by the first call that runs, restored
# to none by the last to finish. Where another callback is installed (a user's), a fused call does
# not replace it and the walker takes its stepped path for that call.
_HOOK_LOCK = threading.Lock()
_HOOK = {"users": 0, "installed": None}


def _enter(control) -> bool:
    with _HOOK_LOCK:
        current = mujoco.get_mjcb_control()
        if _HOOK["users"] == 0:
            if current is not None:
                return False
            mujoco.set_mjcb_control(control.ctypes)
            _HOOK["installed"] = mujoco.get_mjcb_control()
        elif current is not _HOOK["installed"] and current != _HOOK["installed"]:
            return False
        _HOOK["users"] += 1
        return True


def _leave() -> None:
    with _HOOK_LOCK:
        _HOOK["users"] -= 1
        if _HOOK["users"] == 0:
            mujoco.set_mjcb_control(None)
            _HOOK["installed"] = None


class FusedStep:
    """`nstep` physics steps of every simulation of a Walker in one Batch.step call, walker_row
    running inside MuJoCo's step. Use through `Walker.advance`, which takes the stepped path where
    this does not apply (a non-persistent batch, an unvalidated MuJoCo, another control callback)."""

    def __init__(self, walker):
        sim = walker.sim
        m = sim.model
        if m.nuserdata < 3 or m.ntendon < NMUSCLE:
            raise ValueError("fused step: the model needs nuserdata >= 3 (model/h0914.xml)")
        self.control = _callback(mjdata_offsets(), mjmodel_offsets())
        self.nsim = walker.nsim
        self._userdata = sim.batch.bind("userdata")
        self._sim = sim

    def __call__(self, context, active: np.ndarray | None, nstep: int) -> np.ndarray | None:
        """Run `nstep` physics steps of every (or every `active`) simulation with walker_row on
        `context` (a kernel.StepContext) inside MuJoCo's step. Returns the indices of simulations
        that diverged, or None where the callback could not be installed (nothing was stepped)."""
        if not _enter(self.control):
            return None
        slot = _claim_slot(context.array.ctypes.data)
        ud = self._userdata
        ud[:, 0] = TAG
        ud[:, 1] = np.arange(self.nsim)
        ud[:, 2] = slot
        try:
            return self._sim.run_batch(None if active is None else np.asarray(active), nstep)
        finally:
            ud[:, 0] = 0.0
            _release_slot(slot)
            _leave()
