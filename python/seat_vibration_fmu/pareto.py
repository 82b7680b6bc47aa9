"""The trade-off between the paper's two opposing criteria, TFE_z (comfort) and s_tz (stroke): the
Pareto front of a seat's free parameters, by pymoo's NSGA-II, evaluated through ``sweep`` (so on
local threads or a Dask cluster)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from . import KINDS, Case, sweep

#: The free parameters a study of each kind varies when none are given: the controller gains
#: of the controllable seats, the damper and friction of the passive one (the calibration's
#: bounds, calibration/<kind>.json).
DEFAULT_FREE: Dict[str, Dict[str, Tuple[float, float]]] = {
    "passive": {"seat.c_d": (300.0, 5000.0), "seat.F_c": (0.0, 200.0)},
    "semi-active": {"control.K_a1": (-5000.0, 0.0), "control.K_a2": (-4000.0, 0.0)},
    "active": {"control.K_a1": (-20000.0, -2000.0), "control.K_a2": (-20000.0, 0.0)},
}

OBJECTIVES = ("tfe_z", "s_tz", "seat", "vdv_seat", "a_wk_seat", "a8", "vdv8", "mtvv")


@dataclasses.dataclass
class ParetoResult:
    """The non-dominated set (``front``: one row per point, its parameters and objectives, by
    the first objective) and where the calibrated set lies against it."""

    kind: str
    free: Dict[str, Tuple[float, float]]
    objectives: Tuple[str, ...]
    aggregate: str
    front: Any  # pandas.DataFrame
    calibrated: Dict[str, float]
    #: Front points that dominate the calibrated set, and the most that one of them improves
    #: every objective at once (relative; 0 where none dominates).
    dominated_by: int
    improvement: float
    evaluations: int


class _Evaluator:
    def __init__(self, names, cases, objectives, aggregate, client):
        self.names, self.cases = names, cases
        self.objectives, self.aggregate, self.client = objectives, aggregate, client
        self.evaluations = 0

    def __call__(self, X: np.ndarray) -> np.ndarray:
        X = np.atleast_2d(X)
        runs = []
        for x in X:
            values = {n: float(v) for n, v in zip(self.names, x)}
            runs += [dataclasses.replace(c, overrides={**c.overrides, **values}) for c in self.cases]
        df = sweep(runs, client=self.client)
        self.evaluations += len(X)
        F = df[list(self.objectives)].to_numpy(dtype=float).reshape(len(X), len(self.cases), -1)
        return F.mean(axis=1) if self.aggregate == "mean" else F.max(axis=1)


def _dominates(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.all(a <= b) and np.any(a < b))


def pareto(
    kind: str,
    free: Optional[Mapping[str, Tuple[float, float]]] = None,
    cases: Optional[Sequence[Case]] = None,
    objectives: Sequence[str] = ("tfe_z", "s_tz"),
    aggregate: str = "mean",
    population: int = 24,
    generations: int = 12,
    seed: int = 1,
    client: Any = None,
) -> ParetoResult:
    """NSGA-II (pymoo) over ``free`` (``{"control.K_a2": (low, high), ...}``; default
    ``DEFAULT_FREE[kind]``), each point evaluated on ``cases`` (default: EM5, 55 and 98 kg, 62 s)
    and aggregated over them (``mean`` or ``worst``), minimizing ``objectives``."""
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize
    import pandas as pd

    if kind not in KINDS:
        raise ValueError(f"kind {kind!r}: expected one of {', '.join(KINDS)}")
    free = dict(DEFAULT_FREE[kind] if free is None else free)
    if not free:
        raise ValueError("free: no parameter to vary")
    for name, bounds in free.items():
        if not isinstance(name, str) or "." not in name:
            raise ValueError(f"free: {name!r} is not component.variable")
        try:
            low, high = (float(b) for b in bounds)
        except (TypeError, ValueError):
            raise ValueError(f"free[{name!r}]: expected (low, high), not {bounds!r}") from None
        if not (math.isfinite(low) and math.isfinite(high)):
            raise ValueError(f"free[{name!r}]: the bounds {bounds!r} must be finite")
        if not low < high:
            raise ValueError(f"free[{name!r}]: low {low} is not below high {high}")
        free[name] = (low, high)
    objectives = tuple(objectives)
    if len(objectives) < 2 or any(o not in OBJECTIVES for o in objectives):
        raise ValueError(f"objectives {objectives!r}: expected two or more of {', '.join(OBJECTIVES)}")
    if aggregate not in ("mean", "worst"):
        raise ValueError(f"aggregate {aggregate!r}: expected 'mean' or 'worst'")
    for what, n in (("population", population), ("generations", generations)):
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise ValueError(f"{what} {n!r}: expected a positive integer")
    if cases is None:
        cases = [Case(kind=kind, spectral_class=5, body_mass=m, duration=62.0) for m in (55.0, 98.0)]
    cases = list(cases)
    if not cases:
        raise ValueError("cases: an empty list")
    for i, c in enumerate(cases):
        if not isinstance(c, Case) or c.kind != kind:
            raise ValueError(f"cases[{i}]: expected a Case of kind {kind!r}")

    names = list(free)
    lo = np.array([free[n][0] for n in names])
    hi = np.array([free[n][1] for n in names])
    evaluate = _Evaluator(names, cases, objectives, aggregate, client)
    # The calibrated set (the systems' own values), and a first point, which names a bad
    # variable or value before the search starts.
    try:
        calibrated_df = sweep(cases, client=client)
        evaluate(lo)
    except RuntimeError as e:
        raise ValueError(f"free: {e}") from e
    C = calibrated_df[list(objectives)].to_numpy(dtype=float)
    calibrated = C.mean(axis=0) if aggregate == "mean" else C.max(axis=0)

    class Study(Problem):
        def __init__(self):
            super().__init__(n_var=len(names), n_obj=len(objectives), xl=lo, xu=hi)

        def _evaluate(self, X, out, *args, **kwargs):
            out["F"] = evaluate(X)

    res = minimize(Study(), NSGA2(pop_size=population), ("n_gen", generations), seed=seed,
                   verbose=False)
    X, F = np.atleast_2d(res.X), np.atleast_2d(res.F)
    order = np.lexsort(F.T[::-1])
    X, F = X[order], F[order]
    front = pd.DataFrame({**{n: X[:, i] for i, n in enumerate(names)},
                          **{o: F[:, j] for j, o in enumerate(objectives)}})
    dominating = [f for f in F if _dominates(f, calibrated)]
    improvement = max((float(np.min(1.0 - f / calibrated)) for f in dominating), default=0.0)
    return ParetoResult(kind, free, objectives, aggregate, front,
                        dict(zip(objectives, map(float, calibrated))), len(dominating),
                        improvement, evaluate.evaluations)


def plot(result: ParetoResult, path: str, title: Optional[str] = None) -> None:
    """The front of the first two objectives as a PNG, the calibrated set marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    a, b = result.objectives[:2]
    scale = {o: (1e3 if o == "s_tz" else 1.0) for o in (a, b)}
    label = {o: (f"{o} [mm]" if o == "s_tz" else o) for o in (a, b)}
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=110)
    ax.plot(result.front[a] * scale[a], result.front[b] * scale[b], "o-", label="Pareto front (NSGA-II)")
    ax.plot(result.calibrated[a] * scale[a], result.calibrated[b] * scale[b], "r*", markersize=14,
            label="calibrated set")
    ax.set_xlabel(label[a])
    ax.set_ylabel(label[b])
    ax.set_title(title or f"{result.kind} seat: {', '.join(result.free)}")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
