#!/usr/bin/env python3
"""Train a skill on the button demonstrations, replay one of them, and plot what the skill
does: the belief over the HSMM states (Racca et al., IROS 2016, eq. 8), the commanded
stiffness (eq. 20) and the commanded against the demonstrated force (eq. 11).

    PYTHONPATH=build/golden/python python3 docs/examples/inspect_skill.py [figure.png]

(docs/python.md). Writes inspect_skill.png in the current folder unless told otherwise.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import incontact

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEMOS = ROOT / "fixtures" / "demos" / "button"


def read_demo(path):
    """A demonstration CSV (docs/demo-format.md) as the dict train() takes."""
    values = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {"t": values[:, 0], "position": values[:, 1:4], "quaternion": values[:, 4:8], "force": values[:, 8:11]}


def main(out):
    demos = [read_demo(p) for p in sorted(DEMOS.glob("*.csv"))]
    model = incontact.train(demos, states=10, progress=lambda line: None)
    print(f"trained {model.states} states on {len(demos)} demonstrations, t_max {model.t_max}")
    print("eta (probability of contact, fz) per state:", np.round(model.contact_probability[2], 3))

    demo = demos[0]
    steps = incontact.replay(model, demo)
    t = demo["t"]

    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    axes[0].stackplot(t, steps["belief"].T, labels=[f"state {i + 1}" for i in range(model.states)])
    axes[0].set_ylabel("belief h_i (eq. 8)")
    axes[0].set_ylim(0, 1)
    axes[0].legend(loc="upper right", ncol=5, fontsize="small")
    for k, name in enumerate(["x", "y", "z"]):
        axes[1].plot(t, steps["stiffness"][:, k], label=f"k_{name}")
    axes[1].set_ylabel("stiffness, N/m (eq. 20)")
    axes[1].legend(loc="lower left")
    axes[2].plot(t, demo["force"][:, 2], label="demonstrated f_z")
    axes[2].plot(t, steps["wrench"][:, 2], label="commanded f*_z (eq. 11)")
    axes[2].set_ylabel("force, N")
    axes[2].set_xlabel("time, s")
    axes[2].legend(loc="lower left")
    fig.suptitle("button skill replayed on demonstration 1")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "inspect_skill.png")
