"""Wire SeatExcitation, SeatPlant and a controller in fmpy: a plain co-simulation loop.

    python3 examples/fmpy_seat.py --fmu-dir target/fmu --kind semi-active --class 5 --mass 55 --stop 180

Each step copies the floor's outputs at t (and their time derivatives, which SeatExcitation
provides and SeatPlant can interpolate) into the seat, the seat's measurements into the
controller and the controller's signals into the seat, then steps every FMU from t to t + h:
the same Jacobi scheme as the Rust master's System (and the ssp/*.ssd wiring). Prints TFE_z
and s_tz from --settle on (2 s, as seatsim) and which parameter set it used; --out writes CSV
from t = 0. By default the calibrated seat of the kind: the parameter set of
<fmu-dir>/<kind>.ssp (resources/parameters.ssv); --ssp names another system, --fmu-defaults
runs the FMUs' own defaults (the calibrated passive plant, the specification's controllers). The floor class, seed,
seat kind and body mass come from the command line.

--fmi 3 runs the FMI 3.0 FMUs (<fmu-dir>3, as `cargo xtask fmu` writes them) through fmpy's FMI 3.0
API. FMI 3.0 has no input derivatives, so its inputs are held over each step; --held holds them
in FMI 2.0 too, and the two runs are then the same to the bit.
"""
import argparse
import os
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave


class Fmu3:
    """fmpy's FMU3Slave behind the FMI 2.0 calls this loop makes: Float64 for Real, Int32 for
    Integer, the experiment's times given on entering initialization mode."""

    def __init__(self, slave):
        self.slave = slave

    def instantiate(self):
        self.slave.instantiate()

    def setupExperiment(self, startTime, stopTime):
        self.times = (startTime, stopTime)

    def enterInitializationMode(self):
        self.slave.enterInitializationMode(startTime=self.times[0], stopTime=self.times[1])

    def exitInitializationMode(self):
        self.slave.exitInitializationMode()

    def getReal(self, vrs):
        return self.slave.getFloat64(vrs)

    def setReal(self, vrs, values):
        self.slave.setFloat64(vrs, values)

    def setInteger(self, vrs, values):
        self.slave.setInt32(vrs, values)

    def doStep(self, currentCommunicationPoint, communicationStepSize):
        event, terminate, early, last = self.slave.doStep(currentCommunicationPoint,
                                                          communicationStepSize)
        assert not (event or terminate or early) and last == currentCommunicationPoint + communicationStepSize

    def terminate(self):
        self.slave.terminate()

    def freeInstance(self):
        self.slave.freeInstance()


