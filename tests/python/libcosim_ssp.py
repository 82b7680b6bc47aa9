"""Run a seat system in libcosim (the DNV/OSP C++ master, through libcosimpy), as a user of it
would (used by the Rust tests): with libcosim's own SSP loader, or wired by its API.

usage: libcosim_ssp.py SSP OUTPUT_CSV STOP_TIME STEP [COMPONENT.NAME=VALUE ...]
       libcosim_ssp.py --fmus FLOOR_FMU SEAT_FMU OUTPUT_CSV STOP_TIME STEP [COMPONENT.NAME=VALUE ...]

libcosim applies the components' inline parameter bindings of SystemStructure.ssd (which
`cargo xtask fmu` writes from the system's parameter set); NAME=VALUE arguments override them.
With --fmus, the floor (SeatExcitation.fmu) drives a seat FMU (e.g. SemiActiveSeat.fmu): two
slaves, `floor` and `seat`, and two connections, as a user without an SSP file wires them.
Writes time, floor.a_s, seat.a_1, seat.r, seat.seatKind after every step.
"""
import sys

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

NS = 1_000_000_000  # libcosim counts time in nanoseconds


def main():
    args = sys.argv[1:]
    fmus = args[0] == "--fmus"
    if fmus:
        floor_fmu, seat_fmu = args[1:3]
        args = args[3:]
    else:
        ssp = args.pop(0)
    output_csv, stop, step = args[:3]
    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(float(step) * NS))
    # Kept alive for the execution's lifetime.
    local_slaves = []
    if fmus:
        ex = CosimExecution.from_step_size(step_size=step_ns)
        for name, path in [("floor", floor_fmu), ("seat", seat_fmu)]:
            slave = CosimLocalSlave(fmu_path=path, instance_name=name)
            local_slaves.append(slave)
            assert ex.add_local_slave(local_slave=slave) >= 0, f"cannot add {path}"
    else:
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

    if fmus:
        for signal in ["q_s", "v_s"]:
            out, inp = variable(f"floor.{signal}"), variable(f"seat.{signal}")
            # The C API returns 0 on success.
            assert ex.connect_real_variables(out[0], out[1], inp[0], inp[1]) == 0, signal
    for item in args[3:]:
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
