#!/usr/bin/env python3
"""The semi-active seat, both operators, with rows set aside (calibration/README.md, seventh
round).

`--objective targets` pulls hardest on the row furthest out, so it spreads one hopeless row's
miss over the others. This search instead weighs the rows in ASIDE (e.g. EM5:98) by ASIDE_WEIGHT
only, so that it looks for the most rows within given that those stay out. Nelder-Mead over the
five parameters of `calibration/semi-active.json` (bounds as there), cost as `--objective
targets` per row. The six rows run two at a time. Needs `cargo xtask fmu` and numpy. Each
evaluation is one line of LOG: cost, the six rows (TFE_z % / s_tz mm against the paper's
simulation), the parameters.

usage: semi_active_search.py [--aside EM:MASS,...] LOG EVALUATIONS K_A1 K_A2 A0_MR F_C L_S0
"""

import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import per_operator_search as P  # noqa: E402

PAPER = {(3, 55): (0.787, 80), (3, 98): (0.659, 81), (5, 55): (0.498, 46),
         (5, 98): (0.406, 44), (6, 55): (0.505, 14), (6, 98): (0.399, 12)}
# name, lower, upper, logarithmic, the FMU variables it sets (as calibration/semi-active.json)
PARAMS = [("K_a1", 1, 5000, True, [("control.K_a1", -1)]),
          ("K_a2", 10, 4000, True, [("control.K_a2", -1)]),
          ("a0_mr", 50, 1500, True, [("seat.a0_mr", 1), ("control.a0_mr", 1)]),
          ("F_c", 1, 200, True, [("seat.F_c", 1)]),
          ("l_s0", 0.06, 0.3, False, [("seat.l_s0", 1)])]
ASIDE_WEIGHT = 0.02


def parse_aside(text):
    """`EM5:98,EM3:55` -> {(5, 98), (3, 55)}; only rows of Table 1."""
    rows = set()
    for item in filter(None, text.split(",")):
        em, mass = item.split(":")
        key = (int(em.removeprefix("EM")), int(mass))
        if key not in PAPER:
            raise ValueError(f"--aside: {item} is not a Table 1 row")
        rows.add(key)
    return rows


def total(results, aside):
    """The cost of six (row, TFE_z, s_tz) results, the rows in `aside` at ASIDE_WEIGHT."""
    return sum((ASIDE_WEIGHT if key in aside else 1) * P.row_cost(t, s, *PAPER[key])
               for key, t, s in results)


def sets_of(values):
    return [a for (_, _, _, _, targets), x in zip(PARAMS, values)
            for target, factor in targets for a in ("--set", f"{target}={factor * x}")]


def main():
    args, aside = sys.argv[1:], set()
    if args[0] == "--aside":
        aside, args = parse_aside(args[1]), args[2:]
    log, evaluations = open(args[0], "a"), int(args[1])
    # Magnitudes: the gains are negative in the FMUs (restoring), positive here.
    start = [abs(float(a)) for a in args[2:]]
    pool = ThreadPoolExecutor(2)

    def cost(u):
        v = P.decode(PARAMS, u)
        sets = sets_of(v)
        keys = sorted(PAPER)
        res = list(pool.map(lambda k: (k, *P.row("semi-active", k[0], k[1], sets)), keys))
        c = total(res, aside)
        cells = [f"EM{k[0]} {k[1]} {(t / PAPER[k][0] - 1) * 100:+5.1f}% {s - PAPER[k][1]:+5.1f}"
                 for k, t, s in res]
        print(f"{c:9.2f} | " + " | ".join(cells) + " | " + " ".join(f"{x:.4g}" for x in v),
              file=log, flush=True)
        return c

    P.nelder_mead(cost, P.encode(PARAMS, np.array(start)), evaluations)


if __name__ == "__main__":
    main()
