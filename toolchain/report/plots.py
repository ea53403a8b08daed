#!/usr/bin/python3
"""Figures of `incontact experiment` in the style of the paper's Fig. 3-8 (docs/experiments.md).

Run with Debian's /usr/bin/python3 (matplotlib). Reads the experiment's output folder
(traces/*.csv, the model file) and the demonstrations; writes PNG files next to REPORT.md.
"""
import argparse
import csv
import glob
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEMO_STYLE = dict(color="0.6", lw=0.8)
AXES = ["x", "y", "z"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    cols = {name: [] for name in header}
    for row in rows[1:]:
        for name, value in zip(header, row):
            cols[name].append(float(value))
    return cols


def read_model(path):
    """The fields the figures need: the contact mixture (eq. 15-17) and eta (eq. 19)."""
    contact, eta = [], []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if not line:
                continue
            if line[0] == "contact":
                contact.append([float(v) for v in line[1:5]])
            elif line[0] == "contact_probability":
                eta.append([float(v) for v in line[1:]])
    return contact, eta


def time_of(cols):
    n = len(cols["x"])
    return [k * 0.01 for k in range(n)] if "t" not in cols else cols["t"]


def fig3(demos, model, out):
    contact, eta = read_model(model)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for j, ax in enumerate(axes):
        values = [abs(v) for d in demos for v in d["f" + AXES[j]]]
        phi, lam, mu, sigma = contact[j]
        top = max(max(values), mu + 4 * sigma, 1e-3)
        ax.hist(values, bins=60, range=(0, top), density=True, color="0.8", label="|f| of the demonstrations")
        xs = [top * i / 400 for i in range(401)]
        nc = [(1 - phi) * lam * math.exp(-lam * x) for x in xs]
        c = [phi * math.exp(-0.5 * ((x - mu) / sigma) ** 2) / (sigma * math.sqrt(2 * math.pi)) for x in xs]
        ax.plot(xs, [a + b for a, b in zip(nc, c)], "k", lw=1.2, label="mixture (eq. 17)")
        ax.plot(xs, nc, "b--", lw=0.9, label="(1-phi) P(F|NC) (eq. 15)")
        ax.plot(xs, c, "r--", lw=0.9, label="phi P(F|C) (eq. 16)")
        ax.set_yscale("log")
        ax.set_ylim(1e-4, None)
        ax.set_xlabel("|f_%s| (N)" % AXES[j])
        ax.set_title("axis %s: phi %.2f, mu %.1f N" % (AXES[j], phi, mu))
        ax2 = ax.twinx()
        post = [b / (a + b) if a + b > 0 else 0.0 for a, b in zip(nc, c)]
        ax2.plot(xs, post, "g", lw=1.5, label="P(C|F) (eq. 18)")
        ax2.set_ylim(-0.02, 1.02)
        if j == 2:
            ax2.set_ylabel("P(C | F)", color="g")
        if j == 0:
            ax.set_ylabel("density")
            h1, l1 = ax.get_legend_handles_labels()
            h2, l2 = ax2.get_legend_handles_labels()
            ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper right")
    fig.suptitle("Contact model per force axis (style of the paper's Fig. 3)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_contact_model.png"), dpi=110)
    plt.close(fig)


def fig45(demos, trace, out, title):
    t = trace["t"]
    fig, axes = plt.subplots(3, 3, figsize=(12, 8), sharex=True)
    rows = [("%s", "c%s", ["x", "y", "z"], "m"), ("q%s", "cq%s", ["x", "y", "z"], ""), ("f%s", "cf%s", ["x", "y", "z"], "N")]
    for r, (measured, commanded, names, unit) in enumerate(rows):
        for c, n in enumerate(names):
            ax = axes[r][c]
            key = measured % n
            for i, d in enumerate(demos):
                ax.plot(time_of(d), d[key], label="demonstrations" if i == 0 else None, **DEMO_STYLE)
            ax.plot(t, trace[commanded % n], "r--", lw=1.0, label="commanded")
            ax.plot(t, trace[key], "b", lw=1.2, label="reproduction (measured)")
            ax.set_ylabel("%s %s" % (key, ("(%s)" % unit) if unit else ""))
            if r == 2:
                ax.set_xlabel("t (s)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig45_reproduction.png"), dpi=100)
    plt.close(fig)


