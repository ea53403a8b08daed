#!/usr/bin/python3
"""The figure of `incontact evaluate` (docs/training.md, "Evaluation").

Run with Debian's /usr/bin/python3 (matplotlib). Reads OUT/evaluation.csv and OUT/folds/fold_K.csv;
writes OUT/evaluation.png: a row per fold, on the left the measured force, f* and the three
baselines along the axis where the held-out demonstration pushes hardest, the measured and the
believed contact's entry and exit as vertical lines; on the right the belief over the states and
the contact states' share of it.
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

SERIES = [  # prefix in fold_K.csv, label, style
    ("", "measured f", dict(color="k", lw=1.2)),
    ("command_", "f*", dict(color="tab:red", lw=1.2)),
    ("elapsed_", "mean f, same elapsed time", dict(color="tab:blue", lw=0.9, ls="--")),
    ("normalised_", "mean f, same normalised time", dict(color="tab:green", lw=0.9, ls="--")),
    ("states_", "belief-weighted state means", dict(color="tab:orange", lw=0.9, ls=":")),
]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return header, [dict(zip(header, row)) for row in rows[1:]]


def columns(path):
    header, rows = read_csv(path)
    return {name: [float(r[name]) for r in rows] for name in header}


def dominant_axis(fold):
    return max("xyz", key=lambda a: max(abs(v) for v in fold["f" + a]))


def plot_fold(row, fold, force_ax, belief_ax):
    t = fold["t"]
    axis = dominant_axis(fold)
    for prefix, label, style in SERIES:
        force_ax.plot(t, fold[prefix + "f" + axis], label=label, **style)
    for key, style in (("measured", dict(color="k", ls=":", lw=0.8)), ("believed", dict(color="tab:red", ls=":", lw=0.8))):
        for edge in ("entry", "exit"):
            value = float(row[key + "_" + edge])
            if not math.isnan(value):
                force_ax.axvline(value, **style)
    force_ax.set_ylabel("f%s (N)" % axis)
    force_ax.set_title(
        "fold %s (%s): f* RMSE %.2f N; baselines %.2f / %.2f / %.2f N"
        % (row["fold"], row["demo"], float(row["force_rmse"]), float(row["elapsed_rmse"]),
           float(row["normalised_rmse"]), float(row["state_mean_rmse"])),
        fontsize=8)
    states = sorted((k for k in fold if k.startswith("h_")), key=lambda k: int(k[2:]))
    image = [fold[k] for k in states]
    belief_ax.imshow(image, aspect="auto", origin="lower", cmap="Greys", vmin=0, vmax=1,
                     extent=(t[0], t[-1], 0.5, len(states) + 0.5), interpolation="nearest")
    share = belief_ax.twinx()
    share.plot(t, fold["contact_belief"], color="tab:red", lw=0.8)
    share.set_ylim(-0.05, 1.05)
    share.set_ylabel("contact states' belief", fontsize=7, color="tab:red")
    belief_ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    belief_ax.set_ylabel("state")
    belief_ax.set_title("belief (order %s, lost-track steps %s)" % (row["order_regression"], row["lost_track"]),
                        fontsize=8)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", required=True, help="the folder `incontact evaluate --out` wrote")
    args = parser.parse_args()
    _, rows = read_csv(os.path.join(args.out, "evaluation.csv"))
    folds = [r for r in rows if r["fold"] != "mean"]
    fig, axes = plt.subplots(len(folds), 2, figsize=(12, 2.6 * len(folds)), squeeze=False,
                             gridspec_kw=dict(width_ratios=[3, 2]))
    for k, row in enumerate(folds):
        fold = columns(os.path.join(args.out, "folds", "fold_%s.csv" % row["fold"]))
        plot_fold(row, fold, axes[k][0], axes[k][1])
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    axes[0][0].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    path = os.path.join(args.out, "evaluation.png")
    fig.savefig(path, dpi=90)
    print("wrote " + path)


if __name__ == "__main__":
    main()
