"""The kernel's algorithm as a tight serial C loop (``qlearning_ref.c``), built with the system compiler.

``demoshape bench`` measures the numba kernel against it in the same run, so the ratio says how close the kernel
is to what a plain compiled loop does on this machine. It is built on first use into a temporary folder with
``cc -O2`` (or ``$CC``) and loaded with ctypes; nothing is installed. When no C compiler is on the machine,
:func:`available` says why and the bench leaves the C figures out.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np

SOURCE = Path(__file__).with_name("qlearning_ref.c")
FLAGS = ("-O2", "-ffp-contract=off", "-shared", "-fPIC")
"""``-ffp-contract=off``: no fused multiply-add, which would round differently from numba's (and Python's) code."""


def compiler() -> str | None:
    """The C compiler to use: ``$CC``, else ``cc``, ``gcc`` or ``clang`` on the PATH; None if there is none."""
    for name in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if name and shutil.which(name):
            return name
    return None


@lru_cache(maxsize=1)
def _library() -> ctypes.CDLL:
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler (cc, gcc or clang) on this machine")
    folder = tempfile.mkdtemp(prefix="demoshape-cref-")
    atexit.register(shutil.rmtree, folder, True)
    lib = Path(folder) / "libqlearning_ref.so"
    subprocess.run([cc, *FLAGS, "-o", str(lib), str(SOURCE)], check=True, capture_output=True, text=True)
    dll = ctypes.CDLL(str(lib))
    f = dll.qlearning_ref
    ptr, i64, f64 = ctypes.c_void_p, ctypes.c_int64, ctypes.c_double
    f.argtypes = [ptr, ptr, i64, i64, ptr, ptr, i64, ptr, ctypes.c_int32, i64, f64, f64, f64, i64, i64, ptr, ptr]
    f.restype = None
    return dll


def available() -> str | None:
    """None when the C loop can be built and loaded here, else the reason it cannot."""
    try:
        _library()
    except (RuntimeError, OSError, subprocess.CalledProcessError) as e:
        detail = getattr(e, "stderr", None) or str(e)
        return f"C reference unavailable: {detail.strip()}"
    return None


def _pointer(a: np.ndarray, dtype: type, writable: bool = False) -> int:
    if a.dtype != dtype or not a.flags.c_contiguous or (writable and not a.flags.writeable):
        raise ValueError(f"expected a C-contiguous {np.dtype(dtype).name} array")
    return int(a.ctypes.data)


def learn_c(
    q: np.ndarray,
    rng: np.ndarray,
    nxt: np.ndarray,
    rew: np.ndarray,
    terminal: np.ndarray,
    potential: np.ndarray | None,
    start: int,
    alpha: float,
    gamma: float,
    epsilon: float,
    n_episodes: int,
    max_steps: int,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`demoshape.core.qlearning.learn` in C, one run after another on one core; same arguments, same results.

    ``q`` ``(runs, states, 4)`` and ``rng`` ``(runs,)`` are updated in place (they must be C-contiguous float64
    and uint64: the C code writes into them directly). Returns the returns and agent steps ``(runs, n_episodes)``.
    """
    runs, n_states = q.shape[0], q.shape[1]
    goals = np.flatnonzero(terminal)
    if len(goals) != 1:
        raise ValueError(f"the kernel expects exactly one goal state, got {len(goals)}")
    if rng.shape != (runs,) or nxt.shape != (n_states, 4) or rew.shape != (n_states, 4):
        raise ValueError("q, rng, nxt and rew do not agree in runs and states")
    nxt = np.ascontiguousarray(nxt, dtype=np.int32)
    rew = np.ascontiguousarray(rew, dtype=np.float64)
    phi = np.ascontiguousarray(potential if potential is not None else np.zeros(n_states), dtype=np.float64)
    returns = np.zeros((runs, n_episodes))
    steps = np.zeros((runs, n_episodes), dtype=np.int64)
    _library().qlearning_ref(
        _pointer(q, np.float64, True),
        _pointer(rng, np.uint64, True),
        runs,
        n_states,
        _pointer(nxt, np.int32),
        _pointer(rew, np.float64),
        int(goals[0]),
        _pointer(phi, np.float64),
        int(potential is not None),
        start,
        alpha,
        gamma,
        epsilon,
        n_episodes,
        max_steps,
        _pointer(returns, np.float64, True),
        _pointer(steps, np.int64, True),
    )
    return returns, steps
