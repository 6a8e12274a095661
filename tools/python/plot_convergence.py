#!/usr/bin/python3
"""Log-log plot of the six errors of a convergence study against h (the paper's figure of
section 4.2). Run by `vesicle convergence`; usable directly:

    /usr/bin/python3 tools/python/plot_convergence.py convergence.csv convergence.png

Reads the columns level,h,e_X,e_u,e_phi,e_A,e_div,e_E of convergence.csv and draws two panels
(top: e_X, e_u, e_phi; bottom: e_A, e_div, e_E) with the paper's target slopes (h^3 for e_X,
e_phi, e_E; h^2 for e_u, e_A, e_div) as dashed lines through each error's finest point.
Errors: one line on standard error, exit status 1.
"""
import csv
import sys

from vesicle_files import fail, require_matplotlib

PANELS = [[("e_X", "$e_X$", 3), ("e_u", "$e_u$", 2), ("e_phi", r"$e_\phi$", 3)],
          [("e_A", "$e_A$", 2), ("e_div", r"$e_{div}$", 2), ("e_E", "$e_E$", 3)]]


def main():
    if len(sys.argv) != 3:
        fail("usage: plot_convergence.py convergence.csv convergence.png")
    source, target = sys.argv[1], sys.argv[2]
    try:
        with open(source, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"cannot read '{source}': {e.strerror}")
    if not rows:
        fail(f"'{source}' has no rows")
    try:
        h = [float(r["h"]) for r in rows]
        errors = {name: [float(r[name]) for r in rows] for panel in PANELS for name, _, _ in panel}
    except (KeyError, ValueError) as e:
        fail(f"'{source}': missing or malformed column ({e})")
    plt = require_matplotlib()
    figure, axes = plt.subplots(2, 1, figsize=(7, 9))
    for ax, panel in zip(axes, PANELS):
        for (name, label, order), colour in zip(panel, ["tab:blue", "tab:orange", "tab:green"]):
            e = errors[name]
            ax.loglog(h, e, "o-", color=colour, label=label)
            ax.loglog(h, [e[-1] * (x / h[-1]) ** order for x in h], "--", color=colour,
                      linewidth=0.8, label=f"$h^{order}$")
        ax.set_xlabel("h")
        ax.set_ylabel("error")
        ax.grid(True, which="both", linewidth=0.3)
        ax.legend(fontsize="small")
    figure.tight_layout()
    try:
        figure.savefig(target, dpi=100)
    except OSError as e:
        fail(f"cannot write '{target}': {e.strerror}")


if __name__ == "__main__":
    main()
