#!/usr/bin/python3
"""A small parameter scan.

Description: one run per Reynolds number, each in memory (no output folder), collecting from
each its energies and its area and volume drift into a table: what `vesicle sweep` does over
processes, done in one script where the results stay numpy values. `--small` runs level 1 for
4 steps per value; the scan's table is also written to scan.csv in --output.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/03_parameter_scan.py
"""
import argparse
import csv
import os

import vesicle


def run(output, small):
    base = dict(level=1, max_steps=4, pre_relax_steps=5) if small else dict(level=3, t_end=0.1)
    rows = []
    for Re in (3.0, 1.0, 0.1):
        sim = vesicle.Simulation(Re=Re, **base)
        start = sim.diagnostics
        reason = sim.run()
        d = sim.diagnostics
        rows.append({"Re": Re, "stop_reason": reason, "t": sim.time, "E_K": d["E_K"],
                     "E_total": d["E_total"], "area_drift": d["area"] / start["area"] - 1,
                     "volume_drift": d["volume"] / start["volume"] - 1})
    os.makedirs(output, exist_ok=True)
    with open(os.path.join(output, "scan.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print("| " + " | ".join(rows[0]) + " |")
    for r in rows:
        print("| " + " | ".join(f"{v:.6g}" if isinstance(v, float) else str(v)
                                for v in r.values()) + " |")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="vesicle-scan")
    parser.add_argument("--small", action="store_true", help="level 1, 4 steps per run")
    args = parser.parse_args()
    run(args.output, args.small)
