#!/usr/bin/env python3
"""One seat kind, one operator mass at a time: can any parameter set give that mass's three Table 1
rows (and, for the passive seat, the Fig. 8 peak) together? (calibration/README.md, "Per-operator
parameter sets").

Every parameter may take another value for each mass, so the search covers every law that makes
them depend on the load. Nelder-Mead over the kind's parameters of `seatsim calibrate` (passive:
c_d, c_d_rebound, F_c, v_eps, l_s0, r_free; active: K_a1, K_a2, A_max, t_v, bounds as there or
wider), cost as `--objective targets` for the three rows plus, for the passive seat,
W ((1.40 - peak) / 0.05)^2 below 1.40 (and above 1.60). The peak is max |H1| in 0.5-2.5 Hz,
0.2 Hz bins (5 s Hann segments, half overlap) of `seatsim run` (EM5, 360 s after 2 s), as
`seatsim transmissibility` computes it. Needs `cargo xtask fmu` and numpy; about 2 s per
evaluation. Each evaluation is one line of LOG.

`--stribeck` adds the passive friction's Stribeck term (F_st, v_st) to the passive parameters.
`--starts K SEED SPREAD` runs K searches of EVALUATIONS each, one after the other, each from the
START values times a random factor in [1 / SPREAD, SPREAD] per parameter (log-uniform, seeded),
so that one local minimum does not decide.

usage: per_operator_search.py [--kind active] [--stribeck] [--starts K SEED SPREAD]
                              MASS EVALUATIONS W LOG [START VALUES...]
"""
import re
import subprocess
import sys
import tempfile

import numpy as np

SEATSIM = "target/release/seatsim"
PAPER = {
    "passive": {(3, 55): (0.891, 83), (3, 98): (0.783, 102), (5, 55): (0.547, 48),
                (5, 98): (0.472, 54), (6, 55): (0.576, 8), (6, 98): (0.432, 10)},
    "semi-active": {(3, 55): (0.787, 80), (3, 98): (0.659, 81), (5, 55): (0.498, 46),
                    (5, 98): (0.406, 44), (6, 55): (0.505, 14), (6, 98): (0.399, 12)},
    "active": {(3, 55): (0.444, 77), (3, 98): (0.465, 80), (5, 55): (0.332, 40),
               (5, 98): (0.381, 47), (6, 55): (0.384, 12), (6, 98): (0.322, 15)},
}
# What the active seat's valve size and time constant set.
VALVE = [("seat.A_max", 1), ("control.A_max", 1), ("seat.k_I", 0.1), ("seat.k_E", 0.1),
         ("control.k_I", 0.1), ("control.k_E", 0.1)]
LAG = [("seat.t_I", 1), ("seat.t_E", 1), ("control.t_I", 1), ("control.t_E", 1)]
# name, lower, upper, logarithmic, what it sets (path, factor)
PARAMS = {
    "passive": [("c_d", 300, 5000, True, [("seat.c_d", 1)]),
                ("c_d_rebound", 300, 5000, True, [("seat.c_d_rebound", 1)]),
                ("F_c", 1, 200, True, [("seat.F_c", 1)]),
                ("v_eps", 0.001, 0.05, True, [("seat.v_eps", 1)]),
                ("l_s0", 0.06, 0.3, False, [("seat.l_s0", 1)]),
                ("r_free", 0.015, 0.05, False, [("seat.r_free", 1)])],
    # K_a1 and A_max twice as far as `seatsim calibrate` goes (its search ended at both bounds).
    "active": [("K_a1", 1000, 40000, True, [("control.K_a1", -1)]),
               ("K_a2", 100, 20000, True, [("control.K_a2", -1)]),
               ("A_max", 2e-6, 8e-5, True, VALVE),
               ("t_v", 0.002, 0.08, True, LAG)],
}
STRIBECK = [("F_st", 1, 200, True, [("seat.F_st", 1)]),
            ("v_st", 0.002, 0.1, True, [("seat.v_st", 1)])]
KEPT = {"passive": [2547.5, 2547.5, 39.4, 0.005, 0.1235, 0.04],
        "active": [19982.6, 2600.7, 3.9917e-5, 0.02484]}


def seatsim(*args):
    return subprocess.run([SEATSIM, *args, "--threads", "1"], capture_output=True, text=True,
                          check=True).stdout


def row(kind, em, mass, sets):
    out = seatsim("iso7096", "--kind", kind, "--class", str(em), "--mass", str(mass), *sets)
    return (float(re.search(r"TFE_z\s+([\d.]+)", out).group(1)),
            float(re.search(r"s_tz\s+([\d.]+)", out).group(1)))


