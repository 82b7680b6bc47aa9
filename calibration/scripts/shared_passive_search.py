#!/usr/bin/env python3
"""The passive seat, both operators at once, with the fourth round's model forms (Stribeck
friction, load-scaled damper): calibration/README.md, "A change of model form".

Nelder-Mead on the unit cube over c_d, c_d_rebound, F_c, l_s0, F_st, n_cd (v_eps, r_free, v_st
fixed, FIXED below); cost: `--objective targets` over the six passive rows plus, per mass,
W ((1.40 - peak) / 0.05)^2 below 1.40 (and above 1.60), the peak as in per_operator_search.py.
The two masses run in parallel. Needs `cargo xtask fmu` and numpy. Each evaluation is one line
of LOG.

`--fixed NAME=VALUE,...` replaces fixed values (e.g. v_eps=0.004,r_free=0.046). `--floor X`
moves the peak's penalty from below 1.40 to below X (1.36: the peak just inside its target).

usage: shared_passive_search.py [--fixed NAME=VALUE,...] [--floor X] LOG W EVALUATIONS C_D
                                C_D_REBOUND F_C L_S0 F_ST N_CD
"""

import os
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import per_operator_search as P  # noqa: E402

PAPER = P.PAPER["passive"]
FIXED = {"v_eps": 0.008, "r_free": 0.043, "v_st": 0.018}
# name, lower, upper, logarithmic
PARAMS = [("c_d", 800, 6000, True), ("c_d_rebound", 800, 6000, True), ("F_c", 1, 60, True),
          ("l_s0", 0.06, 0.15, False), ("F_st", 5, 150, True), ("n_cd", 0.0, 1.5, False)]


def mass_part(mass, sets, weight, floor=1.40):
    c, parts = 0.0, []
    for em in (3, 5, 6):
        t, s = P.row("passive", em, mass, sets)
        pt, ps = PAPER[(em, mass)]
        c += P.row_cost(t, s, pt, ps)
        parts.append(f"EM{em} {(t / pt - 1) * 100:+5.1f}% {s - ps:+5.1f}")
    p, _ = P.peak(mass, sets, tempfile.mktemp(suffix=".csv"))
    return c + P.peak_cost(weight, p, floor), f"{mass}: pk {p:.3f} " + " ".join(parts)


def parse_fixed(text, fixed):
    """`--fixed NAME=VALUE,...`: a copy of FIXED with those values; only its own names."""
    out = dict(fixed)
    for item in text.split(","):
        name, value = item.split("=")
        if name not in fixed:
            raise ValueError(f"--fixed: {name} is not one of {', '.join(fixed)}")
        out[name] = float(value)
    return out


def main():
    args, floor = sys.argv[1:], 1.40
    while args[0] in ("--fixed", "--floor"):
        if args[0] == "--fixed":
            FIXED.update(parse_fixed(args[1], FIXED))
        else:
            floor = float(args[1])
        args = args[2:]
    log, weight, evaluations = open(args[0], "a"), float(args[1]), int(args[2])
    start = [float(a) for a in args[3:]]
    pool = ThreadPoolExecutor(2)

    def cost(u):
        v = P.decode(PARAMS, u)
        d = dict(FIXED)
        d.update({n: x for (n, *_), x in zip(PARAMS, v)})
        sets = [a for k, x in d.items() for a in ("--set", f"seat.{k}={x}")]
        r = list(pool.map(lambda m: mass_part(m, sets, weight, floor), (55, 98)))
        c = sum(x for x, _ in r)
        print(f"{c:9.2f} | " + " | ".join(t for _, t in r) + " | "
              + " ".join(f"{x:.4g}" for x in v), file=log, flush=True)
        return c

    P.nelder_mead(cost, P.encode(PARAMS, start), evaluations)


if __name__ == "__main__":
    main()
