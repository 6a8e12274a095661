"""Checks the tables of `vesicle sweep`: sweep.csv has the expected columns and number of
rows, rows match the expectations, sweep.md has the same rows, and every run that has a
summary.json really ran with its grid values (summary.json's parameters equal the table's; a
column k1+k2 of linked keys: both k1 and k2).

    check_sweep_table.py SWEEP_DIR --keys KEY... --rows N [--expect RUN,col=value,col~text ...]

--expect: the row of run RUN has column col equal to value (col~text: contains text).
"""
import argparse
import csv
import json
import os
import sys

COLUMNS = ["stop_reason", "T", "t", "steps", "wall_s", "E_K", "E_GL", "E_H", "E_total",
           "message"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("dir")
    parser.add_argument("--keys", nargs="+", required=True)
    parser.add_argument("--rows", type=int, required=True)
    parser.add_argument("--expect", action="append", default=[])
    args = parser.parse_args()
    failures = []
    with open(os.path.join(args.dir, "sweep.csv"), newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames
        rows = list(reader)
    if header != ["run"] + args.keys + COLUMNS:
        failures.append(f"columns {header}, expected {['run'] + args.keys + COLUMNS}")
    if len(rows) != args.rows:
        failures.append(f"{len(rows)} rows, expected {args.rows}")
    by_run = {row["run"]: row for row in rows}
    for expectation in args.expect:
        run, *checks = expectation.split(",")
        if run not in by_run:
            failures.append(f"no row for run {run} (runs: {sorted(by_run)})")
            continue
        for check in checks:
            if "~" in check:
                column, text = check.split("~", 1)
                if text not in by_run[run][column]:
                    failures.append(f"{run}: {column} = '{by_run[run][column]}' lacks '{text}'")
            else:
                column, value = check.split("=", 1)
                if by_run[run][column] != value:
                    failures.append(
                        f"{run}: {column} = '{by_run[run][column]}', expected '{value}'")
    for row in rows:
        path = os.path.join(args.dir, row["run"], "summary.json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            parameters = json.load(f)["parameters"]
        for column in args.keys:
            for key in column.split("+"):  # linked keys k1+k2: each has the value
                actual, wanted = parameters[key], row[column]
                same = (float(actual) == float(wanted) if isinstance(actual, (int, float))
                        and not isinstance(actual, bool) else str(actual) == wanted)
                if not same:
                    failures.append(f"{row['run']}: summary.json has {key} = {actual}, "
                                    f"table {column} = {wanted}")
    with open(os.path.join(args.dir, "sweep.md")) as f:
        table = [line for line in f if line.startswith("|")]
    if len(table) != 2 + args.rows:
        failures.append(f"sweep.md: {len(table)} table lines, expected {2 + args.rows}")
    elif any(f"| {row['run']} |" not in line for row, line in zip(rows, table[2:])):
        failures.append("sweep.md rows differ from sweep.csv's runs")
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    print(f"{args.dir}: {len(rows)} rows, columns {header}")


if __name__ == "__main__":
    main()
