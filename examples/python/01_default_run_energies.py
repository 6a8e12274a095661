#!/usr/bin/python3
"""Run the default case and plot its energies.

Description: the built-in default example of `vesicle run` (phi0, Re = 3, k = 0.02, icosphere
level 4, to t = 0.2: about 4 minutes on 2 cores) writing its output folder, then E_K, E_GL,
E_H and E_total over t from `sim.diagnostics` after every step, in energies.png there.
`--small` runs level 2 to t = 0.02 (a few seconds), as the test does.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/01_default_run_energies.py
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import vesicle


def run(output, small):
    keys = dict(level=2, t_end=0.02) if small else {}
    sim = vesicle.Simulation(output=output, overwrite=True, **keys)
    rows = [sim.diagnostics]
    reason = sim.run(callback=lambda s: rows.append(s.diagnostics))
    print(f"stopped: {reason} at t = {sim.time:.4g} after {sim.step_count} steps")
    plot(rows, os.path.join(output, "energies.png"))


def plot(rows, path):
    t = [r["t"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    for name in ("E_K", "E_GL", "E_H", "E_total"):
        ax.plot(t, [r[name] if r[name] > 0 else float("nan") for r in rows], label=name)
    ax.set_yscale("log")
    ax.set_xlabel("t")
    ax.set_ylabel("energy")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    print(f"wrote {path}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="vesicle-output")
    parser.add_argument("--small", action="store_true", help="level 2 to t = 0.02")
    args = parser.parse_args()
    run(args.output, args.small)
