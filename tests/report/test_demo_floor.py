"""demo_floor.py: its RMSE is the experiment's (the golden handle reproduction against the
fixture demonstrations gives REPORT.md's figures), and the floor of a set is that RMSE with a
demonstration in the reproduction's place."""
import glob
import importlib.util
import os
import shutil

import numpy as np

SOURCE = os.environ["INCONTACT_SOURCE_DIR"]
SCRIPT = os.path.join(SOURCE, "toolchain/report/demo_floor.py")
spec = importlib.util.spec_from_file_location("demo_floor", SCRIPT)
floor = importlib.util.module_from_spec(spec)
spec.loader.exec_module(floor)

HANDLE_DEMOS = sorted(glob.glob(os.path.join(SOURCE, "fixtures/demos/handle/demo_*.csv")))


def test_the_rmse_is_the_experiments():
    # fixtures/golden/experiments/handle/REPORT.md, variant default: 0.0106 m, 4.040 deg, 3.257 N.
    run = floor.read(os.path.join(SOURCE, "fixtures/golden/experiments/handle/handle_default.csv"))
    e = floor.reproduction_errors(run, [floor.read(f) for f in HANDLE_DEMOS])
    assert round(e[0], 4) == 0.0106 and round(e[1], 3) == 4.040 and round(e[2], 3) == 3.257, e


def test_the_floor_scores_each_demonstration_against_the_others():
    demos = [floor.read(f) for f in HANDLE_DEMOS[:4]]
    best, median = floor.floor(demos)
    scores = [np.mean([floor.errors(demos[k], demos[d]) for d in range(4) if d != k], 0) for k in range(4)]
    assert np.array_equal(best, np.min(scores, 0)) and np.array_equal(median, np.median(scores, 0))
    assert np.all(best > 0) and np.all(best <= median)


def test_a_set_of_copies_has_no_floor_and_the_command_prints_the_medians(tmp_path, capsys):
    for k in (1, 2, 3):
        shutil.copy(HANDLE_DEMOS[0], tmp_path / f"demo_0{k}.csv")
    best, median = floor.floor([floor.read(str(tmp_path / f"demo_0{k}.csv")) for k in (1, 2, 3)])
    assert np.all(best == 0) and np.all(median == 0)
    assert floor.main([str(tmp_path), os.path.dirname(HANDLE_DEMOS[0])]) == 0
    assert "median over 2 sets: best" in capsys.readouterr().out
    assert floor.main([str(tmp_path / "none")]) == 1
