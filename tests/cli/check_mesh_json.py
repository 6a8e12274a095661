#!/usr/bin/python3
"""Checks the JSON quality report of `vesicle mesh ... --json`, saved to a file.

Usage:
  check_mesh_json.py FILE --triangles N --vertices N --p2-nodes N --euler N --genus N
                     [--area A] [--volume V] [--rtol R]

The file must hold exactly one JSON object with every report key; the counts must be equal,
area and volume (of the curved P2 surface) within relative tolerance R (default 1e-4) of the
given exact values, and 0 < min angle <= max angle < 180 degrees, min <= max edge length.
"""
import argparse
import json
import sys

KEYS = ["source", "triangles", "vertices", "edges", "p2_nodes", "min_angle_degrees",
        "max_angle_degrees", "min_edge_length", "max_edge_length", "area", "volume",
        "flat_area", "flat_volume", "euler_characteristic", "genus", "output"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file")
    for count in ["triangles", "vertices", "p2-nodes", "euler", "genus"]:
        parser.add_argument("--" + count, type=int, required=True)
    parser.add_argument("--area", type=float)
    parser.add_argument("--volume", type=float)
    parser.add_argument("--rtol", type=float, default=1e-4)
    args = parser.parse_args()

    with open(args.file) as stream:
        report = json.load(stream)  # raises on anything but one JSON document
    failures = []
    if not isinstance(report, dict):
        sys.exit(f"{args.file}: not a JSON object")
    failures += [f"missing key '{k}'" for k in KEYS if k not in report]
    if failures:
        sys.exit(f"{args.file}: " + "; ".join(failures))
    expected = {"triangles": args.triangles, "vertices": args.vertices,
                "p2_nodes": args.p2_nodes, "euler_characteristic": args.euler,
                "genus": args.genus}
    for key, value in expected.items():
        if report[key] != value:
            failures.append(f"{key} = {report[key]}, expected {value}")
    if report["edges"] != report["vertices"] + report["triangles"] - args.euler:
        failures.append("edges do not satisfy V - E + F = chi")
    if report["p2_nodes"] != report["vertices"] + report["edges"]:
        failures.append("p2_nodes != vertices + edges")
    for key, exact in [("area", args.area), ("volume", args.volume)]:
        if exact is not None and abs(report[key] - exact) > args.rtol * abs(exact):
            failures.append(f"{key} = {report[key]}, expected {exact} within {args.rtol}")
    if not 0 < report["min_angle_degrees"] <= report["max_angle_degrees"] < 180:
        failures.append("angles out of order or range")
    if not 0 < report["min_edge_length"] <= report["max_edge_length"]:
        failures.append("edge lengths out of order or range")
    for failure in failures:
        print("FAIL:", failure)
    if failures:
        return 1
    print(f"check_mesh_json.py: {args.file} ok: {report['source']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
