"""Wire SeatExcitation to SeatPlant in fmpy: a plain co-simulation loop.

    python3 examples/fmpy_passive_seat.py --fmu-dir target/fmu --class 5 --mass 55 --stop 60

Each step copies the floor's outputs at t (and their time derivatives, which SeatExcitation
provides and SeatPlant can interpolate) into the seat, then steps both FMUs from t to t + h:
the same Jacobi scheme as the Rust master's System. Prints TFE_z and s_tz; --out writes CSV.
"""
import argparse
import os

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def load(path, name):
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu-dir", default="target/fmu")
    p.add_argument("--class", dest="cls", type=int, default=5, help="EM1..EM9 as 1..9")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--mass", type=float, default=75.0, help="operator body mass [kg]")
    p.add_argument("--stop", type=float, default=60.0)
    p.add_argument("--step", type=float, default=1e-3)
    p.add_argument("--out", help="CSV file for time, a_s, a_1, r")
    a = p.parse_args()

    floor, fv = load(os.path.join(a.fmu_dir, "SeatExcitation.fmu"), "floor")
    seat, sv = load(os.path.join(a.fmu_dir, "SeatPlant.fmu"), "seat")
    for fmu in (floor, seat):
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=a.stop)
        fmu.enterInitializationMode()
    floor.setInteger([fv["spectralClass"], fv["seed"]], [a.cls, a.seed])
    seat.setReal([sv["bodyMass"]], [a.mass])
    outs, ins = [fv["q_s"], fv["v_s"]], [sv["q_s"], sv["v_s"]]
    seat.setReal(ins, floor.getReal(outs))
    floor.exitInitializationMode()
    seat.exitInitializationMode()

    n = int(round(a.stop / a.step))
    rows = np.zeros((n + 1, 4))
    probe = lambda t: [t, floor.getReal([fv["a_s"]])[0], *seat.getReal([sv["a_1"], sv["r"]])]
    rows[0] = probe(0.0)
    for k in range(n):
        t = k * a.step
        h = (k + 1) * a.step - t
        seat.setReal(ins, floor.getReal(outs))
        seat.setRealInputDerivatives(ins, [1, 1], floor.getRealOutputDerivatives(outs, [1, 1]))
        floor.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        seat.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows[k + 1] = probe(t + h)
    for fmu in (floor, seat):
        fmu.terminate()
        fmu.freeInstance()

    rms = lambda x: float(np.sqrt(np.mean(x ** 2)))
    print(f"TFE_z {rms(rows[:, 2]) / rms(rows[:, 1]):.4f}  s_tz {1e3 * np.ptp(rows[:, 3]):.1f} mm")
    if a.out:
        with open(a.out, "w") as f:
            f.write("time,a_s,a_1,r\n")
            for r in rows:
                f.write(",".join(repr(float(x)) for x in r) + "\n")


if __name__ == "__main__":
    main()
