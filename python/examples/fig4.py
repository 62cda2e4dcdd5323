"""Energy functions of a motion, as in Fig. 4 of Wigström et al.

Plots E(t_f) of one motion under dynamic time scaling, linear scaling and no scaling (the
time-optimal motion, then holding at the end pose), with matplotlib when it is installed;
without it, prints the curves' values at a few multiples of T0.

Usage (from the repository's root)::

    python python/examples/fig4.py [CELL] [ROBOT.OP] [-o fig4.png]

Defaults: ``examples/two-robots.cell`` and its first motion.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

import cellc


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cell", nargs="?", default="examples/two-robots.cell")
    p.add_argument("op", nargs="?", help="the motion, robot.op (default: the first)")
    p.add_argument("-o", "--output", help="write the figure to this file instead of showing it")
    args = p.parse_args()

    cell = cellc.load(args.cell)
    op = args.op or cell.motions[0]
    f = cell.energy(op)
    print(f"{f.op}: T0 = {f.t0:.3f} s, energy method {f.method}, regeneration {f.regeneration}")

    try:
        import matplotlib

        if args.output:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: the curves at multiples of T0 instead")
        print(f"{'t_f/T0':>8} {'dynamic J':>11} {'linear J':>11} {'none J':>11}")
        for k in (1.0, 1.25, 1.5, 2.0, 3.0, 4.0):
            t = k * f.t0
            if t > f.durations[-1] + 1e-12:
                break
            row = [np.interp(t, f.durations, v) for v in (f.dynamic, f.linear, f.none)]
            print(f"{k:8.2f} {row[0]:11.2f} {row[1]:11.2f} {row[2]:11.2f}")
        return 0

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(f.durations, f.dynamic, "-", label="dynamic scaling")
    ax.plot(f.durations, f.linear, ":", label="linear scaling")
    ax.plot(f.durations, f.none, "--", label="no scaling + holding")
    ax.axvline(f.t0, color="0.7", linewidth=0.8)
    ax.set_xlabel("execution time $t_f$ [s]")
    ax.set_ylabel("energy [J]")
    ax.set_title(f"Energy functions of {f.op}")
    ax.legend()
    fig.tight_layout()
    if args.output:
        fig.savefig(args.output, dpi=150)
        print(f"wrote {args.output}")
    else:
        plt.show()
    return 0


if __name__ == "__main__":
    sys.exit(main())
