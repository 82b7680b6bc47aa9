"""Run a seat system with fmpy's own SSP master, as a user of fmpy would (used by the Rust tests).

usage: fmpy_ssp.py SSP OUTPUT_CSV STOP_TIME STEP [--no-parameter-set | COMPONENT.NAME=VALUE ...]

Applies the system's parameter set (resources/parameters.ssv inside the SSP, the file its
SystemStructure.ssd binds) with fmpy's reader, overridden by the NAME=VALUE arguments, and
writes time, floor.a_s, seat.a_1, seat.r, seat.seatKind. fmpy's `simulate_ssp` records each
row after the step from `time`, so the written time is time + step. --no-parameter-set calls
`simulate_ssp` without the set, as a user who forgets it does.
"""
import sys

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, read_ssv


def main():
    ssp, output_csv, stop, step = sys.argv[1:5]
    parameters = read_ssv(ssp, resource="resources/parameters.ssv")
    if sys.argv[5:] == ["--no-parameter-set"]:
        parameters = None
    for item in ([] if parameters is None else sys.argv[5:]):
        name, value = item.split("=", 1)
        parameters.parameters = [p for p in parameters.parameters if p.name != name]
        p = Parameter(name=name)
        p.type, p.value = ("Integer", value) if value.lstrip("-").isdigit() else ("Real", value)
        parameters.parameters.append(p)
    step = float(step)
    result = simulate_ssp(ssp, stop_time=float(stop), step_size=step, parameter_set=parameters)
    columns = ["floor.a_s", "seat.a_1", "seat.r", "seat.seatKind"]
    with open(output_csv, "w") as f:
        f.write("time," + ",".join(columns) + "\n")
        for row in result:
            values = [row["time"] + step] + [row[c] for c in columns]
            f.write(",".join(repr(float(x)) for x in values) + "\n")


if __name__ == "__main__":
    main()
