# Bad input gives a Python exception with a message (demonstration, row, column), never a crash.
import numpy as np
import pytest

import incontact
from conftest import SOURCE, as_array


def short_demo(rows=40):
    """A valid 100 Hz demonstration, pressing down midway."""
    t = np.arange(rows) * 0.01
    position = np.column_stack([0.5 + 0.001 * np.arange(rows), np.zeros(rows), np.full(rows, 0.25)])
    quaternion = np.tile([1.0, 0.0, 0.0, 0.0], (rows, 1))
    force = np.zeros((rows, 3))
    force[rows // 2:, 2] = -5.0
    return {"t": t, "position": position, "quaternion": quaternion, "force": force}


def train_error(demos, exception=ValueError, **kwargs):
    with pytest.raises(exception) as e:
        incontact.train(demos, **kwargs)
    return str(e.value)


def test_the_short_demonstrations_train():
    model = incontact.train([short_demo(), short_demo()], states=2, max_iterations=3)
    assert model.states == 2


def test_wrong_shapes_name_the_demonstration_and_the_field():
    d = short_demo()
    d["position"] = d["position"][:, :2]
    assert train_error([short_demo(), d], states=2) == "demonstration 1: field position: shape (40, 2), expected (40, 3)"
    d = short_demo()
    d["quaternion"] = d["quaternion"][:-1]
    assert train_error([d], states=2) == "demonstration 0: field quaternion: shape (39, 4), expected (40, 4)"
    assert "demonstration 0 (t, x, y, z, qw" in train_error([as_array(short_demo())[:, :10]], states=2)
    assert "shape (40,), expected (40, 11)" in train_error([np.zeros(40)], states=2)
    d = short_demo()
    d["t"] = d["t"].reshape(4, 10)
    assert train_error([d], states=2).startswith("demonstration 0: field t: shape (4, 10)")


def test_missing_unknown_and_mixed_fields():
    d = short_demo()
    del d["force"]
    assert train_error([d], states=2) == "demonstration 0: missing field 'force'"
    d = short_demo()
    d["speed"] = d["t"]
    assert train_error([d], states=2).startswith("demonstration 0: unknown field 'speed'")
    d = short_demo()
    d["torque"] = np.zeros((40, 3))
    assert train_error([short_demo(), d], states=2) == \
        "demonstration 1: has a torque field, the first demonstration has none"


def test_wrong_dtypes_are_type_errors():
    d = short_demo()
    d["force"] = d["force"].astype(complex)
    assert "field force: dtype complex128 is not a real number type" in train_error([d], TypeError, states=2)
    d = short_demo()
    d["t"] = np.array([str(v) for v in d["t"]])
    assert "field t: dtype <U" in train_error([d], TypeError, states=2)
    d = short_demo()
    d["position"] = "not an array"
    assert "field position: expected a numpy array, not str" in train_error([d], TypeError, states=2)
    assert "expected a list" in train_error(as_array(short_demo()), TypeError, states=2)


def test_nan_infinity_and_range_name_the_row_and_column():
    d = short_demo()
    d["force"][7, 1] = np.nan
    assert train_error([d], states=2) == "demonstration 0: row 7: column fy: NaN or infinite value 'nan'"
    d = short_demo()
    d["position"][3, 2] = np.inf
    assert train_error([short_demo(), d], states=2) == "demonstration 1: row 3: column z: NaN or infinite value 'inf'"
    d = short_demo()
    d["position"][5, 0] = 1e13
    assert train_error([d], states=2) == \
        "demonstration 0: row 5: column x: value '10000000000000' out of range (|v| <= 1e+12)"


def test_non_unit_quaternion_time_and_period():
    d = short_demo()
    d["quaternion"][9] = [0.9, 0.0, 0.0, 0.0]
    assert train_error([d], states=2) == \
        "demonstration 0: row 9: column qw: quaternion norm 0.9 is not 1 (tolerance 0.001)"
    d = short_demo()
    d["t"][4] = d["t"][3]
    assert train_error([d], states=2) == "demonstration 0: row 4: column t: time 0.03 does not increase (previous 0.03)"
    d = short_demo()
    d["t"] = d["t"] * 2
    assert train_error([short_demo(), d], states=2) == \
        "demonstration 1: row 1: column t: period 0.02 s differs from 0.01 s of the first demonstration"


def test_empty_short_and_too_many_demonstrations():
    d = {k: v[:0] for k, v in short_demo().items()}
    assert train_error([d], states=2) == "demonstration 0: empty (no rows)"
    assert train_error([np.zeros((0, 11))], states=2) == "demonstration 0: empty (no rows)"
    assert train_error([as_array(short_demo(1))], states=2) == "demonstration 0: row 0: 1 samples, at least 2 needed"
    assert train_error([short_demo(12)], states=5) == \
        "demonstration 0: row 11: column t: demonstration has 12 samples, fewer than 3 per state for 5 states"
    assert train_error([], states=2) == "no demonstrations"
    assert train_error([short_demo()] * 33, states=2) == "more than 32 demonstrations"


def test_bad_states_and_options():
    assert train_error([short_demo()], states=21) == "states takes 1..20 or auto"
    assert train_error([short_demo()], states="many") == "states takes 1..20 or auto"
    assert "states: expected an int" in train_error([short_demo()], TypeError, states=2.5)
    assert "unknown training option 'speed'" in train_error([short_demo()], TypeError, states=2, speed=3)
    assert train_error([short_demo()], states=2, gamma=3) == "gamma must be in (0, 2]"
    assert train_error([short_demo()], states=2, kmin=[1, 2, 3]) == "kmin takes 1, 2 (linear angular) or 6 values"
    assert train_error([short_demo()], states=2, kmin=5000) == "need 0 <= kmin <= kmax on every axis"
    assert train_error([short_demo()], states=2, durations="guess") == "durations takes em or counted"
    assert train_error([short_demo()], states=2, max_iterations="x") == "max_iterations: 'x' is not an integer"
    assert train_error([short_demo()], states="auto", states_min=4, states_max=3) == \
        "need 1 <= states-min <= states-max <= 20"


def test_a_failing_progress_callback_raises_its_exception():
    def progress(line):
        raise KeyError("stop")
    with pytest.raises(KeyError):
        incontact.train([short_demo()], states=2, max_iterations=2, progress=progress)
    assert "expected a callable" in train_error([short_demo()], TypeError, states=2, progress=3)


def test_bad_poses_for_the_skill(button_model):
    skill = incontact.Skill(button_model)
    pose = np.array([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"step\(\) before reset\(\)"):
        skill.step(pose)
    for bad, message in [(pose[:6], r"shape \(6,\), expected \(7,\)"),
                         (np.array([*pose[:3], np.nan, 0, 0, 0]), "column qw: NaN or infinite value"),
                         (np.array([*pose[:3], 0.5, 0, 0, 0]), "quaternion norm 0.5 is not 1"),
                         (pose.reshape(7, 1), r"shape \(7, 1\)")]:
        with pytest.raises(ValueError, match=message):
            skill.reset(bad)
    with pytest.raises(TypeError, match="dtype object"):
        skill.reset(np.array([None] * 7))
    skill.reset(pose)
    assert skill.step(pose.astype(np.float32)).status in (0, incontact.STATUS_BELIEF_HELD)
    with pytest.raises(ValueError, match="column x: NaN"):
        skill.step(np.array([np.nan, *pose[1:]]))


def test_bad_poses_for_replay(button_model):
    poses = np.tile([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0], (20, 1))
    bad = poses.copy()
    bad[13, 5] = np.inf
    with pytest.raises(ValueError, match="poses: row 13: column qy: NaN or infinite value"):
        incontact.replay(button_model, bad)
    bad = poses.copy()
    bad[2, 3:] = [2.0, 0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match=r"poses: row 2: column qw: quaternion norm 2 is not 1 \(tolerance 0.001\)"):
        incontact.replay(button_model, bad)
    with pytest.raises(ValueError, match="poses: empty"):
        incontact.replay(button_model, poses[:0])
    with pytest.raises(ValueError, match=r"shape \(20, 6\), expected \(20, 7\)"):
        incontact.replay(button_model, poses[:, :6])
    with pytest.raises(ValueError, match="poses: missing field 'quaternion'"):
        incontact.replay(button_model, {"position": poses[:, :3]})


def test_bad_skill_options(button_model):
    with pytest.raises(ValueError, match="^belief takes ends or occupancy$"):
        incontact.Skill(button_model, belief="maybe")
    with pytest.raises(ValueError, match=r"^conditioning_radius: -1 is out of range \[0, inf\) sd$"):
        incontact.replay(button_model, np.tile([0.55, 0, 0.255, 1.0, 0, 0, 0], (3, 1)), conditioning_radius=-1)
    with pytest.raises(ValueError, match=r"^settle_rate: -1 is out of range \[0, 100\] 1/s$"):
        incontact.Skill(button_model, settle_rate=-1)
    with pytest.raises(TypeError, match="unknown skill option 'beleif'"):
        incontact.Skill(button_model, beleif="ends")


def test_bad_model_files_and_shapes(tmp_path):
    with pytest.raises(ValueError, match="none.model: cannot open"):
        incontact.load_model(str(tmp_path / "none.model"))
    text = (SOURCE / "fixtures/models/synthetic_press.model").read_text()
    with pytest.raises(ValueError, match=r"bad: line \d+: field 'period': invalid model: period is not positive"):
        incontact.Model.from_text("bad", "\n".join("period -1" if l.startswith("period ") else l
                                                   for l in text.splitlines()) + "\n")
    with pytest.raises(ValueError, match="model has 21 states and force dimension 3; this build supports 1..20"):
        incontact.Model.from_text("big", text.replace("\nstates 4\n", "\nstates 21\n"))
    with pytest.raises(ValueError, match="cannot write"):
        incontact.Model.from_text("ok", text).save(str(tmp_path / "no" / "such" / "dir.model"))
    with pytest.raises(ValueError, match="is not a C\\+\\+ identifier"):
        incontact.export_header(incontact.Model.from_text("ok", text), str(tmp_path / "x.hpp"), name="1x")
