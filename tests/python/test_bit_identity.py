# train() and replay() against the `incontact` executable on the same input, bit for bit.
import csv
import subprocess

import numpy as np

import incontact
from conftest import SOURCE, as_array


def test_train_from_arrays_is_the_fixture_model_and_the_clis(cli, button_files, button_demos, tmp_path):
    out = tmp_path / "cli.model"
    subprocess.run([cli, "train", "--demos", str(SOURCE / "fixtures/demos/button"), "--states", "10",
                    "--out", str(out), "--quiet"], check=True, capture_output=True)
    from_dicts = incontact.train(button_demos, states=10)
    from_arrays = incontact.train([as_array(d) for d in button_demos], states=10)
    assert from_dicts.text == out.read_text()
    assert from_arrays.text == from_dicts.text
    assert from_dicts.text == (SOURCE / "fixtures/models/button.model").read_text()
    assert from_dicts.states == 10 and from_dicts.force_dim == 3
    report = from_dicts.training
    assert report["demos"] == 4 and report["chosen"] == 10 and len(report["contact"]) == 3
    saved = tmp_path / "saved.model"
    from_dicts.save(str(saved))
    assert saved.read_bytes() == out.read_bytes()


def test_train_options_reach_the_driver_as_on_the_command_line(cli, tmp_path):
    files = [str(SOURCE / "fixtures/demos/button/demo_01.csv"), str(SOURCE / "fixtures/demos/button/demo_02.csv")]
    out = tmp_path / "cli.model"
    subprocess.run([cli, "train", "--demos", *files, "--states", "auto", "--states-min", "2", "--states-max", "3",
                    "--max-iterations", "5", "--kmax", "1500", "150", "--gamma", "1.5", "--durations", "counted",
                    "--out", str(out), "--quiet"], check=True, capture_output=True)
    from conftest import read_demo
    lines = []
    model = incontact.train([read_demo(f) for f in files], states="auto", states_min=2, states_max=3,
                            max_iterations=5, kmax=[1500, 150], gamma=1.5, durations="counted",
                            progress=lines.append)
    assert model.text == out.read_text()
    assert [c["states"] for c in model.training["candidates"]] == [2, 3]
    assert any(l.startswith("  iteration") for l in lines)
    assert np.array_equal(model.stiffness_max, [1500, 1500, 1500, 150, 150, 150])


def read_steps(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    values = np.array([[float(v) for v in r] for r in rows[1:]])
    return header, values


def test_replay_equals_the_cli_bit_for_bit(cli, button_files, button_demos, button_model, tmp_path):
    # Each option given differs from its default (SkillOptions{}; `incontact replay --help`).
    for options, flags in [({}, []), ({"belief": "ends", "conditioning": "joint", "integrate": "measured",
                                       "conditioning_radius": 2.0, "touch_evidence": 0.05, "contact_clock": "on",
                                       "settle_rate": 2.5},
                                      ["--belief", "ends", "--conditioning", "joint", "--integrate", "measured",
                                       "--conditioning-radius", "2", "--touch-evidence", "0.05", "--contact-clock",
                                       "on", "--settle-rate", "2.5"])]:
        out = tmp_path / "steps.csv"
        subprocess.run([cli, "replay", "--model", str(SOURCE / "fixtures/models/button.model"), "--input",
                        str(button_files[1]), "--out", str(out), *flags], check=True, capture_output=True)
        header, cli_rows = read_steps(out)
        r = incontact.replay(button_model, button_demos[1], **options)
        n = button_model.states
        assert header[1:n + 1] == [f"h_{i}" for i in range(1, n + 1)]
        ours = np.column_stack([button_demos[1]["t"], r["belief"], r["position"], r["orientation"], r["wrench"],
                                r["stiffness"], r["damping"], r["status"].astype(float)])
        assert ours.shape == cli_rows.shape
        assert np.array_equal(ours, cli_rows), np.argwhere(ours != cli_rows)[:5]
        # The step-by-step skill gives the same numbers as replay().
        skill = incontact.Skill(button_model, **options)
        poses = np.column_stack([button_demos[1]["position"], button_demos[1]["quaternion"]])
        skill.reset(poses[0])
        force = button_demos[1]["force"]
        for k in (0, 1, 2):
            s = skill.step(poses[k], force[k])
            assert np.array_equal(s.belief, r["belief"][k]) and np.array_equal(s.stiffness, r["stiffness"][k])
            assert np.array_equal(s.position, r["position"][k]) and s.status == r["status"][k]


def test_export_header_equals_the_clis(cli, button_model, tmp_path):
    ours, theirs = tmp_path / "ours.hpp", tmp_path / "button.hpp"
    subprocess.run([cli, "export", "--model", str(SOURCE / "fixtures/models/button.model"), "--out", str(theirs)],
                   check=True, capture_output=True)
    info = incontact.export_header(button_model, str(ours), name="button")
    assert ours.read_bytes() == theirs.read_bytes()
    assert info == {"scalar": "float", "states": 10, "t_max": 192, "capacity": 192, "force_dim": 3}
