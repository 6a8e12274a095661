"""Critical times T of runs for several thresholds K0: T(K0) is the first time at which min K
drops below K0 (the stop criterion of `vesicle run`, MODEL.md 5), read from each run's
diagnostics.csv. A run stopped at its own K0 gives T for every K0 at or above it: the trajectory
up to that time does not depend on K0. T is `inf` when the run reached equilibrium or t_max
(stop_reason end_time with t_end = 0) before. Other stops (max_steps, end_time, interrupted, failure) and runs still going leave T
open: the Markdown table shows "> t" and the CSV has no row for them.

The resolution of each run is read from its last snapshot (fields.pvd), where the run stopped:
h_over_eps is the largest P2 node spacing h/2 (h the longest vertex edge of a triangle) of the
triangles at the interface (a P2 node with |phi| < 0.9), over eps, as `vesicle run`'s resolution
note measures it; level is the icosphere level of that spacing, the configuration's `level`
plus half the bisections it takes from the mesh's coarsest spacing to the interface's (the
base mesh is kept away from the interface: for an adapted mesh the finest band level, for a
uniform one `level`). T_coarser is T (same K0) of the run whose configuration is the same up
to the resolution keys and the stop and output keys, at the next larger h_over_eps; empty if
there is none. A run without snapshots has empty h_over_eps and its
configured level.

Usage: critical_times.py DIR... --K0 -5,-10,-20 [--output critical_times.csv]
DIR is a run folder (with summary.json) or a sweep folder, whose run subfolders are taken in
name order. Writes the CSV (columns Re,kappa,T,level,K0,h_over_eps,T_coarser) and prints a
Markdown table."""
import argparse
import json
import math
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
    missing = [k for k in ("Re", "k1", "k2", "level", "eps", "K0", "t_end") if k not in config]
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


# Keys that differ between runs of one cell at two resolutions: the resolution itself, and the
# stop and output keys (SimulationRun::restart_keys).
CELL_IGNORED_KEYS = {"level", "adapt", "adapt_max_level", "adapt_interface_spacing", "K0",
                     "checkpoint_interval", "equilibrium_energy_rate_tol",
                     "equilibrium_kinetic_tol", "equilibrium_window", "max_retries",
                     "max_steps", "output_interval", "t_end", "t_max"}


def cell_of(config):
    """The configuration without CELL_IGNORED_KEYS: runs of one cell have the same."""
    return {k: v for k, v in config.items() if k not in CELL_IGNORED_KEYS}


def interface_resolution(folder, config):
    """(level, h/2 over eps at the interface) of the run's last snapshot; (level, None) if the
    run wrote none."""
    if not os.path.isfile(os.path.join(folder, "fields.pvd")):
        return config["level"], None
    numpy = vf.require_numpy()
    path = vf.read_pvd(folder)[-1][2]
    points, triangles, values = vf.read_vtu(path, ["phi"])
    vertices = points[triangles[:, :3]]
    edges = numpy.linalg.norm(vertices - numpy.roll(vertices, -1, axis=1), axis=2)
    h = edges.max(axis=1)
    band = (numpy.abs(values["phi"][triangles]) < 0.9).any(axis=1)
    if not band.any():
        vf.fail(f"{path}: no triangle at the interface (|phi| < 0.9 at a node)")
    h_band = h[band].max()
    # Two bisections halve h: the half-levels between the coarsest spacing and the interface's.
    half_levels = round(2 * math.log2(h.max() / h_band))
    return config["level"] + half_levels / 2, h_band / 2 / config["eps"]


def kappa_of(k1, k2):
    return f"{k1:g}" if k1 == k2 else f"{k1:g}/{k2:g}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dirs", nargs="+")
    parser.add_argument("--K0", required=True,
                        help="comma-separated thresholds, e.g. -5,-10,-20")
    parser.add_argument("--output", help="CSV file to write (columns "
                        "Re,kappa,T,level,K0,h_over_eps,T_coarser)")
    args = parser.parse_args()
    try:
        thresholds = [float(v) for v in args.K0.split(",")]
    except ValueError:
        vf.fail(f"--K0 '{args.K0}': expected comma-separated numbers, e.g. -5,-10,-20")
    if any(k >= 0 for k in thresholds):
        vf.fail(f"--K0 '{args.K0}': every threshold must be < 0 (K0 bounds min K from below)")

    rows, table = [], []
    for folder in run_folders(args.dirs):
        config, summary = read_parameters(folder), read_summary(folder)
        re_, kappa = config["Re"], kappa_of(config["k1"], config["k2"])
        level, h_over_eps = interface_resolution(folder, config)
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
                rows.append({"Re": re_, "kappa": kappa, "cell": cell_of(config), "K0": K0,
                             "T": T, "level": level, "h_over_eps": h_over_eps})
            shown = T if T is not None else f"> {t[-1]:.4g} ({reason})"
            table.append((f"{re_:g}", kappa, f"{K0:g}", shown, f"{level:g}",
                          f"{h_over_eps:.3g}" if h_over_eps is not None else "",
                          str(summary.get("steps", len(t) - 1)),
                          f"{summary['wall_s']:.0f}" if "wall_s" in summary else "",
                          os.path.basename(os.path.normpath(folder))))

    def same_cell(a, b):
        return a["cell"] == b["cell"] and a["K0"] == b["K0"]

    csv_rows = []
    for row in rows:
        h = row["h_over_eps"]
        coarser = [r for r in rows if same_cell(r, row) and h is not None
                   and r["h_over_eps"] is not None and r["h_over_eps"] > h]
        T_coarser = min(coarser, key=lambda r: r["h_over_eps"])["T"] if coarser else ""
        csv_rows.append(f"{row['Re']:g},{row['kappa']},{row['T']},{row['level']:g},"
                        f"{row['K0']:g},{f'{h:.3g}' if h is not None else ''},{T_coarser}")

    if args.output:
        text = ("Re,kappa,T,level,K0,h_over_eps,T_coarser\n"
                + "".join(r + "\n" for r in csv_rows))
        temporary = args.output + ".tmp"
        try:
            with open(temporary, "w", encoding="utf-8") as f:
                f.write(text)
            os.replace(temporary, args.output)
        except OSError as e:
            vf.fail(f"cannot write '{args.output}': {e.strerror}")
    print("| Re | k | K0 | T | level | h/2 / eps | steps | wall s | run |")
    print("|---|---|---|---|---|---|---|---|---|")
    for row in table:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