def fig6(trace, out, title):
    t = trace["t"]
    hs = sorted([k for k in trace if k.startswith("h") and k[1:].isdigit()], key=lambda k: int(k[1:]))
    fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
    cmap = plt.get_cmap("tab20")
    for i, k in enumerate(hs):
        axes[0].plot(t, trace[k], color=cmap(i % 20), lw=1.0, label="h%d" % (i + 1))
    axes[0].set_ylabel("belief h_i")
    axes[0].legend(fontsize=6, ncol=min(len(hs), 8), loc="upper right")
    for n, style in zip(["kx", "ky", "kz"], ["r", "g", "b"]):
        axes[1].plot(t, trace[n], style, lw=1.2, label=n)
    axes[1].set_ylabel("stiffness (N/m)")
    axes[1].legend(fontsize=7)
    for n, style in zip(["fx", "fy", "fz"], ["r", "g", "b"]):
        axes[2].plot(t, trace[n], style, lw=1.0, label=n + " measured")
        axes[2].plot(t, trace["c" + n], style + "--", lw=0.8, label=n + " commanded")
    axes[2].set_ylabel("force (N)")
    axes[2].set_xlabel("t (s)")
    axes[2].legend(fontsize=7, ncol=3)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_stiffness.png"), dpi=100)
    plt.close(fig)


def force_z_figure(demos, traces, labels, out, name, title):
    fig, axes = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for i, d in enumerate(demos):
        axes[0].plot(time_of(d), d["fz"], label="demonstrations" if i == 0 else None, **DEMO_STYLE)
    colors = ["tab:orange", "tab:purple", "tab:blue", "tab:green", "tab:red"]
    for (trace, label), color in zip(zip(traces, labels), colors):
        axes[0].plot(trace["t"], trace["fz"], color=color, lw=1.2, label=label)
        axes[1].plot(trace["t"], [1e3 * v for v in trace["button_travel"]], color=color, lw=1.2, label=label)
    axes[0].set_ylabel("tool-z force f_z (N)")
    axes[0].legend(fontsize=8)
    axes[1].axhline(2.5, color="k", lw=0.6, ls=":")
    axes[1].text(0.0, 2.6, "click 2.5 mm", fontsize=7)
    axes[1].set_ylabel("button travel (mm)")
    axes[1].set_xlabel("t (s)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=100)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scene", choices=["button", "handle"], required=True)
    p.add_argument("--demos", required=True)
    p.add_argument("--model", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--variant", default="commanded", help="which variant's traces to plot (default commanded)")
    a = p.parse_args()
    demos = [read_csv(f) for f in sorted(glob.glob(os.path.join(a.demos, "*.csv")))]
    trace = lambda c: read_csv(os.path.join(a.out, "traces", "%s_%s.csv" % (c, a.variant)))  # noqa: E731
    v = " [variant %s]" % a.variant
    fig3(demos, a.model, a.out)
    if a.scene == "button":
        t3 = trace("3")
        fig45(demos, t3, a.out, "Button, condition 3: reproduction against the demonstrations (style of Fig. 4-5)" + v)
        fig6(t3, a.out, "Button, condition 3: belief, commanded stiffness (eq. 20) and force (style of Fig. 6)" + v)
        force_z_figure(demos, [trace("1"), trace("2"), t3],
                       ["1: pose only, constant k", "2: pose + force, constant k", "3: pose + force + stiffness"],
                       a.out, "fig7_conditions.png", "Button: tool-z force under conditions 1-3 (style of Fig. 7)" + v)
        force_z_figure(demos, [t3, trace("4a"), trace("4b")],
                       ["3: nominal button", "4a: button 2 cm lower", "4b: button 2 cm higher"],
                       a.out, "fig8_displaced.png", "Button displaced: tool-z force (style of Fig. 8)" + v)
    else:
        th = trace("handle")
        fig45(demos, th, a.out, "Handle: reproduction against the demonstrations (style of Fig. 4-5)" + v)
        fig6(th, a.out, "Handle: belief, commanded stiffness (eq. 20) and force (style of Fig. 6)" + v)


if __name__ == "__main__":
    main()
