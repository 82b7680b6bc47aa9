"""ISO 7096 operator-seat vibration in simulation, from Python.

The FMI 2.0 FMUs and SSP systems ship inside this package (``fmu_path``, ``ssp_path``): fmpy,
OMSimulator or any FMI tool runs them without Rust. ``run`` runs one case through the packaged
system in the Rust experiment runner (the library behind the ``seatsim`` tool: the same numbers,
to the bit); ``criteria`` evaluates your own records (measured lab data too); ``table1``
reproduces the paper's Table 1; ``sweep`` runs many cases on local threads or a Dask cluster.
"""

from __future__ import annotations

import atexit
import dataclasses
import math
import os
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native

# The systems stay unpacked between runs; their temporary files go at exit.
atexit.register(_native.release_archives)

__all__ = [
    "Case",
    "Result",
    "KINDS",
    "COUPLINGS",
    "FMUS",
    "SYSTEMS",
    "data_dir",
    "fmu_path",
    "ssp_path",
    "run",
    "criteria",
    "table1",
    "transmissibility",
    "sweep",
    "batches_of",
]

#: Seat kinds, as the systems and Table 1 name them.
KINDS: Tuple[str, ...] = tuple(_native.KINDS)
#: How the master couples the FMUs (see the project's docs/masters.md).
COUPLINGS: Tuple[str, ...] = tuple(_native.COUPLINGS)
#: The FMUs and systems in the package.
FMUS: Tuple[str, ...] = tuple(_native.FMUS)
SYSTEMS: Tuple[str, ...] = tuple(_native.SYSTEMS)

Value = Union[float, int, bool, str]


def data_dir() -> str:
    """The directory of the packaged FMUs and ``.ssp`` systems."""
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def _packaged(name: str, suffix: str, known: Sequence[str], what: str) -> str:
    if name not in known:
        raise ValueError(f"{what} {name!r}: expected one of {', '.join(known)}")
    path = os.path.join(data_dir(), name + suffix)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: the package was built without its data")
    return path


def fmu_path(model: str) -> str:
    """The packaged ``<model>.fmu`` (e.g. ``"SeatPlant"``, ``"SemiActiveSeat"``)."""
    return _packaged(model, ".fmu", FMUS, "model")


def ssp_path(system: str) -> str:
    """The packaged ``<system>.ssp`` (e.g. ``"semi-active"``, ``"cabin-active"``)."""
    return _packaged(system, ".ssp", SYSTEMS, "system")


@dataclasses.dataclass(frozen=True)
class Case:
    """One ISO 7096 run of a seat system.

    ``overrides`` sets parameters by ``component.variable`` (components ``floor``, ``seat``,
    ``control``), after the system's calibrated set: ``{"seat.F_c": 10.0}``.
    """

    kind: str = "passive"
    spectral_class: int = 5
    body_mass: float = 75.0
    duration: float = 362.0
    seed: int = 1
    step: float = 1e-3
    coupling: str = "default"
    settle: float = 2.0
    overrides: Mapping[str, Value] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"kind {self.kind!r}: expected one of {', '.join(KINDS)}")
        if self.coupling not in COUPLINGS:
            raise ValueError(
                f"coupling {self.coupling!r}: expected one of {', '.join(COUPLINGS)}"
            )
        if isinstance(self.spectral_class, bool) or not isinstance(self.spectral_class, int) or not 1 <= self.spectral_class <= 9:
            raise ValueError(f"spectral_class {self.spectral_class!r}: expected 1 to 9 (EM1-EM9)")
        for name in ("body_mass", "duration", "step", "settle"):
            x = getattr(self, name)
            if not isinstance(x, (int, float)) or isinstance(x, bool) or not math.isfinite(x):
                raise ValueError(f"{name} {x!r}: expected a finite number")
        if not (self.step > 0 and self.duration > self.settle >= 0):
            raise ValueError(
                f"step {self.step}, settle {self.settle}, duration {self.duration}: expected "
                "step > 0 and 0 <= settle < duration"
            )
        for path in self.overrides:
            if not isinstance(path, str) or path.count(".") < 1:
                raise ValueError(f"overrides: {path!r} is not component.variable")

    def as_dict(self) -> Dict[str, Any]:
        """The case as plain values (one row of a study's table)."""
        d = dataclasses.asdict(self)
        d["overrides"] = dict(self.overrides)
        return d


