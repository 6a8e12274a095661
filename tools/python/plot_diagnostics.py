#!/usr/bin/python3
"""Energies and per-phase mean curvature over time from runs' diagnostics.csv (the paper's
figure 3). Run by `vesicle plot`; usable directly:

    /usr/bin/python3 tools/python/plot_diagnostics.py RUN_DIR [RUN_DIR ...] [--labels ...]
        [--output DIR] [--mark-times 0,0.3] [--width 1200] [--height 800]

Writes energies.png (E_K, E_GL, E_H and E_total = E_K + E_GL + E_H over t, one panel per run,
logarithmic axis: zero values, e.g. E_K at rest, are not drawn) and curvature.png
(H_mean_phase_minus, the mean of H over {phi < 0}, and H_mean_phase_plus, over {phi > 0}, over
t; colour = phase, line style = run). If a run has volume_constraint (a nonzero
osmotic_pressure column), also osmotic_pressure.png: the osmotic pressure lambda and the relative
volume change V / V^0 - 1 over t, all runs. Errors: one line on standard error, exit status 1.
"""
import argparse
import os
import sys

from vesicle_files import fail, make_folder, read_diagnostics, require_matplotlib

ENERGIES = [("E_K", "$E_K$"), ("E_GL", "$E_{GL}$"), ("E_H", "$E_H$"),
            ("E_total", "$E_K + E_{GL} + E_H$")]
CURVATURES = [("H_mean_phase_minus", r"$\phi < 0$", "tab:blue"),
              ("H_mean_phase_plus", r"$\phi > 0$", "tab:red")]
LINE_STYLES = ["-", "--", ":", "-."]
DPI = 100


def parse_arguments():
    parser = argparse.ArgumentParser(prog="vesicle plot", description=__doc__.split("\n\n")[0])
    parser.add_argument("dirs", nargs="+", help="run output folders")
    parser.add_argument("--labels", nargs="+", help="legend label of each run")
    parser.add_argument("--output", help="folder for the PNGs (default: the first run folder)")
    parser.add_argument("--mark-times", default="", help="comma-separated times to highlight")
    parser.add_argument("--width", type=int, default=1200, help="PNG width in pixels")
    parser.add_argument("--height", type=int, default=800, help="PNG height in pixels")
    args = parser.parse_args()
    if args.labels is not None and len(args.labels) != len(args.dirs):
        fail(f"--labels: {len(args.labels)} labels for {len(args.dirs)} run folders")
    try:
        args.mark_times = [float(t) for t in args.mark_times.split(",") if t.strip()]
    except ValueError:
        fail(f"--mark-times '{args.mark_times}': expected comma-separated numbers")
    return args


def mark(axes, times):
    for t in times:
        axes.axvline(t, color="0.6", linewidth=0.8, zorder=0)


def plot_energies(plt, runs, labels, times, path, size):
    figure, panels = plt.subplots(1, len(runs), figsize=size, dpi=DPI, squeeze=False,
                                  sharey=True)
    for axes, run, label in zip(panels[0], runs, labels):
        for key, name in ENERGIES:
            axes.plot(run["t"], run[key], label=name)
        axes.set_yscale("log", nonpositive="mask")  # E_K = 0 at rest: not drawn
        mark(axes, times)
        axes.set_title(label)
        axes.set_xlabel("t")
        axes.grid(True, alpha=0.3)
    panels[0][0].set_ylabel("energy")
    panels[0][0].legend()
    figure.tight_layout()
    figure.savefig(path, dpi=DPI)


def plot_curvature(plt, runs, labels, times, path, size):
    figure, axes = plt.subplots(figsize=size, dpi=DPI)
    for i, (run, label) in enumerate(zip(runs, labels)):
        for key, phase, colour in CURVATURES:
            axes.plot(run["t"], run[key], color=colour, linestyle=LINE_STYLES[i % len(LINE_STYLES)],
                      label=f"{label}: {phase}")
    mark(axes, times)
    axes.ticklabel_format(axis="y", useOffset=False)
    axes.set_xlabel("t")
    axes.set_ylabel("mean curvature of the phase (H = tr B, unit sphere: -2)")
    axes.grid(True, alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=DPI)


def plot_osmotic_pressure(plt, runs, labels, times, path, size):
    figure, (pressure, volume) = plt.subplots(2, 1, figsize=size, dpi=DPI, sharex=True)
    for i, (run, label) in enumerate(zip(runs, labels)):
        style = LINE_STYLES[i % len(LINE_STYLES)]
        # Step 0 has no flow solve: its lambda is 0, not a pressure.
        pressure.plot(run["t"][1:], run["osmotic_pressure"][1:], linestyle=style, label=label)
        volume.plot(run["t"], run["volume"] / run["volume"][0] - 1, linestyle=style, label=label)
    for axes in (pressure, volume):
        mark(axes, times)
        axes.grid(True, alpha=0.3)
    pressure.set_ylabel(r"osmotic pressure $\lambda$ (> 0: outward)")
    volume.set_ylabel(r"$V / V^0 - 1$")
    volume.set_xlabel("t")
    pressure.legend()
    figure.tight_layout()
    figure.savefig(path, dpi=DPI)


def main():
    args = parse_arguments()
    columns = (["t", "osmotic_pressure", "volume"] + [key for key, _ in ENERGIES] +
               [key for key, _, _ in CURVATURES])
    runs = [read_diagnostics(d, columns) for d in args.dirs]
    labels = args.labels or [os.path.basename(os.path.normpath(d)) for d in args.dirs]
    output = args.output or args.dirs[0]
    make_folder(output)
    plt = require_matplotlib()
    size = (args.width / DPI, args.height / DPI)
    figures = [("energies.png", plot_energies), ("curvature.png", plot_curvature)]
    if any(run["osmotic_pressure"].any() for run in runs):
        figures.append(("osmotic_pressure.png", plot_osmotic_pressure))
    for name, draw in figures:
        path = os.path.join(output, name)
        try:
            draw(plt, runs, labels, args.mark_times, path, size)
        except OSError as e:
            fail(f"cannot write '{path}': {e.strerror}")
        plt.close("all")
        print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