def peak(mass, sets, csv):
    seatsim("run", "--kind", "passive", "--class", "5", "--mass", str(mass), "--out", csv, *sets)
    d = np.loadtxt(csv, delimiter=",", skiprows=1)
    x, y = d[d[:, 0] >= 2, 1], d[d[:, 0] >= 2, 2]
    n, w = 5000, np.hanning(5000)
    sxx = sxy = 0
    for i in range(0, len(x) - n + 1, n // 2):
        fx, fy = np.fft.rfft(w * x[i:i + n]), np.fft.rfft(w * y[i:i + n])
        sxx, sxy = sxx + abs(fx) ** 2, sxy + np.conj(fx) * fy
    f, h = np.fft.rfftfreq(n, 1e-3), abs(sxy) / sxx
    band = (f >= 0.5) & (f <= 2.5)
    j = np.argmax(h[band])
    return h[band][j], f[band][j]


def row_cost(t, s, pt, ps):
    """`--objective targets` for one row: TFE_z t and s_tz s [mm] against the paper's pt, ps."""
    e_t, e_s = (t / pt - 1) / 0.1, (s - ps) / max(0.15 * ps, 5)
    return e_t ** 2 + 0.5 * e_s ** 2 + 200 * (max(0, abs(e_t) - 0.9) ** 2 + max(0, abs(e_s) - 0.9) ** 2)


def peak_cost(weight, p, floor=1.40):
    """The Fig. 8 peak's penalty: below `floor` (1.40: 0.05 inside the target) or above 1.60."""
    return weight * ((max(0, floor - p) / 0.05) ** 2 + (max(0, p - 1.60) / 0.05) ** 2)


def set_args(params, values):
    """`--set PATH=VALUE` arguments: each of `params` sets its paths to its value times a factor."""
    return [a for (*_, targets), x in zip(params, values) for path, factor in targets
            for a in ("--set", f"{path}={x * factor}")]


def decode(params, u):
    """Parameter values from a point of the unit cube (log or linear in each bound)."""
    u = np.clip(u, 0, 1)
    return [lo * (hi / lo) ** x if log else lo + x * (hi - lo)
            for x, (_, lo, hi, log, *_) in zip(u, params)]


def encode(params, v):
    return np.array([np.log(x / lo) / np.log(hi / lo) if log else (x - lo) / (hi - lo)
                     for x, (_, lo, hi, log, *_) in zip(v, params)])


def nelder_mead(cost, u0, evaluations):
    """Nelder-Mead on the unit cube from u0, about `evaluations` calls of cost."""
    d = len(u0)
    simplex = [u0]
    simplex += [u0 + 0.12 * np.eye(d)[i] * (1 if u0[i] < 0.8 else -1) for i in range(d)]
    values = [cost(s) for s in simplex]
    k = d + 1
    while k < evaluations:
        order = np.argsort(values)
        simplex, values = [simplex[i] for i in order], [values[i] for i in order]
        c = np.mean(simplex[:-1], axis=0)
        xr = c + (c - simplex[-1]); fr = cost(xr); k += 1
        if fr < values[0]:
            xe = c + 2 * (c - simplex[-1]); fe = cost(xe); k += 1
            simplex[-1], values[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < values[-2]:
            simplex[-1], values[-1] = xr, fr
        else:
            xc = c + 0.5 * (simplex[-1] - c) if fr >= values[-1] else c + 0.5 * (xr - c)
            fc = cost(xc); k += 1
            if fc < min(fr, values[-1]):
                simplex[-1], values[-1] = xc, fc
            else:
                simplex = [simplex[0]] + [simplex[0] + 0.5 * (s - simplex[0]) for s in simplex[1:]]
                values = [values[0]] + [cost(s) for s in simplex[1:]]
                k += d


def random_starts(start, k, seed, spread):
    """K starts: each of START's values times a log-uniform factor in [1 / SPREAD, SPREAD]."""
    rng = np.random.default_rng(seed)
    return [np.array(start) * np.exp(rng.uniform(-np.log(spread), np.log(spread), len(start)))
            for _ in range(k)]


def main():
    args = sys.argv[1:]
    kind = "passive"
    if args[0] == "--kind":
        kind, args = args[1], args[2:]
    params = PARAMS[kind]
    if args[0] == "--stribeck":
        params, args = params + STRIBECK, args[1:]
    starts = None
    if args[0] == "--starts":
        starts, args = (int(args[1]), int(args[2]), float(args[3])), args[4:]
    mass, evaluations, weight, log = int(args[0]), int(args[1]), float(args[2]), args[3]
    start = [float(a) for a in args[4:]] or KEPT[kind] + [20.0, 0.02][:len(params) - len(KEPT[kind])]
    csv = tempfile.mktemp(suffix=".csv")
    out = open(log, "a")

    def cost(u):
        v = decode(params, u)
        sets = set_args(params, v)
        c, parts = 0.0, []
        for em in (3, 5, 6):
            t, s = row(kind, em, mass, sets)
            pt, ps = PAPER[kind][(em, mass)]
            c += row_cost(t, s, pt, ps)
            parts.append(f"EM{em} {t:.3f} ({(t / pt - 1) * 100:+.1f} %) {s:.1f} mm ({s - ps:+.1f})")
        head = f"{c:9.3f}"
        if kind == "passive":
            p, fp = peak(mass, sets, csv)
            c += peak_cost(weight, p)
            head = f"{c:9.3f} peak {p:.3f} at {fp:.1f} Hz"
        print(head + " | " + " | ".join(parts) + " | " + " ".join(f"{x:.4g}" for x in v),
              file=out, flush=True)
        return c

    if starts is None:
        nelder_mead(cost, encode(params, start), evaluations)
        return
    for i, s in enumerate(random_starts(start, *starts)):
        u = np.clip(encode(params, s), 0, 1)
        print(f"# start {i + 1} of {starts[0]}: " + " ".join(f"{x:.4g}" for x in decode(params, u)),
              file=out, flush=True)
        nelder_mead(cost, u, evaluations)


if __name__ == "__main__":
    main()
