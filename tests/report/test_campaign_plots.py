"""campaign_plots.py over synthetic campaign.csv files of 1, 3, 10 and 20 seeds with every
success count 0..n: the Wilson interval holds the rate, both figures are written."""
import csv
import importlib.util
import os

import pytest

SCRIPT = os.path.join(os.environ["INCONTACT_SOURCE_DIR"], "toolchain/report/campaign_plots.py")
spec = importlib.util.spec_from_file_location("campaign_plots", SCRIPT)
plots = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plots)


@pytest.mark.parametrize("n", range(1, 21))
def test_the_interval_holds_the_rate(n):
    for k in range(n + 1):
        lo, hi = plots.wilson(k, n)
        assert 0 <= lo <= k / n <= hi <= 1, (k, n, lo, hi)


def test_the_interval_is_wilsons():
    # 19/20: the score interval [0.7639, 0.9911] (Wilson 1927, z = 1.96).
    lo, hi = plots.wilson(19, 20)
    assert lo == pytest.approx(0.7639, abs=1e-4) and hi == pytest.approx(0.9911, abs=1e-4)


@pytest.mark.parametrize("seeds", [1, 3, 10, 20])
def test_plots_for_any_count_of_seeds(tmp_path, seeds):
    # Two variants, conditions with every success count from none to all seeds.
    conditions = [f"c{k}" for k in range(seeds + 1)]
    path = tmp_path / "campaign.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["seed", "variant", "condition", "success", "force_n"])
        for variant in ("default", "paper"):
            for k, c in enumerate(conditions):
                for s in range(seeds):
                    w.writerow([s + 1, variant, c, int(s < k), 1.0 + 0.1 * s])
    plots.main(str(path), str(tmp_path))
    for name in ("campaign_success.png", "campaign_force.png"):
        assert (tmp_path / name).stat().st_size > 1000
