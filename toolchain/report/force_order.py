#!/usr/bin/env python3
"""The button's force order 3 < 2 < 1, non-aligned and in normalised time.

usage: force_order.py CAMPAIGN_DIR [VARIANT]

Per seed of a button campaign (CAMPAIGN_DIR/s<seed>/demos/demo_*.csv and
exp/traces/<condition>_<VARIANT>.csv, VARIANT default `default`): the force RMSE of conditions
1, 2 and 3 against the seed's demonstrations as the campaign scores it (non-aligned, common
length: demo_floor.errors, metrics.hpp), and the same with each demonstration stretched onto the
reproduction's length (demo_floor.normalised). Prints a line per seed, then per measure the
count of seeds where 3 < 2 < 1 holds and each condition's median. Where the demonstrations'
tempos differ, the non-aligned figure scores the timing of a press as much as its force; the
stretch makes the demonstrations' tempos one, but the reproduction's own timing is still scored
against them.
"""
import glob
import importlib.util
import os
import sys

import numpy as np

_spec = importlib.util.spec_from_file_location("demo_floor", os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                                          "demo_floor.py"))
demo_floor = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(demo_floor)

CONDITIONS = ("1", "2", "3")


def force_rmse(run, demos, aligned):
    """The mean over the demonstrations of the force RMSE (N), non-aligned or in normalised time."""
    if aligned:
        return np.mean([demo_floor.errors(run, demo_floor.normalised(d, len(run[0])))[2] for d in demos])
    return demo_floor.reproduction_errors(run, demos)[2]


def in_order(e):
    return e["3"] < e["2"] < e["1"]


def main(argv):
    if not argv or argv[0] in ("-h", "--help") or len(argv) > 2:
        print(__doc__.strip())
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    variant = argv[1] if len(argv) == 2 else "default"
    seeds = sorted(glob.glob(os.path.join(argv[0], "s*", "")))
    counts, values = {False: 0, True: 0}, {False: [], True: []}
    for sd in seeds:
        demos = [demo_floor.read(f) for f in sorted(glob.glob(os.path.join(sd, "demos", "demo_*.csv")))]
        paths = {c: os.path.join(sd, "exp", "traces", f"{c}_{variant}.csv") for c in CONDITIONS}
        missing = [p for p in paths.values() if not os.path.exists(p)]
        if not demos or missing:
            print(f"{sd}: no demo_*.csv" if not demos else f"{sd}: no {missing[0]}", file=sys.stderr)
            return 1
        runs = {c: demo_floor.read(p) for c, p in paths.items()}
        line = os.path.basename(os.path.dirname(sd)) + ":"
        for aligned in (False, True):
            e = {c: force_rmse(runs[c], demos, aligned) for c in CONDITIONS}
            counts[aligned] += in_order(e)
            values[aligned].append([e[c] for c in CONDITIONS])
            line += (" normalised" if aligned else " non-aligned") + " " + " ".join(f"{e[c]:.3f}" for c in CONDITIONS)
            line += " in order;" if in_order(e) else " out of order;"
        print(line.rstrip(";"))
    if not seeds:
        print(f"{argv[0]}: no s<seed> directories", file=sys.stderr)
        return 1
    for aligned in (False, True):
        m = np.median(values[aligned], 0)
        print(f"{'normalised' if aligned else 'non-aligned'}: 3 < 2 < 1 in {counts[aligned]}/{len(seeds)} seeds; "
              f"medians 1 {m[0]:.3f} N, 2 {m[1]:.3f} N, 3 {m[2]:.3f} N")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
