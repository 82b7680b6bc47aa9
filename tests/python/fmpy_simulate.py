"""Simulate an FMU with fmpy, inputs from a CSV, outputs to a CSV (used by the Rust tests).

usage: fmpy_simulate.py FMU INPUT_CSV OUTPUT_CSV STOP_TIME STEP OUTPUT[,OUTPUT...] [NAME=VALUE ...]
"""
import sys

import numpy as np
from fmpy import simulate_fmu


def main():
    fmu, input_csv, output_csv, stop, step, outputs = sys.argv[1:7]
    start_values = {}
    for item in sys.argv[7:]:
        name, value = item.split("=", 1)
        start_values[name] = float(value) if "." in value or "e" in value else int(value)
    signals = None
    if input_csv != "-":
        signals = np.genfromtxt(input_csv, delimiter=",", names=True)
    result = simulate_fmu(
        fmu,
        stop_time=float(stop),
        output_interval=float(step),
        input=signals,
        output=outputs.split(","),
        start_values=start_values,
        validate=True,
    )
    names = result.dtype.names
    with open(output_csv, "w") as f:
        f.write(",".join(names) + "\n")
        for row in result:
            f.write(",".join(repr(float(row[n])) for n in names) + "\n")


if __name__ == "__main__":
    main()