def _text(value: Value) -> str:
    # repr of a float reads back to the same float; the runner parses it as the variable's type.
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"override value {value!r} is not finite")
        return repr(value)
    if isinstance(value, (int, str)):
        return str(value)
    raise ValueError(f"override value {value!r}: expected a float, int, bool or str")


@dataclasses.dataclass
class Result:
    """A run's figures (TFE_z, s_tz [m], SEAT, VDV and the ISO 2631-1 figures) and its
    recorded signals (``time`` and one numpy array per ``component.variable``)."""

    case: Case
    criteria: Dict[str, float]
    time: np.ndarray
    signals: Dict[str, np.ndarray]

    def __getitem__(self, key: str) -> float:
        return self.criteria[key]


def run(case: Case, record: Iterable[str] = ()) -> Result:
    """Runs ``case`` through the packaged system of its kind (the GIL is released meanwhile).

    ``record`` names more signals to keep (``"seat.p_as"``, ``"control.u_mr"``); ``floor.a_s``,
    ``seat.a_1`` and ``seat.r`` are always recorded.
    """
    if not isinstance(case, Case):
        raise TypeError(f"case: expected a Case, not {type(case).__name__}")
    record = [str(r) for r in record]
    figures, names, time, columns = _native.run(
        data_dir(),
        case.kind,
        case.spectral_class,
        float(case.body_mass),
        float(case.duration),
        float(case.settle),
        float(case.step),
        int(case.seed),
        case.coupling,
        [(k, _text(v)) for k, v in case.overrides.items()],
        record,
    )
    arrays = [np.frombuffer(c, dtype=np.float64) for c in columns]
    return Result(case, dict(figures), np.frombuffer(time, dtype=np.float64), dict(zip(names, arrays)))


def _records(t, signals, settle):
    """Checked records: time, the signals as float64 arrays, the step, the first row from settle."""
    t = np.asarray(t, dtype=np.float64)
    arrays = [np.ascontiguousarray(x, dtype=np.float64) for x in signals]
    if t.ndim != 1 or len(t) < 3 or any(x.shape != t.shape for x in arrays):
        raise ValueError("t and the signals: expected 1-D arrays of one length, at least 3")
    if not all(np.all(np.isfinite(x)) for x in [t] + arrays):
        raise ValueError("t and the signals: every value must be finite")
    dt = np.diff(t)
    step = float(dt.mean())
    if not (step > 0 and np.all(np.abs(dt - step) <= 1e-6 * step)):
        raise ValueError("t: expected uniform, increasing sampling")
    i0 = int(np.searchsorted(t, settle - 1e-9 * max(1.0, abs(settle))))
    if len(t) - i0 < 2:
        raise ValueError(f"settle {settle}: fewer than two samples after it")
    return t, arrays, step, i0


def criteria(t, a_floor, a_seat, r, settle: float = 2.0) -> Dict[str, float]:
    """TFE_z, s_tz [m], SEAT, VDV and the ISO 2631-1 figures of your own records: time [s],
    floor and seat accelerations [m/s2] and the suspension deflection [m], sampled uniformly;
    evaluated from ``settle`` seconds on."""
    t, arrays, step, i0 = _records(t, [a_floor, a_seat, r], settle)
    return dict(_native.criteria(*(x[i0:].tobytes() for x in arrays), step))


def transmissibility(source, a_floor=None, a_seat=None, settle: float = 2.0) -> Dict[str, np.ndarray]:
    """Fig. 8's seat transmissibility |H1| (seat over floor acceleration) with its coherence and
    random error per frequency bin: of a ``Case`` (run here) or of your own records
    ``transmissibility(t, a_floor, a_seat)``, from ``settle`` seconds on."""
    if isinstance(source, Case):
        if a_floor is not None or a_seat is not None:
            raise ValueError("transmissibility(case) takes no arrays")
        r = run(source)
        t, a_floor, a_seat, settle = r.time, r.signals["floor.a_s"], r.signals["seat.a_1"], source.settle
    else:
        t = source
        if a_floor is None or a_seat is None:
            raise ValueError("transmissibility(t, a_floor, a_seat): give all three arrays, or a Case")
    t, arrays, step, i0 = _records(t, [a_floor, a_seat], settle)
    f, h, coherence, error = (np.frombuffer(b, dtype=np.float64)
                              for b in _native.transmissibility(*(x[i0:].tobytes() for x in arrays), step))
    return {"f": f, "h": h, "coherence": coherence, "error": error}


