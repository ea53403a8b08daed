# Training and long replays release the GIL (another Python thread runs before they return);
# repeated calls leave no references or memory behind.
import gc
import sys
import threading
import tracemalloc

import numpy as np

import incontact


def seen_beside(work):
    """Runs work() and returns (its result, what another thread saw when it ran: (work started,
    work returned)). The switch interval made huge, a thread waiting for the GIL gets it only
    when the running thread lets go of it: the other thread runs before work() has returned
    only if work() releases the GIL, whatever the machine's speed or load."""
    state = {"started": False, "returned": False, "seen": None}
    go = threading.Event()

    def other():
        go.wait()
        state["seen"] = (state["started"], state["returned"])

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        thread = threading.Thread(target=other)
        thread.start()
        state["started"] = True
        go.set()
        result = work()
        state["returned"] = True
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    return result, state["seen"]


def test_the_check_sees_a_held_gil():
    # Pure Python holds the GIL: the other thread runs only once the work has returned.
    _, seen = seen_beside(lambda: sum(i * i for i in range(200_000)))
    assert seen == (True, True)


def test_training_releases_the_gil(button_demos):
    model, seen = seen_beside(lambda: incontact.train(button_demos[:2], states=4, max_iterations=20))
    assert model.states == 4
    assert seen == (True, False)


def test_a_long_replay_releases_the_gil(button_model):
    rows = 200_000
    poses = np.tile([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0], (rows, 1))
    poses[:, 2] -= np.linspace(0, 0.01, rows)
    out, seen = seen_beside(lambda: incontact.replay(button_model, poses))
    assert out["belief"].shape == (rows, 10)
    assert seen == (True, False)


def assert_no_growth(run, times, watched):
    """run(times) leaves the reference counts of `watched`, the number of live objects and the
    traced memory as they were after a warm-up."""
    run(times // 100)
    gc.collect()
    counts = [sys.getrefcount(w) for w in watched]
    objects = len(gc.get_objects())
    tracemalloc.start()
    first, _ = tracemalloc.get_traced_memory()
    run(times)
    gc.collect()
    last, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert [sys.getrefcount(w) for w in watched] == counts
    assert len(gc.get_objects()) <= objects + 10
    assert last - first < 10_000, f"{last - first} bytes more after {times} runs"


def test_ten_thousand_steps_leave_no_references_or_memory(button_model):
    skill = incontact.Skill(button_model)
    pose = np.array([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0])
    skill.reset(pose)

    def run(steps):
        for _ in range(steps):
            s = skill.step(pose)
            s.belief, s.position, s.orientation, s.wrench, s.stiffness, s.damping, s.status

    assert_no_growth(run, 10_000, [skill, pose, button_model])


def test_repeated_replays_views_and_errors_leave_no_references(button_model):
    poses = np.tile([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0], (50, 1))
    bad = poses.copy()
    bad[3, 0] = np.nan

    def run(times):
        for _ in range(times):
            incontact.replay(button_model, poses)
            button_model.covariance, button_model.mean, button_model.transition
            try:
                incontact.replay(button_model, bad)
            except ValueError:
                pass

    assert_no_growth(run, 1000, [button_model, poses, bad])
