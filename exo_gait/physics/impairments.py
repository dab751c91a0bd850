"""Impairments: named conditions and spec strings -> per-simulation muscle parameters.

A condition scales a muscle's `fmax` (weakness) or `lopt` (shortening), on one or both sides.
It is written as a named condition (CONDITIONS), a spec term `<muscle>.<field>=<factor>` where
<muscle> is a group (`hamstrings`, both sides) or a muscle (`hamstrings_r`), or several of either
joined by `+`:

    short_hamstring                      hamstrings l_opt × 0.8
    soleus.fmax=0.5                      both soleus at half strength
    hamstrings_r.lopt=0.85+weak_iliopsoas

Severity: a training condition is also a family of bodies from the healthy wearer to the named
condition, written `<family>@<s>` (alone or as a `+` term) with s the factor of the condition's one
term, in the family's range (SEVERITY_FAMILIES):

    short_hamstring@0.9                  hamstrings l_opt × 0.9 (s in [0.8, 1])
    weak_hamstring@0.5                   hamstrings F_max × 0.5 (s in [0.2, 1])
    weak_iliopsoas@0.75                  iliopsoas F_max × 0.75 (s in [0.5, 1])

s = 1 is the healthy body, s at the range's end the named condition itself.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from exo_gait.errors import UserError
from exo_gait.physics.model import MUSCLE_GROUPS, MUSCLE_NAMES
from exo_gait.physics.muscles import MuscleParams

FIELDS = ("fmax", "lopt")
HEALTHY = "healthy"

CONDITIONS: dict[str, str] = {
    HEALTHY: "",
    "short_hamstring": "hamstrings.lopt=0.8",
    "weak_hamstring": "hamstrings.fmax=0.2",
    "weak_iliopsoas": "iliopsoas.fmax=0.5",
    "short_hamstring_0.9": "hamstrings.lopt=0.9",
    "weak_hamstring_0.4": "hamstrings.fmax=0.4",
    "weak_hamstring_0.8+short_hamstring_0.9": "hamstrings.fmax=0.8+hamstrings.lopt=0.9",
    "short_iliopsoas_0.7": "iliopsoas.lopt=0.7",
}
TRAINING_CONDITIONS = ("short_hamstring", "weak_hamstring", "weak_iliopsoas")
ZERO_SHOT_CONDITIONS = (
    "short_hamstring_0.9",
    "weak_hamstring_0.4",
    "weak_hamstring_0.8+short_hamstring_0.9",
    "short_iliopsoas_0.7",
)
PATIENT_CONDITIONS = TRAINING_CONDITIONS + ZERO_SHOT_CONDITIONS

SEVERITY_FAMILIES = TRAINING_CONDITIONS
"""Conditions with a severity, `<family>@<s>`: the factor of their one term runs from it to 1."""

_TERM = re.compile(r"^(?P<muscle>[a-z_]+)\.(?P<field>[a-z_]+)=(?P<factor>[^=+]+)$")


class ConditionError(UserError):
    """A condition or spec string that cannot be understood (the user's mistake: one line in exo-gait)."""


@dataclass(frozen=True)
class Impairment:
    """A parsed condition: its name and the factor on each (muscle, field), both (14,)."""

    name: str
    fmax_scale: np.ndarray
    lopt_scale: np.ndarray

    @property
    def is_healthy(self) -> bool:
        return bool(np.all(self.fmax_scale == 1.0) and np.all(self.lopt_scale == 1.0))

    def describe(self) -> str:
        """Human-readable list of the changes, e.g. 'hamstrings_r lopt x0.8, ...'."""
        parts = []
        for field, scale in (("fmax", self.fmax_scale), ("lopt", self.lopt_scale)):
            parts += [f"{MUSCLE_NAMES[i]} {field} x{scale[i]:g}" for i in np.flatnonzero(scale != 1.0)]
        return ", ".join(parts) or "healthy"


def _help() -> str:
    return (
        f"named conditions: {', '.join(CONDITIONS)}; or spec terms <muscle>.<field>=<factor> with "
        f"<muscle> one of {', '.join(MUSCLE_GROUPS)} (both sides) or {', '.join(MUSCLE_NAMES)}, "
        f"<field> one of {', '.join(FIELDS)} and a positive factor, or a severity {_families()}, joined by '+'"
    )


def severity_range(family: str) -> tuple[float, float]:
    """(end, 1.0): the severities of a family, its named condition's factor to the healthy 1."""
    if family not in SEVERITY_FAMILIES:
        raise ConditionError(f"{family!r} is not a severity family. Valid: {_families()}")
    return float(_TERM.match(CONDITIONS[family])["factor"]), 1.0


def _families() -> str:
    return ", ".join(f"{f}@<s> with s in [{severity_range(f)[0]:g}, 1]" for f in SEVERITY_FAMILIES)


def severity_term(family: str, s: float) -> str:
    """The spec term of a family at severity s, e.g. ('short_hamstring', 0.9) -> 'hamstrings.lopt=0.9'."""
    muscle_field = CONDITIONS[family].split("=")[0]
    return f"{muscle_field}={float(s)!r}"


def severity_condition(family: str, s: float) -> str:
    """The condition `<family>@<s>` (parse_severity's inverse), e.g. ('short_hamstring', 0.9) -> 'short_hamstring@0.9'."""
    return f"{family}@{float(s)!r}"


def parse_severity(spec: str) -> tuple[str, float] | None:
    """(family, s) of a `<family>@<s>` condition (see module doc), None for any other condition;
    ConditionError, naming the valid families and ranges, for a bad family or s."""
    spec = spec.strip()
    if "@" not in spec:
        return None
    family, _, text = spec.partition("@")
    family = family.strip()
    if family not in SEVERITY_FAMILIES:
        raise ConditionError(f"unknown severity family {family!r} in {spec!r}. Valid: {_families()}")
    lo, hi = severity_range(family)
    try:
        s = float(text)
    except ValueError:
        raise ConditionError(f"severity {text.strip()!r} in {spec!r} is not a number. Valid: {_families()}") from None
    if not lo <= s <= hi:  # NaN fails too
        raise ConditionError(f"severity {s:g} in {spec!r} is outside [{lo:g}, {hi:g}]. Valid: {_families()}")
    return family, s


def _muscle_indices(muscle: str, spec: str) -> list[int]:
    if muscle in MUSCLE_GROUPS:
        return [i for i, n in enumerate(MUSCLE_NAMES) if n.rsplit("_", 1)[0] == muscle]
    if muscle in MUSCLE_NAMES:
        return [MUSCLE_NAMES.index(muscle)]
    raise ConditionError(f"unknown muscle {muscle!r} in condition {spec!r}. Valid: {_help()}")


def parse_condition(spec: str) -> Impairment:
    """Parse a named condition or spec string (see module doc) into an Impairment."""
    spec = spec.strip()
    scales = {f: np.ones(len(MUSCLE_NAMES)) for f in FIELDS}
    if spec in CONDITIONS:
        terms = [t for t in CONDITIONS[spec].split("+") if t]
    else:
        terms = []
        for part in spec.split("+"):
            part = part.strip()
            severity = parse_severity(part)
            if severity is not None:
                terms.append(severity_term(*severity))
            elif part in CONDITIONS:
                terms += [t for t in CONDITIONS[part].split("+") if t]
            else:
                terms.append(part)
    if not spec:
        raise ConditionError(f"empty condition. Use {HEALTHY!r} or: {_help()}")
    for term in terms:
        match = _TERM.match(term)
        if match is None:
            raise ConditionError(f"cannot read {term!r} in condition {spec!r}. Expected {_help()}")
        field = match["field"]
        if field not in FIELDS:
            raise ConditionError(f"unknown field {field!r} in {term!r}. Valid fields: {', '.join(FIELDS)}")
        try:
            factor = float(match["factor"])
        except ValueError:
            raise ConditionError(f"factor {match['factor']!r} in {term!r} is not a number") from None
        if not np.isfinite(factor) or factor <= 0.0:
            raise ConditionError(f"factor in {term!r} must be a finite number > 0, got {factor}")
        for i in _muscle_indices(match["muscle"], spec):
            scales[field][i] *= factor
    return Impairment(spec, scales["fmax"], scales["lopt"])


def impaired_params(conditions: Sequence[str | Impairment] | str | Impairment, base: MuscleParams | None = None) -> MuscleParams:
    """Muscle parameters with one condition per simulation (nsim = len(conditions)).

    A single condition gives nsim = 1. `base` (nsim rows, or one row broadcast) defaults to the
    healthy H0914 values.
    """
    if isinstance(conditions, (str, Impairment)):
        conditions = [conditions]
    impairments = [c if isinstance(c, Impairment) else parse_condition(c) for c in conditions]
    nsim = len(impairments)
    if nsim == 0:
        raise ConditionError("no conditions given")
    base = base if base is not None else MuscleParams.h0914(nsim)
    if base.nsim == 1 and nsim > 1:
        base = MuscleParams.stack([base] * nsim)
    fmax = base.fmax * np.stack([imp.fmax_scale for imp in impairments])
    lopt = base.lopt * np.stack([imp.lopt_scale for imp in impairments])
    return MuscleParams(fmax, lopt, base.lslack.copy(), base.pennation.copy(), base.vmax.copy())

