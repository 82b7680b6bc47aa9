"""Every FMI 3.0 FMU in fmpy: `validate_fmu` finds no problem, and `simulate_fmu` on its start
values gives its FMI 2.0 twin's result to the bit (the same model code behind both APIs).

usage: python fmpy_fmi3.py FMU2_DIR FMU3_DIR STOP ID...
"""
import os
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu


def main():
    two, three, stop = sys.argv[1], sys.argv[2], float(sys.argv[3])
    for model in sys.argv[4:]:
        f2, f3 = os.path.join(two, model + ".fmu"), os.path.join(three, model + ".fmu")
        problems = validate_fmu(f3)
        assert not problems, f"{model}: {problems}"
        md = read_model_description(f3)
        assert md.fmiVersion == "3.0" and md.coSimulation is not None, model
        # Held inputs at their start values, every output recorded, 1 ms.
        r3 = simulate_fmu(f3, stop_time=stop, output_interval=1e-3)
        r2 = simulate_fmu(f2, stop_time=stop, output_interval=1e-3)
        assert r2.dtype.names == r3.dtype.names, (model, r2.dtype.names, r3.dtype.names)
        assert len(r3) == int(round(stop / 1e-3)) + 1, (model, len(r3))
        for name in r2.dtype.names:
            assert np.array_equal(r2[name], r3[name]), (model, name)
        outputs = len(r3.dtype.names) - 1
        print(f"{model}: valid, {outputs} outputs x {len(r3)} samples equal to FMI 2.0's")


if __name__ == "__main__":
    main()
