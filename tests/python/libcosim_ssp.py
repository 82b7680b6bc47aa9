"""Run a seat system with libcosim's own SSP loader (the DNV/OSP C++ master, through
libcosimpy), as a user of it would (used by the Rust tests).

usage: libcosim_ssp.py SSP OUTPUT_CSV STOP_TIME STEP [COMPONENT.NAME=VALUE ...]

libcosim applies the components' inline parameter bindings of SystemStructure.ssd (which
`cargo xtask fmu` writes from the system's parameter set); NAME=VALUE arguments override them.
Writes time, floor.a_s, seat.a_1, seat.r, seat.seatKind after every step.
"""
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

NS = 1_000_000_000  # libcosim counts time in nanoseconds


def main():
    ssp, output_csv, stop, step = sys.argv[1:5]
    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(float(step) * NS))
    ex = CosimExecution.from_ssp_file(ssp, step_size=step_ns)
    slaves = {}

    def variable(path):
        comp, name = path.split(".", 1)
        if comp not in slaves:
            index = ex.slave_index_from_instance_name(comp)
            assert index >= 0, f"no component {comp}"
            slaves[comp] = (index, {v.name.decode(): (v.reference, CosimVariableType(v.type))
                                    for v in ex.slave_variables(index)})
        index, table = slaves[comp]
        reference, kind = table[name]
        return index, reference, kind

    for item in sys.argv[5:]:
        path, value = item.split("=", 1)
        index, reference, kind = variable(path)
        if kind == CosimVariableType.INTEGER:
            assert ex.integer_initial_value(index, reference, int(value)), item
        else:
            assert ex.real_initial_value(index, reference, float(value)), item
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    columns = ["floor.a_s", "seat.a_1", "seat.r", "seat.seatKind"]
    probes = [variable(c) for c in columns]
    n = int(round(float(stop) / float(step)))
    with open(output_csv, "w") as f:
        f.write("time," + ",".join(columns) + "\n")
        for _ in range(n):
            assert ex.step(), "libcosim step failed"
            t = ex.status().current_time / NS
            values = [observer.last_real_values(i, [r])[0] for i, r, _ in probes]
            f.write(",".join(repr(float(x)) for x in [t] + values) + "\n")


if __name__ == "__main__":
    main()
