#!/usr/bin/python3
"""Checks the output folder of `vesicle convergence`: convergence.csv has the columns
level,h,tau,e_X,e_u,e_phi,e_A,e_div,e_E with one row per compared level (coarsest first, finite
positive errors), convergence_orders.csv one row fewer, and convergence.png is a PNG image.

    check_convergence_output.py DIR LEVEL [LEVEL ...]
"""
import csv
import math
import os
import sys

COLUMNS = ["level", "h", "tau", "e_X", "e_u", "e_phi", "e_A", "e_div", "e_E"]


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(1)


def main():
    folder, levels = sys.argv[1], [int(level) for level in sys.argv[2:]]
    with open(os.path.join(folder, "convergence.csv"), encoding="utf-8") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != COLUMNS:
            fail(f"convergence.csv columns {reader.fieldnames}, expected {COLUMNS}")
        rows = list(reader)
    if [int(r["level"]) for r in rows] != levels:
        fail(f"convergence.csv levels {[r['level'] for r in rows]}, expected {levels}")
    for r in rows:
        for name in COLUMNS[1:]:
            value = float(r[name])
            if not (math.isfinite(value) and value > 0):
                fail(f"convergence.csv level {r['level']}: {name} = {value}")
    with open(os.path.join(folder, "convergence_orders.csv"), encoding="utf-8") as f:
        orders = list(csv.DictReader(f))
    if len(orders) != len(levels) - 1:
        fail(f"convergence_orders.csv has {len(orders)} rows for {len(levels)} levels")
    with open(os.path.join(folder, "convergence.png"), "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            fail("convergence.png is not a PNG file")


if __name__ == "__main__":
    main()
