#!/usr/bin/python3
"""Draws a coarse-grained field like the side panels of the paper's
Figures 4 and 5 (arbitrary colour scale), from grainlog-reanalyze map's table.

  python3 -m grainlog.plots.field_map TABLE.csv OUT.png
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .figure_file import save_figure  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    table, out = sys.argv[1], sys.argv[2]
    with open(table) as f:
        title = f.readline().lstrip("# ").strip()
    data = np.genfromtxt(table, delimiter=",", skip_header=2)
    data = np.atleast_2d(data)
    nx, ny = int(data[:, 0].max()) + 1, int(data[:, 1].max()) + 1
    grid = np.full((ny, nx), np.nan)
    grid[data[:, 1].astype(int), data[:, 0].astype(int)] = data[:, 6]
    width, height = data[0, 4], data[0, 5]
    fig, ax = plt.subplots(figsize=(5, 5 * ny * height / (nx * width)))
    ax.imshow(grid, origin="lower", extent=(0, nx * width, 0, ny * height), cmap="inferno", interpolation="nearest")
    ax.set_xlabel("x / Dmax")
    ax.set_ylabel("y / Dmax")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    save_figure(fig, out, dpi=150)


if __name__ == "__main__":
    main()
