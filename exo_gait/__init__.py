"""exo_gait: exoskeleton assistance for pathological gait, learned by inverse RL on the H0914
musculoskeletal model in MuJoCo. With gymnasium installed, importing exo_gait registers the
patients as `exo_gait/Exo-v0` (exo_gait.learning.gymnasium_env).

Numba's on-disk cache keys a compiled function by its own source file only, so a cached kernel that
calls one in another module (sim.prepare_row -> muscles.muscle_row -> m2012.substep) keeps the old
callee after that module changes, silently. Unless NUMBA_CACHE_DIR is set, the cache here lives in a
folder named after a hash of every compiled module's source (_numba_cache_dir): any change to one
of them compiles afresh.

Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set, importing exo_gait before torch sets
GOMP_SPINCOUNT (OPENMP_SPIN): torch's OpenMP threads (libgomp) then sleep after a short spin
instead of spinning ~300,000 times at each barrier and after each parallel region. Beside another
process on the same cores (a CMA-ES run, a second training run) the default spin costs the
2-thread update several times its time, the spinning thread holding the core the other thread
waits for (docs/notebook/training_speed.md); alone it is the same. It changes no number.
"""
import hashlib
import os
from pathlib import Path

_COMPILED = ("physics", "control", "rollout", "evaluation/metrics.py")  # every module with numba kernels


def _numba_cache_dir() -> Path:
    """~/.cache/exo_gait/numba/<hash of the sources of the numba-compiled modules>."""
    root = Path(__file__).resolve().parent
    digest = hashlib.sha256()
    for part in _COMPILED:
        path = root / part
        for f in sorted(path.rglob("*.py")) if path.is_dir() else [path]:
            digest.update(f.relative_to(root).as_posix().encode())
            digest.update(f.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "exo_gait" / "numba"
    return base / digest.hexdigest()[:16]


def _key_numba_cache() -> None:
    if "NUMBA_CACHE_DIR" in os.environ:
        return
    try:
        folder = _numba_cache_dir()
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:  # no writable home: numba's default (beside the sources)
        return
    os.environ["NUMBA_CACHE_DIR"] = str(folder)
    import sys

    if "numba" in sys.modules:  # imported before exo_gait: tell its config too
        from numba.core import config

        config.CACHE_DIR = str(folder)


OPENMP_SPIN = "1000"
"""GOMP_SPINCOUNT set on import when neither it nor OMP_WAIT_POLICY is (libgomp reads it when torch
loads it: an import of torch before exo_gait's keeps libgomp's default)."""


def _short_openmp_spin() -> None:
    if "OMP_WAIT_POLICY" not in os.environ and "GOMP_SPINCOUNT" not in os.environ:
        os.environ["GOMP_SPINCOUNT"] = OPENMP_SPIN


def _register_gymnasium() -> None:
    try:
        import gymnasium
    except ImportError:  # gymnasium is optional for the core
        return
    if "exo_gait/Exo-v0" not in gymnasium.registry:
        gymnasium.register("exo_gait/Exo-v0", entry_point="exo_gait.learning.gymnasium_env:ExoGymEnv",
                           vector_entry_point="exo_gait.learning.gymnasium_env:ExoVectorEnv")


_key_numba_cache()
_short_openmp_spin()
_register_gymnasium()
