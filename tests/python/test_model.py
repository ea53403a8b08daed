# Model fields as read-only numpy views of the loaded model (docs/model-format.md).
import numpy as np
import pytest

import incontact
from conftest import SOURCE


def numbers(text, key):
    return [[float(v) for v in line.split()[1:]] for line in text.splitlines() if line.split()[:1] == [key]]


def test_fields_are_the_files_numbers(button_model):
    m, text = button_model, button_model.text
    assert (m.states, m.force_dim, m.obs_dim, m.t_max, m.period) == (10, 3, 17, 192, 0.01)
    assert np.array_equal(m.initial, numbers(text, "initial")[0])
    assert np.array_equal(m.transition, numbers(text, "transition"))  # row j: a_j.
    assert np.array_equal(m.duration_mean, numbers(text, "duration_mean")[0])
    assert np.array_equal(m.duration_variance, numbers(text, "duration_variance")[0])
    assert np.array_equal(m.mean, numbers(text, "mean"))
    assert m.covariance.shape == (10, 17, 17)
    assert np.array_equal(m.covariance.reshape(170, 17), numbers(text, "covariance"))
    assert np.array_equal(m.stiffness_max, [2000, 2000, 2000, 200, 200, 200])
    assert m.contact.shape == (3, 4) and m.contact_probability.shape == (3, 10)
    assert np.all((m.contact_probability >= 0) & (m.contact_probability <= 1))
    assert m.training is None and m.name.endswith("button.model")


def test_views_are_read_only_and_keep_the_model_alive():
    m = incontact.load_model(str(SOURCE / "fixtures/models/button.model"))
    mean = m.mean
    with pytest.raises(ValueError, match="read-only"):
        mean[0, 0] = 1.0
    expected = mean.copy()
    del m
    assert np.array_equal(mean, expected)


def test_the_skill_runs_a_press(button_model, button_demos):
    d = button_demos[0]
    r = incontact.replay(button_model, d)
    assert r["status"].dtype == np.uint8 and r["belief"].shape == (len(d["t"]), 10)
    assert np.allclose(r["belief"].sum(axis=1), 1.0)
    # Pressing: the commanded force points down and the vertical stiffness drops in contact.
    assert r["wrench"][:, 2].min() < -1.0
    assert r["stiffness"][:, 2].min() < 0.5 * r["stiffness"][0, 2]
    assert np.argmax(r["belief"][-1]) == 9


def test_the_force_is_the_wrench_without_the_injected_damping(button_model, button_demos):
    d = button_demos[0]
    plain = incontact.replay(button_model, d, contact_damping_mass=0)
    damped = incontact.replay(button_model, d)
    # The damping acts on the wrench only: f* is the same, and without it the wrench is f*.
    assert np.array_equal(plain["force"], damped["force"]) and np.array_equal(plain["force"], plain["wrench"])
    assert np.abs(damped["wrench"] - damped["force"]).max() > 0.1
    skill = incontact.Skill(button_model)
    pose = np.concatenate([d["position"][0], d["quaternion"][0]])
    skill.reset(pose)
    step = skill.step(pose, np.concatenate([d["force"][0], np.zeros(3)]))
    assert np.array_equal(step.force, damped["force"][0])


def test_the_option_tables_are_the_command_lines():
    assert list(incontact.skill_options()) == ["paper", "belief", "conditioning", "initial_segment", "stiffness_law",
                                               "integrate", "regression_orientation", "conditioning_radius", "force_gain",
                                               "touch_evidence", "evidence_weight", "measured_contact", "full_touch_force", "signed_contact_gate",
                                               "gate_to_free_means", "contact_clock", "release_clock", "approach_clock",
                                               "release_rate", "touch_wait_fraction", "hold_contact_axes", "follow_released_axes", "mask_pushed_axes",
                                               "contact_damping_mass", "damp_relative_to_regression",
                                               "settle_rate", "settle_speed"]
    train = incontact.train_options()
    assert "covariance_prior_relative" in train and train["gamma"].endswith("eq. 3 (G in (0, 2]; default 2)")
