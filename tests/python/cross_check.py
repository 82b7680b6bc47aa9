"""Validate an FMI Cross-Check tree with fmpy's own validator, then reproduce every _ref.csv
with fmpy's simulate_fmu from the _in.csv and _ref.opt (used by the Rust tests).

usage: cross_check.py TREE
prints: "validated N FMUs and R results, P problems", each problem, then per model "MODEL: ok, largest
deviation X of the range" or "MODEL: PROBLEM".
"""
import os
import sys

import numpy as np
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo
from fmpy.util import read_ref_opt_file


def main():
    tree = sys.argv[1]
    fmus, results, problems = validate_repo(tree)
    print(f"validated {fmus} FMUs and {results} results, {len(problems)} problems")
    for p in problems:
        print("problem:", p)
    for root, _, files in sorted(os.walk(os.path.join(tree, "fmus"))):
        model = os.path.basename(root)
        if model + ".fmu" not in files:
            continue
        opt = read_ref_opt_file(os.path.join(root, model + "_ref.opt"))
        reference = read_csv(os.path.join(root, model + "_ref.csv"))
        inputs = os.path.join(root, model + "_in.csv")
        signals = read_csv(inputs) if os.path.isfile(inputs) else None
        result = simulate_fmu(
            os.path.join(root, model + ".fmu"),
            start_time=opt["StartTime"],
            stop_time=opt["StopTime"],
            output_interval=opt["StepSize"],
            input=signals,
            output=list(reference.dtype.names[1:]),
            validate=True,
        )
        problem = validate_result(result, reference, opt["StartTime"], opt["StopTime"])
        worst = 0.0
        for name in reference.dtype.names[1:]:
            y_ref = reference[name]
            y = np.interp(reference["time"], result["time"], result[name])
            span = max(np.ptp(y_ref), 1e-300)
            worst = max(worst, float(np.max(np.abs(y - y_ref)) / span))
        print(f"{model}: {'ok' if problem is None else problem}, largest deviation {worst:.3g} of the range")


if __name__ == "__main__":
    main()