def table1(duration: float = 362.0, threads: Optional[int] = None) -> List[Dict[str, Any]]:
    """The paper's Table 1 (18 runs), simulated, with the paper's figures beside."""
    threads = threads or os.cpu_count() or 1
    keys = ("kind", "input", "body_mass", "tfe_z", "s_tz", "paper_tfe_z", "paper_s_tz")
    return [dict(zip(keys, row)) for row in _native.table1(data_dir(), float(duration), int(threads))]


def _run_batch(cases: Sequence[Case]) -> List[Dict[str, float]]:
    return [run(c).criteria for c in cases]


# What Dask spends on a task, in the runner's steps: on a LocalCluster of 2 workers 1.7 ms of
# wall time a task (measured with empty tasks), about 3.4 ms of a worker, and a step of the
# runner costs about 1.7 us.
TASK_OVERHEAD_STEPS = 2000.0


def batches_of(cases: Sequence[Case], n_workers: int, batch_size: Optional[int] = None) -> List[List[int]]:
    """The indices of `cases` in each Dask task, taken in turn (so kinds and durations mix in
    every task). Without `batch_size`, k tasks a worker, k = sqrt(W / 2c) within 4-100, for a
    worker's W steps and c = TASK_OVERHEAD_STEPS a task: the overhead k c and the idle end
    W / 2k (the last task's half, as the workers take the tasks as they finish) are then equal
    and their sum is smallest."""
    n = len(cases)
    if batch_size is None:
        steps = sum(c.duration / c.step for c in cases) / n_workers
        per_worker = min(100.0, max(4.0, math.sqrt(steps / (2.0 * TASK_OVERHEAD_STEPS))))
        tasks = min(n, max(1, round(per_worker * n_workers)))
    else:
        if isinstance(batch_size, bool) or not isinstance(batch_size, int) or batch_size < 1:
            raise ValueError(f"batch_size: expected an integer >= 1, not {batch_size!r}")
        tasks = math.ceil(n / batch_size)
    return [list(range(j, n, tasks)) for j in range(tasks)]


def _progress(done: int, total: int) -> None:
    import sys

    end = "\n" if done == total else ""
    print(f"\rsweep: {done}/{total} cases", end=end, file=sys.stderr, flush=True)


def sweep(cases: Sequence[Case], client: Any = None, batch_size: Optional[int] = None, progress: bool = False):
    """Runs every case and returns a pandas DataFrame: the case's fields and its figures.

    With no ``client`` the cases run on local threads (one per core; the runs release the
    GIL). With a ``distributed.Client`` (a LocalCluster, a scheduler address, dask-jobqueue)
    they are mapped over its workers in batches (``batches_of``), so that the per-task overhead
    stays small against the runs; a worker lost in the middle costs only its tasks, which Dask
    reruns. ``progress`` shows the cases done on standard error (Dask's progress bar on a
    cluster).
    """
    import pandas as pd

    cases = list(cases)
    if not cases:
        raise ValueError("cases: an empty list")
    for i, c in enumerate(cases):
        if not isinstance(c, Case):
            raise TypeError(f"cases[{i}]: expected a Case, not {type(c).__name__}")
    results: List[Any] = [None] * len(cases)
    if client is None:
        workers = os.cpu_count() or 1
        with ThreadPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(lambda c: run(c).criteria, c): i for i, c in enumerate(cases)}
            for done, f in enumerate(as_completed(futures), 1):
                results[futures[f]] = f.result()
                if progress:
                    _progress(done, len(cases))
    else:
        if getattr(client, "status", "running") in ("closed", "closing"):
            raise ValueError("client: the distributed.Client is closed")
        try:
            n_workers = max(1, len(client.scheduler_info()["workers"]))
        except Exception as e:  # a closed or unreachable scheduler
            raise ValueError(f"client: no scheduler to talk to ({e})") from e
        indices = batches_of(cases, n_workers, batch_size)
        batches = [[cases[i] for i in batch] for batch in indices]
        futures = client.map(_run_batch, batches, pure=False, retries=2)
        if progress:
            from distributed import progress as show

            show(futures)
        for batch, got in zip(indices, client.gather(futures)):
            for i, r in zip(batch, got):
                results[i] = r
    rows = []
    for c, r in zip(cases, results):
        row = c.as_dict()
        row.update(r)
        rows.append(row)
    return pd.DataFrame(rows)


# After the definitions above, which the study builds on.
from .pareto import DEFAULT_FREE, ParetoResult, pareto  # noqa: E402

__all__ += ["pareto", "ParetoResult", "DEFAULT_FREE"]
