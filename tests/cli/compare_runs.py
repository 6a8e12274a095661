#!/usr/bin/python3
"""Checks that two vesicle run folders hold the same results, bitwise.

Usage: compare_runs.py DIR_A DIR_B

diagnostics.csv must agree in every column except the wall times (*_s); fields.pvd and every
fields_*.vtu must be byte-identical, and both folders must list the same snapshots. Exits
non-zero with the first difference.
"""
import os
import sys


def diagnostics_without_times(folder):
    with open(os.path.join(folder, "diagnostics.csv")) as f:
        lines = f.read().splitlines()
    header = lines[0].split(",")
    keep = [i for i, name in enumerate(header) if not name.endswith("_s")]
    return [[line.split(",")[i] for i in keep] for line in lines], [header[i] for i in keep]


def main():
    a, b = sys.argv[1:3]
    rows_a, names = diagnostics_without_times(a)
    rows_b, _ = diagnostics_without_times(b)
    if len(rows_a) != len(rows_b):
        sys.exit(f"diagnostics.csv: {len(rows_a)} lines in {a}, {len(rows_b)} in {b}")
    for n, (ra, rb) in enumerate(zip(rows_a, rows_b)):
        for name, x, y in zip(names, ra, rb):
            if x != y:
                sys.exit(f"diagnostics.csv line {n + 1}, {name}: {x} in {a} but {y} in {b}")
    snapshots_a = sorted(f for f in os.listdir(a) if f.endswith(".vtu"))
    snapshots_b = sorted(f for f in os.listdir(b) if f.endswith(".vtu"))
    if snapshots_a != snapshots_b or not snapshots_a:
        sys.exit(f"snapshots differ: {snapshots_a} vs {snapshots_b}")
    for name in ["fields.pvd"] + snapshots_a:
        with open(os.path.join(a, name), "rb") as fa, open(os.path.join(b, name), "rb") as fb:
            if fa.read() != fb.read():
                sys.exit(f"{name} differs between {a} and {b}")
    print(f"identical: {len(rows_a) - 1} steps, {len(snapshots_a)} snapshots")


main()
