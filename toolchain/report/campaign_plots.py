#!/usr/bin/env python3
"""Campaign figures from campaign.csv (incontact campaign): success rate per condition and
variant with 95 % Wilson intervals, and force RMSE per condition as box plots."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    # At k = 0 and k = n the bound is exactly the rate; rounding may put it a bit past.
    return min(p, max(0.0, c - h)), max(p, min(1.0, c + h))


def main(path, out):
    rows = list(csv.DictReader(open(path)))
    variants, conditions = [], []
    for r in rows:
        if r["variant"] not in variants:
            variants.append(r["variant"])
        if r["condition"] not in conditions:
            conditions.append(r["condition"])
    fig, ax = plt.subplots(figsize=(1.2 + 1.3 * len(conditions) * max(1, len(variants)) / 3, 3.6))
    width = 0.8 / max(1, len(variants))
    for j, v in enumerate(variants):
        for i, c in enumerate(conditions):
            s = [int(r["success"]) for r in rows if r["variant"] == v and r["condition"] == c]
            if not s:
                continue
            k, n = sum(s), len(s)
            lo, hi = wilson(k, n)
            x = i + (j - (len(variants) - 1) / 2) * width
            ax.bar(x, k / n, width, color=f"C{j}", label=v if i == 0 else None)
            ax.errorbar(x, k / n, yerr=[[k / n - lo], [hi - k / n]], color="k", capsize=2, lw=0.8)
    ax.set_xticks(range(len(conditions)))
    ax.set_xticklabels(conditions)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (95 % Wilson)")
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "campaign_success.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, len(variants), figsize=(2.4 * len(variants), 3.2), sharey=True, squeeze=False)
    for j, v in enumerate(variants):
        data = [[float(r["force_n"]) for r in rows if r["variant"] == v and r["condition"] == c] for c in conditions]
        axes[0][j].boxplot(data, labels=conditions)
        axes[0][j].set_title(v, fontsize=9)
    axes[0][0].set_ylabel("force RMSE (N)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "campaign_force.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
