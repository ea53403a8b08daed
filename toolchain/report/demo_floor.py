#!/usr/bin/env python3
"""The demonstrations' own floor of the experiment's RMSE.

usage: demo_floor.py SET_DIR [SET_DIR...]

The experiment scores a reproduction by its RMSE against the non-aligned demonstrations
(sim/experiment/include/incontact/experiment/metrics.hpp, as the paper's Tables I-II): per
demonstration d over the common length, position |x_r - x_d|, orientation 2 acos|<q_r, q_d>|,
force |f_r - f_d|, then the mean over d. Here each demonstration k of a set (SET_DIR/demo_*.csv)
is scored as if it were the reproduction, against the others: the set's floor is the best k
(the most central demonstration) and its median k. A reproduction that repeats one
demonstration exactly scores no lower than the floor. Prints a line per set and the medians
over the sets.
"""
import glob
import os
import sys

import numpy as np


def read(path):
    """Position (T, 3), orientation (T, 4), force (T, 3) of a demo or trace CSV."""
    a = np.genfromtxt(path, delimiter=",", names=True)
    return (np.stack([a["x"], a["y"], a["z"]], 1), np.stack([a["qw"], a["qx"], a["qy"], a["qz"]], 1),
            np.stack([a["fx"], a["fy"], a["fz"]], 1))


def errors(run, demo):
    """RMSE of run against demo over their common length: m, deg, N (metrics.hpp)."""
    n = min(len(run[0]), len(demo[0]))
    position = np.sqrt(np.mean(np.sum((run[0][:n] - demo[0][:n]) ** 2, 1)))
    qr, qd = run[1][:n], demo[1][:n]
    cosine = np.abs(np.sum(qr * qd, 1)) / (np.linalg.norm(qr, axis=1) * np.linalg.norm(qd, axis=1))
    angle = 2 * np.degrees(np.arccos(np.minimum(1.0, cosine)))
    orientation = np.sqrt(np.mean(angle ** 2))
    force = np.sqrt(np.mean(np.sum((run[2][:n] - demo[2][:n]) ** 2, 1)))
    return np.array([position, orientation, force])


def normalised(demo, length):
    """demo resampled onto `length` samples over the same span (normalised time, linear; the
    quaternions renormalised): each demonstration stretched onto the reproduction's length."""
    t, td = np.linspace(0, 1, length), np.linspace(0, 1, len(demo[0]))

    def resample(a):
        return np.stack([np.interp(t, td, a[:, k]) for k in range(a.shape[1])], 1)

    q = resample(demo[1])
    return resample(demo[0]), q / np.linalg.norm(q, axis=1, keepdims=True), resample(demo[2])


def reproduction_errors(run, demos):
    """The experiment's figure: the mean over the demonstrations."""
    return np.mean([errors(run, d) for d in demos], 0)


def floor(demos):
    """(best, median) over k of demonstration k scored against the others."""
    scores = np.array([reproduction_errors(demos[k], demos[:k] + demos[k + 1:]) for k in range(len(demos))])
    return scores.min(0), np.median(scores, 0)


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    best, median = [], []
    for d in argv:
        files = sorted(glob.glob(os.path.join(d, "demo_*.csv")))
        if len(files) < 2:
            print(f"{d}: fewer than 2 demo_*.csv", file=sys.stderr)
            return 1
        b, m = floor([read(f) for f in files])
        best.append(b)
        median.append(m)
        print(f"{d}: {len(files)} demonstrations; best {b[0]:.4f} m {b[1]:.3f} deg {b[2]:.3f} N; "
              f"median {m[0]:.4f} m {m[1]:.3f} deg {m[2]:.3f} N")
    b, m = np.median(best, 0), np.median(median, 0)
    print(f"median over {len(argv)} sets: best {b[0]:.4f} m {b[1]:.3f} deg {b[2]:.3f} N; "
          f"median {m[0]:.4f} m {m[1]:.3f} deg {m[2]:.3f} N")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
