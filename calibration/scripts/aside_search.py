#!/usr/bin/env python3
"""A controlled seat, both operators, with rows set aside (calibration/README.md, seventh
round).

`--objective targets` pulls hardest on the row furthest out, so it spreads one hopeless row's
miss over the others. This search instead weighs the rows in ASIDE (e.g. EM5:98) by ASIDE_WEIGHT
only, so that it looks for the most rows within given that those stay out. Nelder-Mead over the
seventh round's parameters of `calibration/<kind>.json` (bounds as there; the gains as
magnitudes; the active seat without the damper of its own that the eighth round added, which
`seatsim calibrate --aside` searches together with the Fig. 8 statements), cost as
`--objective targets` per row. The six rows run two at a time. Needs `cargo xtask fmu` and numpy.
Each evaluation is one line of LOG: cost, the six rows (TFE_z % / s_tz mm against the paper's
simulation), the parameters.

usage: aside_search.py [--kind semi-active|active] [--aside EM:MASS,...] LOG EVALUATIONS START...
  semi-active (default): K_A1 K_A2 A0_MR F_C L_S0
  active: K_A1 K_A2 A_MAX T_V F_C F_ST V_ST
"""

import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import per_operator_search as P  # noqa: E402

# name, lower, upper, logarithmic, the FMU variables it sets (as calibration/<kind>.json; zero
# lower bounds there are small positive ones here, for the logarithmic scale)
PARAMS = {"semi-active": [("K_a1", 1, 5000, True, [("control.K_a1", -1)]),
                          ("K_a2", 10, 4000, True, [("control.K_a2", -1)]),
                          ("a0_mr", 50, 1500, True, [("seat.a0_mr", 1), ("control.a0_mr", 1)]),
                          ("F_c", 1, 200, True, [("seat.F_c", 1)]),
                          ("l_s0", 0.06, 0.3, False, [("seat.l_s0", 1)])],
          "active": [("K_a1", 2000, 20000, True, [("control.K_a1", -1)]),
                     ("K_a2", 10, 20000, True, [("control.K_a2", -1)]),
                     ("A_max", 2e-6, 4e-5, True, P.VALVE),
                     ("t_v", 0.002, 0.08, True, P.LAG),
                     ("F_c", 0.5, 200, True, [("seat.F_c", 1)]),
                     ("F_st", 0.5, 200, True, [("seat.F_st", 1)]),
                     ("v_st", 0.002, 0.1, True, [("seat.v_st", 1)])]}
ASIDE_WEIGHT = 0.02  # as `seatsim calibrate --aside` (calibrate::ASIDE_WEIGHT)


def parse_aside(text):
    """`EM5:98,EM3:55` -> {(5, 98), (3, 55)}; only rows of Table 1."""
    rows = set()
    for item in filter(None, text.split(",")):
        em, mass = item.split(":")
        key = (int(em.removeprefix("EM")), int(mass))
        if key not in P.PAPER["active"]:
            raise ValueError(f"--aside: {item} is not a Table 1 row")
        rows.add(key)
    return rows


def total(kind, results, aside):
    """The cost of six (row, TFE_z, s_tz) results, the rows in `aside` at ASIDE_WEIGHT."""
    return sum((ASIDE_WEIGHT if key in aside else 1) * P.row_cost(t, s, *P.PAPER[kind][key])
               for key, t, s in results)


def main():
    args, aside, kind = sys.argv[1:], set(), "semi-active"
    while args[0] in ("--aside", "--kind"):
        if args[0] == "--aside":
            aside = parse_aside(args[1])
        else:
            kind = args[1]
        args = args[2:]
    params, paper = PARAMS[kind], P.PAPER[kind]
    log, evaluations = open(args[0], "a"), int(args[1])
    # Magnitudes: the gains are negative in the FMUs (restoring), positive here.
    start = [abs(float(a)) for a in args[2:]]
    pool = ThreadPoolExecutor(2)

    def cost(u):
        v = P.decode(params, u)
        sets = P.set_args(params, v)
        res = list(pool.map(lambda k: (k, *P.row(kind, k[0], k[1], sets)), sorted(paper)))
        c = total(kind, res, aside)
        cells = [f"EM{k[0]} {k[1]} {(t / paper[k][0] - 1) * 100:+5.1f}% {s - paper[k][1]:+5.1f}"
                 for k, t, s in res]
        print(f"{c:9.2f} | " + " | ".join(cells) + " | " + " ".join(f"{x:.4g}" for x in v),
              file=log, flush=True)
        return c

    P.nelder_mead(cost, P.encode(params, np.array(start)), evaluations)


if __name__ == "__main__":
    main()
