#!/usr/bin/env python3
"""Passive seat, one operator mass at a time: can any parameter set give the Fig. 8 peak together
with that mass's three Table 1 rows? (calibration/README.md, "Per-operator parameter sets").

Every parameter may take another value for each mass, so the search covers every law that makes
damping, friction or stiffness depend on the load. Nelder-Mead over c_d, c_d_rebound, F_c, v_eps,
l_s0, r_free (bounds as in `seatsim calibrate`), cost as `--objective targets` for the three rows
plus W ((1.40 - peak) / 0.05)^2 below 1.40 (and above 1.60). The peak is max |H1| in 0.5-2.5 Hz,
0.2 Hz bins (5 s Hann segments, half overlap) of `seatsim run` (EM5, 360 s after 2 s), as
`seatsim transmissibility` computes it. Needs `cargo xtask fmu` and numpy; about 2 s per
evaluation. Each evaluation is one line of LOG.

usage: per_operator_search.py MASS EVALUATIONS W LOG [c_d c_d_rebound F_c v_eps l_s0 r_free]
"""
import re
import subprocess
import sys
import tempfile

import numpy as np

SEATSIM = "target/release/seatsim"
PAPER = {(3, 55): (0.891, 83), (3, 98): (0.783, 102), (5, 55): (0.547, 48),
         (5, 98): (0.472, 54), (6, 55): (0.576, 8), (6, 98): (0.432, 10)}
PARAMS = [("c_d", 300, 5000, True), ("c_d_rebound", 300, 5000, True), ("F_c", 1, 200, True),
          ("v_eps", 0.001, 0.05, True), ("l_s0", 0.06, 0.3, False), ("r_free", 0.015, 0.05, False)]
KEPT = [2547.5, 2547.5, 39.4, 0.005, 0.1235, 0.04]


def seatsim(*args):
    return subprocess.run([SEATSIM, *args, "--threads", "1"], capture_output=True, text=True,
                          check=True).stdout


def row(em, mass, sets):
    out = seatsim("iso7096", "--kind", "passive", "--class", str(em), "--mass", str(mass), *sets)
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


def decode(u):
    u = np.clip(u, 0, 1)
    return [lo * (hi / lo) ** x if log else lo + x * (hi - lo)
            for x, (_, lo, hi, log) in zip(u, PARAMS)]


def encode(v):
    return np.array([np.log(x / lo) / np.log(hi / lo) if log else (x - lo) / (hi - lo)
                     for x, (_, lo, hi, log) in zip(v, PARAMS)])


def main():
    mass, evaluations, weight, log = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    start = [float(a) for a in sys.argv[5:]] or KEPT
    csv = tempfile.mktemp(suffix=".csv")
    out = open(log, "a")

    def cost(u):
        v = decode(u)
        sets = [a for (name, *_), x in zip(PARAMS, v) for a in ("--set", f"seat.{name}={x}")]
        c, parts = 0.0, []
        for em in (3, 5, 6):
            t, s = row(em, mass, sets)
            pt, ps = PAPER[(em, mass)]
            e_t, e_s = (t / pt - 1) / 0.1, (s - ps) / max(0.15 * ps, 5)
            c += e_t ** 2 + 0.5 * e_s ** 2 + 200 * (max(0, abs(e_t) - 0.9) ** 2 + max(0, abs(e_s) - 0.9) ** 2)
            parts.append(f"EM{em} {t:.3f} ({(t / pt - 1) * 100:+.1f} %) {s:.1f} mm ({s - ps:+.1f})")
        p, fp = peak(mass, sets, csv)
        c += weight * ((max(0, 1.40 - p) / 0.05) ** 2 + (max(0, p - 1.60) / 0.05) ** 2)
        print(f"{c:9.3f} peak {p:.3f} at {fp:.1f} Hz | " + " | ".join(parts) + " | "
              + " ".join(f"{x:.4g}" for x in v), file=out, flush=True)
        return c

    # Nelder-Mead on the unit cube.
    d = len(PARAMS)
    simplex = [encode(start)]
    simplex += [simplex[0] + 0.12 * np.eye(d)[i] * (1 if simplex[0][i] < 0.8 else -1) for i in range(d)]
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


if __name__ == "__main__":
    main()
