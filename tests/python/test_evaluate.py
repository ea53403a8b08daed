# `incontact evaluate` and incontact.evaluate() on three button demonstrations (2 states, the
# skill's options passed through): the same CSV bit for bit, the figure of the plot script, and
# the series against the figures they make.
import subprocess

import numpy as np

import incontact
from conftest import SOURCE, as_array


def test_the_cli_and_the_module_evaluate_alike_and_plot(cli, button_files, button_demos, tmp_path):
    files = [str(f) for f in button_files[:3]]
    out = tmp_path / "evaluation"
    run = subprocess.run([cli, "evaluate", "--demos", *files, "--states", "2", "--quiet", "--measured-contact", "on",
                          "--out", str(out), "--plots", str(SOURCE / "toolchain/report/evaluate_plots.py")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "folds with f* below the normalised-time baseline" in run.stdout
    csv_text = (out / "evaluation.csv").read_text()
    assert csv_text.count("\n") == 5  # header, 3 folds, mean
    png = (out / "evaluation.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 20000
    assert (out / "models" / "fold_3.model").read_text().find("\nincontact-model 1\n") > 0

    r = incontact.evaluate(files, states=2, measured_contact="on")
    assert r["csv"] == csv_text
    assert r["table"] in run.stdout
    folds = r["folds"]
    assert [f["demo"] for f in folds] == files
    from_arrays = incontact.evaluate([as_array(d) for d in button_demos[:3]], states=2, measured_contact="on")
    for a, b in zip(folds, from_arrays["folds"]):
        assert a["model"].text == b["model"].text
        assert a["force_rmse"] == b["force_rmse"] and a["believed_exit"] == b["believed_exit"]

    for f in folds:
        t, measured, command = f["time"], f["measured"], f["command"]
        assert t.shape == (f["steps"],) and command.shape == (f["steps"], 3)
        assert f["belief"].shape == (f["steps"], f["states"]) == (f["steps"], 2)
        assert np.allclose(f["belief"].sum(axis=1), 1)
        rmse = lambda x: np.sqrt(np.mean(np.sum((x - measured) ** 2, axis=1)))
        assert np.isclose(f["force_rmse"], rmse(command), rtol=1e-12)
        assert np.isclose(f["elapsed_rmse"], rmse(f["elapsed"]), rtol=1e-12)
        assert np.isclose(f["normalised_rmse"], rmse(f["normalised"]), rtol=1e-12)
        assert np.isclose(f["state_mean_rmse"], rmse(f["state_mean"]), rtol=1e-12)
        means = f["model"].mean[:, 14:17]
        assert np.allclose(f["state_mean"], f["belief"] @ means, rtol=0, atol=1e-9)
        assert np.isclose(f["peak_command"], np.linalg.norm(command, axis=1).max(), rtol=1e-12)
        contact = np.linalg.norm(measured, axis=1) > 5
        assert f["measured_entry"] == t[np.argmax(contact)]
        believed = f["contact_belief"] > 0.5
        assert f["believed_entry"] == t[np.argmax(believed)]
        assert f["contact_states"] and all(1 <= s <= 2 for s in f["contact_states"])
    assert np.isclose(r["mean"]["force_rmse"], np.mean([f["force_rmse"] for f in folds]), rtol=1e-15)


def test_evaluate_names_bad_options_and_input(button_files):
    import pytest
    files = [str(f) for f in button_files[:2]]
    with pytest.raises(TypeError, match="unknown option 'speed'"):
        incontact.evaluate(files, states=2, speed=3)
    with pytest.raises(ValueError, match="belief takes ends or occupancy"):
        incontact.evaluate(files, states=2, belief="maybe")
    with pytest.raises(ValueError, match="at least 2 demonstrations, got 1"):
        incontact.evaluate(button_files[:1], states=2)  # a pathlib.Path is a path too
    with pytest.raises(TypeError, match="paths or arrays, not both"):
        incontact.evaluate([files[0], np.zeros((3, 11))], states=2)
