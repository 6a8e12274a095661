#!/usr/bin/env python3
"""Checks the output of `vesicle bench --level L --steps N --json --csv FILE`: the required keys,
positive times, the flow system size, the baseline's factorization count and the CSV rows."""
import argparse
import csv
import json
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("json_file")
    parser.add_argument("csv_file")
    parser.add_argument("--level", type=int, required=True)
    parser.add_argument("--steps", type=int, required=True)
    parser.add_argument("--unknowns-flow", type=int, required=True)
    args = parser.parse_args()
    with open(args.json_file) as f:
        j = json.load(f)
    errors = []

    def check(condition, message):
        if not condition:
            errors.append(message)

    for key in ("level", "unknowns_flow", "median_step_s", "baseline_median_step_s", "speedup",
                "default", "baseline", "diagnostics_max_rel_diff"):
        check(key in j, f"missing key {key}")
    if errors:
        sys.exit("\n".join(errors))
    check(j["level"] == args.level, f"level {j['level']} != {args.level}")
    check(j["unknowns_flow"] == args.unknowns_flow,
          f"unknowns_flow {j['unknowns_flow']} != {args.unknowns_flow}")
    check(j["median_step_s"] > 0 and j["baseline_median_step_s"] > 0, "step times not positive")
    for variant in ("default", "baseline"):
        v = j[variant]
        for phase in ("geometry_s", "ch_assembly_s", "ch_solve_s", "flow_assembly_s",
                      "flow_solve_s", "diagnostics_s", "output_s", "step_s"):
            check(v[phase] > 0, f"{variant}.{phase} = {v[phase]} is not positive")
        check(v["flow_iterations_median"] >= 1, f"{variant}: no flow iterations")
        check(v["peak_rss_mib"] > 0, f"{variant}: peak memory not positive")
    check(j["baseline"]["linear_solver"] == "mumps", "baseline is not mumps")
    # The baseline factorizes both systems afresh every step.
    check(j["baseline"]["flow_factorizations"] == args.steps, "baseline flow factorizations")
    check(j["baseline"]["ch_factorizations"] == args.steps, "baseline CH factorizations")
    check(j["default"]["flow_factorizations"] <= args.steps, "default flow factorizations")
    for name, value in j["diagnostics_max_rel_diff"].items():
        check(0 <= value < 1e-3, f"diagnostics differ: {name} {value}")
    with open(args.csv_file) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == 2, f"{len(rows)} CSV rows, expected 2")
    check([r["variant"] for r in rows] == ["default", "baseline"], "CSV variants")
    check(all(float(r["step_s"]) > 0 for r in rows), "CSV step_s not positive")
    if errors:
        sys.exit("\n".join(errors))


if __name__ == "__main__":
    main()