def load(path, name):
    md = read_model_description(path)
    args = dict(guid=md.guid, unzipDirectory=extract(path),
                modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu = Fmu3(FMU3Slave(**args)) if md.fmiVersion.startswith("3") else FMU2Slave(**args)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def ssp_bindings(path):
    """(component, parameter, value) of the parameter set an SSP file of this project binds
    (resources/parameters.ssv, names component.variable)."""
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("resources/parameters.ssv"))
    for p in root.iter("{%s}Parameter" % ns["ssv"]):
        comp, name = p.get("name").split(".", 1)
        for kind, cast in (("Real", float), ("Integer", int)):
            v = p.find("ssv:" + kind, ns)
            if v is not None:
                yield comp, name, cast(v.get("value"))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--kind", default="passive", choices=["passive", "semi-active", "active"])
    p.add_argument("--ssp", help="apply the parameter bindings of this .ssp (default: <fmu-dir>/<kind>.ssp)")
    p.add_argument("--fmu-defaults", action="store_true",
                   help="no parameter set: the FMUs' own defaults (the calibrated passive plant, the specification's controllers)")
    p.add_argument("--settle", type=float, default=2.0,
                   help="start of the evaluated period [s] (seatsim's default)")
    p.add_argument("--set", action="append", default=[], metavar="FMU.NAME=VALUE",
                   help="a Real parameter, e.g. control.K_a2=-800 (repeatable)")
    p.add_argument("--class", dest="cls", type=int, default=5, help="EM1..EM9 as 1..9")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--mass", type=float, default=75.0, help="operator body mass [kg]")
    p.add_argument("--stop", type=float, default=60.0)
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--out", help="CSV file for time, a_s, a_1, r")
    p.add_argument("--fmi", type=int, default=2, choices=[2, 3],
                   help="the FMI version of the FMUs: 3 takes them from <fmu-dir>3")
    p.add_argument("--held", action="store_true",
                   help="hold the inputs over each step (no input derivatives), as FMI 3.0 does")
    a = p.parse_args()
    if a.fmu_defaults and a.ssp:
        p.error("--ssp and --fmu-defaults exclude each other")
    ssp = None if a.fmu_defaults else (a.ssp or os.path.join(a.fmu_dir, a.kind + ".ssp"))

    fmu_dir = os.path.normpath(a.fmu_dir) + ("3" if a.fmi == 3 else "")
    floor, fv = load(os.path.join(fmu_dir, "SeatExcitation.fmu"), "floor")
    seat, sv = load(os.path.join(fmu_dir, "SeatPlant.fmu"), "seat")
    fmus = {"floor": (floor, fv), "seat": (seat, sv)}
    measured, signals = [], []
    if a.kind != "passive":
        name = "SemiActiveController" if a.kind == "semi-active" else "ActiveController"
        fmus["control"] = load(os.path.join(fmu_dir, name + ".fmu"), "control")
        measured = ["r", "r_dot", "v_1", "a_1", "seatKind"] + (["p_as"] if a.kind == "active" else [])
        signals = ["u_mr"] if a.kind == "semi-active" else ["u_I", "u_E"]
    for fmu, _ in fmus.values():
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=a.stop)
        fmu.enterInitializationMode()
    floor.setInteger([fv["spectralClass"], fv["seed"]], [a.cls, a.seed])
    seat.setInteger([sv["suspension"]], [{"passive": 1, "semi-active": 2, "active": 3}[a.kind]])
    seat.setReal([sv["bodyMass"]], [a.mass])
    if ssp:
        for comp, name, value in ssp_bindings(ssp):
            if comp in fmus and name not in ("spectralClass", "seed", "suspension", "bodyMass"):
                fmu, vr = fmus[comp]
                (fmu.setInteger if isinstance(value, int) else fmu.setReal)([vr[name]], [value])
    for item in a.set:
        target, value = item.split("=")
        comp, var = target.split(".")
        fmu, vr = fmus[comp]
        fmu.setReal([vr[var]], [float(value)])
    outs, ins = [fv["q_s"], fv["v_s"]], [sv["q_s"], sv["v_s"]]

    def exchange(derivatives):
        seat.setReal(ins, floor.getReal(outs))
        if derivatives:
            seat.setRealInputDerivatives(ins, [1, 1], floor.getRealOutputDerivatives(outs, [1, 1]))
        if measured:
            control, cv = fmus["control"]
            control.setReal([cv[m] for m in measured], seat.getReal([sv[m] for m in measured]))
            seat.setReal([sv[s] for s in signals], control.getReal([cv[s] for s in signals]))

    exchange(derivatives=False)
    for fmu, _ in fmus.values():
        fmu.exitInitializationMode()

    n = int(round(a.stop / a.step))
    rows = np.zeros((n + 1, 4))
    probe = lambda t: [t, floor.getReal([fv["a_s"]])[0], *seat.getReal([sv["a_1"], sv["r"]])]
    rows[0] = probe(0.0)
    for k in range(n):
        t = k * a.step
        h = (k + 1) * a.step - t
        exchange(derivatives=not (a.held or a.fmi == 3))
        for fmu, _ in fmus.values():
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows[k + 1] = probe(t + h)
    for fmu, _ in fmus.values():
        fmu.terminate()
        fmu.freeInstance()

    rms = lambda x: float(np.sqrt(np.mean(x ** 2)))
    kept = rows[rows[:, 0] >= a.settle - 1e-9]
    print("parameters: " + (f"{ssp} (resources/parameters.ssv)" if ssp
                            else "the FMUs' defaults (the calibrated passive plant, the specification's controllers)"))
    print(f"TFE_z {rms(kept[:, 2]) / rms(kept[:, 1]):.4f}  s_tz {1e3 * np.ptp(kept[:, 3]):.1f} mm"
          f"  (from t = {a.settle:g} s)")
    if a.out:
        with open(a.out, "w") as f:
            f.write("time,a_s,a_1,r\n")
            for r in rows:
                f.write(",".join(repr(float(x)) for x in r) + "\n")


if __name__ == "__main__":
    main()
