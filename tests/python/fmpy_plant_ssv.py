"""SeatPlant.fmu alone in fmpy's simulate_fmu with a calibrated seat shipped inside it
(resources/<kind>.ssv), driven by a floor CSV (time,q_s,v_s[,a_s]) from `seatsim excitation`.
KIND "defaults" passes no start values: the FMU's own defaults.

usage: fmpy_plant_ssv.py SEATPLANT_FMU KIND FLOOR_CSV STOP OUTPUT_CSV
"""
import sys
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
from fmpy import simulate_fmu


def main():
    fmu, kind, floor_csv, stop, output_csv = sys.argv[1:6]
    # The README's one-liner: the calibrated seat of a kind as start values.
    if kind == "defaults":
        start = {}
    else:
        ssv = ET.fromstring(zipfile.ZipFile(fmu).read(f"resources/{kind}.ssv"))
        start = {p.get("name"): (int if p[0].tag.endswith("Integer") else float)(p[0].get("value"))
                 for p in ssv.iter("{http://ssp-standard.org/SSP1/SystemStructureParameterValues}Parameter")}
    floor = np.genfromtxt(floor_csv, delimiter=",", names=True)
    result = simulate_fmu(fmu, stop_time=float(stop), output_interval=1e-3,
                          input=floor[["time", "q_s", "v_s"]], output=["a_1", "r"],
                          start_values=start)
    with open(output_csv, "w") as f:
        f.write("time,a_1,r\n")
        for row in result:
            f.write(",".join(repr(float(row[n])) for n in ("time", "a_1", "r")) + "\n")
    print(f"{len(start)} start values from resources/{kind}.ssv" if start else "the FMU's defaults")


if __name__ == "__main__":
    main()
