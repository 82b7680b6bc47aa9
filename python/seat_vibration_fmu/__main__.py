"""``python -m seat_vibration_fmu pareto ...``: the Pareto front of a seat as CSV and PNG."""

import argparse
import sys

import seat_vibration_fmu as svf
from seat_vibration_fmu.pareto import plot


def bounds(text):
    name, _, rng = text.partition("=")
    low, _, high = rng.partition(":")
    try:
        return name, (float(low), float(high))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: expected component.variable=LOW:HIGH") from None


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m seat_vibration_fmu")
    sub = p.add_subparsers(dest="command", required=True)
    q = sub.add_parser("pareto", help="the TFE_z / s_tz Pareto front of a seat's free parameters")
    q.add_argument("--kind", required=True, choices=svf.KINDS)
    q.add_argument("--free", type=bounds, action="append",
                   help="component.variable=LOW:HIGH, repeatable (default: the kind's gains, or the "
                        "passive seat's damper and friction)")
    q.add_argument("--class", dest="classes", type=int, action="append", help="EM class (default 5)")
    q.add_argument("--mass", type=float, action="append", help="body mass [kg] (default 55 and 98)")
    q.add_argument("--duration", type=float, default=62.0)
    q.add_argument("--objectives", default="tfe_z,s_tz")
    q.add_argument("--aggregate", default="mean", choices=["mean", "worst"])
    q.add_argument("--population", type=int, default=24)
    q.add_argument("--generations", type=int, default=12)
    q.add_argument("--seed", type=int, default=1)
    q.add_argument("--scheduler", help="a Dask scheduler address (default: local threads)")
    q.add_argument("--csv", required=True, help="the front as CSV")
    q.add_argument("--png", help="the front as a PNG, the calibrated set marked")
    t = sub.add_parser("tuning", help="docs/tuning.md: the fronts of the controller gains, EM5 and "
                                       "EM3, 55 and 98 kg, with their plots")
    t.add_argument("--out", required=True, help="the Markdown file (docs/tuning.md)")
    t.add_argument("--png-dir", required=True, help="where the plots go (docs/tuning)")
    t.add_argument("--population", type=int, default=24)
    t.add_argument("--generations", type=int, default=12)
    a = p.parse_args(argv)
    if a.command == "tuning":
        return tuning(a.out, a.png_dir, a.population, a.generations)
    cases = [svf.Case(kind=a.kind, spectral_class=c, body_mass=m, duration=a.duration)
             for c in (a.classes or [5]) for m in (a.mass or [55.0, 98.0])]
    client = None
    if a.scheduler:
        from distributed import Client

        client = Client(a.scheduler)
    r = svf.pareto(a.kind, free=dict(a.free) if a.free else None, cases=cases,
                   objectives=a.objectives.split(","), aggregate=a.aggregate,
                   population=a.population, generations=a.generations, seed=a.seed, client=client)
    r.front.to_csv(a.csv, index=False)
    if a.png:
        plot(r, a.png)
    print(f"{a.kind}: {len(r.front)} points on the front after {r.evaluations} evaluations; the "
          f"calibrated set {r.calibrated} is dominated by {r.dominated_by} of them "
          f"(at most {100 * r.improvement:.1f} % better in every objective)")
    return 0


#: The studies of docs/tuning.md: each controllable kind on each class and operator.
TUNING = [(k, c, m) for k in ("semi-active", "active") for c in (5, 3) for m in (55.0, 98.0)]
TUNING_DURATION = 62.0


def tuning_front(kind, spectral_class, mass, population=24, generations=12):
    """One study of docs/tuning.md (also re-run by the tests)."""
    case = svf.Case(kind=kind, spectral_class=spectral_class, body_mass=mass, duration=TUNING_DURATION)
    return svf.pareto(kind, cases=[case], population=population, generations=generations, seed=1)


def front_table(r):
    """A front as the Markdown table docs/tuning.md prints."""
    lines = ["| K_a1 [N/m] | K_a2 [N s/m] | TFE_z | s_tz [mm] |", "|---|---|---|---|"]
    for _, row in r.front.iterrows():
        lines.append(f"| {row['control.K_a1']:.0f} | {row['control.K_a2']:.0f} | "
                     f"{row['tfe_z']:.4f} | {1e3 * row['s_tz']:.2f} |")
    return "\n".join(lines)


def tuning(out, png_dir, population, generations):
    import os

    os.makedirs(png_dir, exist_ok=True)
    parts = [
        "# The controller gains: the TFE_z / s_tz Pareto fronts\n",
        "The paper names TFE_z (comfort) and s_tz (stroke) \"mutually opposing vibro-isolation criteria\"; its "
        "reference [8] optimises them multi-criterially. Each front here is the non-dominated set of the "
        "controller gains (K_a1, K_a2) of one seat on one class and operator, found by pymoo's NSGA-II "
        f"(population {population}, {generations} generations, seed 1) over the calibration's bounds, the "
        f"other parameters at the calibrated set, {TUNING_DURATION - 2:.0f} s evaluated after 2 s (seed 1, "
        "1 ms). The star in each plot is the calibrated set (`calibration/<kind>.json`), which was fitted "
        "to the paper's Table 1, not to the front: how far it lies from the front is the comfort or "
        "stroke a user gives up for the paper's figures.\n",
        "Made by `python -m seat_vibration_fmu tuning --out docs/tuning.md --png-dir docs/tuning` (the "
        "Python package, `cargo xtask wheel`); a test re-runs the semi-active EM5 55 kg front and compares "
        "it with its table here.\n",
    ]
    for kind, c, m in TUNING:
        r = tuning_front(kind, c, m, population, generations)
        name = f"{kind}-em{c}-{m:.0f}kg.png"
        plot(r, os.path.join(png_dir, name), f"{kind} seat, EM{c}, {m:.0f} kg")
        cal = r.calibrated
        verdict = (f"dominated by {r.dominated_by} front point(s); the best of them improves both criteria by at least "
                   f"{100 * r.improvement:.1f} %" if r.dominated_by else "not dominated by any front point")
        parts.append(f"## {kind}, EM{c}, {m:.0f} kg\n")
        parts.append(f"![front]({os.path.basename(png_dir)}/{name})\n")
        parts.append(f"The calibrated set: TFE_z {cal['tfe_z']:.4f}, s_tz {1e3 * cal['s_tz']:.2f} mm, "
                     f"{verdict} ({r.evaluations} evaluations).\n")
        parts.append(front_table(r) + "\n")
        print(f"{kind} EM{c} {m:.0f} kg: {len(r.front)} points", flush=True)
    with open(out, "w") as f:
        f.write("\n".join(parts))
    return 0


if __name__ == "__main__":
    sys.exit(main())
