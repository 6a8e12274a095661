"""Checks a PNG written by `vesicle plot` / `vesicle render`: it exists, has the expected size
in pixels and is not blank (pixel variance and number of distinct colours above a floor).
With --red-and-blue it must also show both ends of a blue-to-red colour map (both phases of
phi).

    check_png.py IMAGE --size WIDTHxHEIGHT [--min-colours N] [--red-and-blue]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("image")
    parser.add_argument("--size", required=True)
    parser.add_argument("--min-colours", type=int, default=20)
    parser.add_argument("--red-and-blue", action="store_true")
    args = parser.parse_args()
    failures = []
    if not os.path.isfile(args.image):
        sys.exit(f"FAILED: {args.image} does not exist")
    pixels = matplotlib.image.imread(args.image)[:, :, :3]  # floats in [0, 1], alpha dropped
    width, height = (int(n) for n in args.size.split("x"))
    if pixels.shape[:2] != (height, width):
        failures.append(f"size {pixels.shape[1]}x{pixels.shape[0]}, expected {width}x{height}")
    if pixels.std() < 0.02:
        failures.append(f"blank: pixel standard deviation {pixels.std():.4f}")
    colours = len(numpy.unique((pixels * 255).round().astype(int).reshape(-1, 3), axis=0))
    if colours < args.min_colours:
        failures.append(f"{colours} distinct colours, expected at least {args.min_colours}")
    if args.red_and_blue:
        r, b = pixels[:, :, 0], pixels[:, :, 2]
        red, blue = ((r - b) > 0.3).sum(), ((b - r) > 0.3).sum()
        if min(red, blue) < 0.01 * width * height:
            failures.append(f"{red} reddish and {blue} bluish pixels: not both phases")
    if failures:
        sys.exit(f"FAILED {args.image}: " + "; ".join(failures))
    print(f"{args.image}: {width}x{height}, std {pixels.std():.3f}, {colours} colours")


if __name__ == "__main__":
    main()
