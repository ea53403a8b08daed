"""force_order.py: its non-aligned force RMSE is the experiment's (the golden button press
against the fixture demonstrations gives REPORT.md's figure), and in normalised time a
demonstration slower or faster than the reproduction is scored on its force, not its tempo."""
import glob
import importlib.util
import os

import numpy as np

SOURCE = os.environ["INCONTACT_SOURCE_DIR"]


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SOURCE, "toolchain/report", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


order = load("force_order")
floor = load("demo_floor")


def write(path, force):
    """A trace at rest at the origin with the given force (T, 3), 100 Hz."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("t,x,y,z,qw,qx,qy,qz,fx,fy,fz\n")
        for k, row in enumerate(force):
            f.write(f"{k * 0.01:.2f},0,0,0,1,0,0,0,{row[0]!r},{row[1]!r},{row[2]!r}\n")


def pulse(length, height=20.0):
    """A press along z over the middle tenth of the span, the same shape at any length."""
    s = np.linspace(0, 1, length)
    f = np.zeros((length, 3))
    f[:, 2] = -height * np.clip(1 - np.abs(s - 0.5) / 0.05, 0, None)
    return f


def test_the_non_aligned_figure_is_the_experiments():
    # fixtures/golden/experiments/button/REPORT.md, condition 3, variant default: 6.025 N.
    run = floor.read(os.path.join(SOURCE, "fixtures/golden/experiments/button/3_default.csv"))
    demos = [floor.read(f) for f in sorted(glob.glob(os.path.join(SOURCE, "fixtures/demos/button/demo_*.csv")))]
    assert round(order.force_rmse(run, demos, aligned=False), 3) == 6.025


def test_normalised_stretches_a_demonstration_onto_the_length():
    p = np.array([[0.0, 0, 0], [2, 0, 0], [4, 0, 0]])
    q = np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 1, 0, 0]])
    f = np.array([[0.0, 0, -10], [0, 0, -20], [0, 0, 0]])
    p5, q5, f5 = floor.normalised((p, q, f), 5)
    assert np.allclose(p5[:, 0], [0, 1, 2, 3, 4]) and np.allclose(f5[:, 2], [-10, -15, -20, -10, 0])
    assert np.allclose(np.linalg.norm(q5, axis=1), 1) and np.allclose(q5[1], [np.sqrt(0.5), np.sqrt(0.5), 0, 0])


def test_a_press_at_another_tempo_is_out_of_order_only_non_aligned(tmp_path, capsys):
    # Demonstrations of 100 and 160 samples, reproductions of 130: the press of condition 3 falls
    # between theirs (no overlap), so non-aligned it scores worse than condition 1's no press.
    seed = tmp_path / "s1"
    write(str(seed / "demos/demo_01.csv"), pulse(100))
    write(str(seed / "demos/demo_02.csv"), pulse(160))
    for condition, height in (("1", 0.0), ("2", 10.0), ("3", 20.0)):
        write(str(seed / f"exp/traces/{condition}_default.csv"), pulse(130, height))
    demos = [floor.read(str(seed / f"demos/demo_0{k}.csv")) for k in (1, 2)]
    runs = {c: floor.read(str(seed / f"exp/traces/{c}_default.csv")) for c in ("1", "2", "3")}
    raw = {c: order.force_rmse(runs[c], demos, aligned=False) for c in runs}
    aligned = {c: order.force_rmse(runs[c], demos, aligned=True) for c in runs}
    assert raw["3"] > raw["1"] and not order.in_order(raw)
    assert order.in_order(aligned) and aligned["3"] < 0.1 * aligned["1"]
    assert order.main([str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "non-aligned: 3 < 2 < 1 in 0/1 seeds" in out and "normalised: 3 < 2 < 1 in 1/1 seeds" in out
    os.remove(seed / "exp/traces/2_default.csv")
    assert order.main([str(tmp_path)]) == 1
    assert order.main([str(tmp_path), "paper"]) == 1
