#!/usr/bin/env python3
"""NREL's 5 MW turbine file against the turbine's published rated point: the
plant reads it (with ROSCO's C_q table), and each law, built in and through
the DISCON library, brings the turbine from below rated to 12.1 rpm
(1173.7 rpm at the generator) and 5 MW in steady 15 m/s wind and holds it
there, at a pitch near the 9.82 deg OpenFAST and ROSCO give at this wind
(shared reference, openfast.md).

usage: nrel_5mw_rated_test.py WINDPITCH WORK_DIR LIBRARY CONFIG_DIR
"""

import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "common"))
from script_test import fresh_directory, verdict  # noqa: E402

RATED_ROTOR_RPM = 12.1        # NREL/TP-500-38060, Table 1-1
RATED_GENERATOR_RPM = 1173.7
RATED_POWER_W = 5.0e6
OPENFAST_PITCH_DEG = 9.82     # OpenFAST v4.1.2 with ROSCO, 15 m/s steady wind
SPEED_TOLERANCE = 0.005       # relative, of the mean over the last 60 s
POWER_TOLERANCE = 0.01
PITCH_TOLERANCE_DEG = 1.0     # a rigid rotor without precone, tilt or blade bending against ElastoDyn's


def main():
    windpitch, work, library, config = sys.argv[1:5]
    fresh_directory(work)
    failures = []
    # From below rated: 1.20 rad/s (11.5 rpm) and 6 deg.
    scenario = os.path.join(work, "from_below_rated.yaml")
    with open(scenario, "w") as f:
        f.write(f"inherits: {config}/scenarios/nrel_5mw_steady_15ms.yaml\n"
                "initial_condition: {rotor_speed_rad_s: 1.20, generator_speed_rad_s: 116.4, pitch_deg: 6.0,\n"
                "                    generator_torque_nm: 43093.55}\n")
    runs = {
        "pi": ["--law", "pi"],
        "gspi": ["--law", "gspi"],
        "mnacc": ["--law", "mnacc", "--law-config", "controller/nrel_5mw/mnacc.yaml"],
        "mnacc_discon": ["--discon", library, "--discon-infile", f"{config}/discon/nrel_5mw_mnacc.yaml"],
        "gspi_rosco_tuning": ["--law", "gspi", "--law-config", "controller/nrel_5mw/gspi.yaml"],
        "gspi_rosco_tuning_discon": ["--discon", library, "--discon-infile", f"{config}/discon/nrel_5mw_gspi.yaml"],
    }
    for name, law in runs.items():
        out = os.path.join(work, name)
        r = subprocess.run([windpitch, "sim", "--scenario", scenario, "--out", out, *law], capture_output=True,
                           text=True)
        if r.returncode != 0:
            failures.append(f"{name}: sim failed ({r.returncode}): {r.stderr[-400:]}")
            continue
        with open(os.path.join(out, "timeseries.csv")) as f:
            rows = [row for row in csv.DictReader(f) if float(row["time_s"]) >= 60.0]
        mean = lambda key: sum(float(row[key]) for row in rows) / len(rows)  # noqa: E731
        rotor_rpm = mean("rotor_speed_rad_s") * 60 / (2 * math.pi)
        generator_rpm = mean("generator_speed_rad_s") * 60 / (2 * math.pi)
        power = mean("power_w")
        pitch = math.degrees(mean("pitch0_rad"))
        worst_rpm = max(abs(float(row["rotor_speed_rad_s"]) * 60 / (2 * math.pi) - RATED_ROTOR_RPM) for row in rows)
        print(f"{name}: {rotor_rpm:.4f} rpm (worst {worst_rpm:.4f} off), generator {generator_rpm:.2f} rpm, "
              f"{power / 1e6:.4f} MW, pitch {pitch:.2f} deg")
        if abs(rotor_rpm / RATED_ROTOR_RPM - 1) > SPEED_TOLERANCE or worst_rpm > 2 * SPEED_TOLERANCE * RATED_ROTOR_RPM:
            failures.append(f"{name}: rotor at {rotor_rpm:.4f} rpm (worst {worst_rpm:.4f} off), not {RATED_ROTOR_RPM}")
        if abs(generator_rpm / RATED_GENERATOR_RPM - 1) > SPEED_TOLERANCE:
            failures.append(f"{name}: generator at {generator_rpm:.2f} rpm, not {RATED_GENERATOR_RPM}")
        if abs(power / RATED_POWER_W - 1) > POWER_TOLERANCE:
            failures.append(f"{name}: {power / 1e6:.4f} MW, not 5 MW")
        if abs(pitch - OPENFAST_PITCH_DEG) > PITCH_TOLERANCE_DEG:
            failures.append(f"{name}: pitch {pitch:.2f} deg, OpenFAST's {OPENFAST_PITCH_DEG} deg at this wind")
    return verdict(failures)


if __name__ == "__main__":
    sys.exit(main())
