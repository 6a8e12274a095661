"""Critical times T of runs for several thresholds K0: T(K0) is the first time at which min K
drops below K0 (the stop criterion of `vesicle run`, MODEL.md 5), read from each run's
diagnostics.csv. A run stopped at its own K0 gives T for every K0 at or above it: the trajectory
up to that time does not depend on K0. T is `inf` when the run reached equilibrium or t_max
(stop_reason end_time with t_end = 0) before. Other stops (max_steps, end_time, interrupted, failure) and runs still going leave T
open: the Markdown table shows "> t" and the CSV has no row for them.

Usage: critical_times.py DIR... --K0 -5,-10,-20 [--output critical_times.csv]
DIR is a run folder (with summary.json) or a sweep folder, whose run subfolders are taken in
name order. Writes the CSV (columns Re,kappa,T,level,K0) and prints a Markdown table."""
import argparse
import json
import os
import tomllib

import vesicle_files as vf



def run_folders(paths):
    folders = []
    for path in paths:
        if not os.path.isdir(path):
            vf.fail(f"run folder '{path}' does not exist")
        if os.path.isfile(os.path.join(path, "config.toml")):
            folders.append(path)
            continue
        children = sorted(os.path.join(path, d) for d in os.listdir(path)
                          if os.path.isfile(os.path.join(path, d, "config.toml")))
        if not children:
            vf.fail(f"'{path}' is neither a run folder (config.toml) nor a sweep folder "
                    "(subfolders with config.toml)")
        folders.extend(children)
    return folders


def read_parameters(folder):
    """The run's resolved configuration (config.toml, written when the run starts)."""
    path = vf.run_file(folder, "config.toml", "the resolved configuration")
    try:
        with open(path, "rb") as f:
            config = tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError) as e:
        vf.fail(f"{path}: not a readable configuration: {e}")
    missing = [k for k in ("Re", "k1", "k2", "level", "K0", "t_end") if k not in config]
    if missing:
        vf.fail(f"{path}: no {', '.join(missing)}")
    return config


def read_summary(folder):
    """summary.json as a dict, or {} while the run has not stopped yet."""
    path = os.path.join(folder, "summary.json")
    if not os.path.isfile(path):
        return {}
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        vf.fail(f"{path}: not a readable summary.json: {e}")


def kappa_of(k1, k2):
    return f"{k1:g}" if k1 == k2 else f"{k1:g}/{k2:g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dirs", nargs="+")
    parser.add_argument("--K0", required=True,
                        help="comma-separated thresholds, e.g. -5,-10,-20")
    parser.add_argument("--output", help="CSV file to write (columns Re,kappa,T,level,K0)")
    args = parser.parse_args()
    try:
        thresholds = [float(v) for v in args.K0.split(",")]
    except ValueError:
        vf.fail(f"--K0 '{args.K0}': expected comma-separated numbers, e.g. -5,-10,-20")
    if any(k >= 0 for k in thresholds):
        vf.fail(f"--K0 '{args.K0}': every threshold must be < 0 (K0 bounds min K from below)")

    csv_rows, table = [], []
    for folder in run_folders(args.dirs):
        config, summary = read_parameters(folder), read_summary(folder)
        re_, level = config["Re"], config["level"]
        kappa = kappa_of(config["k1"], config["k2"])
        reason = summary.get("stop_reason", "running")
        # t_end = 0 runs to the critical time, equilibrium or t_max (reported as end_time).
        closed = reason == "equilibrium" or (reason == "end_time" and config["t_end"] == 0)
        d = vf.read_diagnostics(folder, ["t", "K_min"])
        t, K_min = d["t"], d["K_min"]
        for K0 in thresholds:
            below = (K_min < K0).nonzero()[0]
            if len(below):
                T = f"{t[below[0]]:.6g}"
            elif closed:
                T = "inf"
            else:
                T = None
            if T is not None:
                csv_rows.append(f"{re_:g},{kappa},{T},{level},{K0:g}")
            shown = T if T is not None else f"> {t[-1]:.4g} ({reason})"
            table.append((f"{re_:g}", kappa, f"{K0:g}", shown, str(level),
                          str(summary.get("steps", len(t) - 1)),
                          f"{summary['wall_s']:.0f}" if "wall_s" in summary else "",
                          os.path.basename(os.path.normpath(folder))))

    if args.output:
        text = "Re,kappa,T,level,K0\n" + "".join(r + "\n" for r in csv_rows)
        temporary = args.output + ".tmp"
        try:
            with open(temporary, "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(temporary, args.output)
        except OSError as e:
            vf.fail(f"cannot write '{args.output}': {e.strerror}")
    print("| Re | k | K0 | T | level | steps | wall s | run |")
    print("|---|---|---|---|---|---|---|---|")
    for row in table:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
