# Training and long replays release the GIL (another Python thread makes progress meanwhile);
# repeated calls leave no references or memory behind.
import gc
import sys
import threading
import time
import tracemalloc

import numpy as np

import incontact


class Counter(threading.Thread):
    """Counts in Python while `work` runs in the main thread: with the GIL held throughout, it
    would barely run (the interpreter's switch interval is 5 ms, a call of seconds never yields)."""

    def __init__(self):
        super().__init__(daemon=True)
        self.count = 0
        self.stop = False

    def run(self):
        while not self.stop:
            self.count += 1


def count_during(work, least=0.3, most=50):
    """Runs `work` until it has run `least` seconds in all (at most `most` times), so that the
    comparison below never depends on how fast one call is on this machine."""
    counter = Counter()
    counter.start()
    time.sleep(0.05)
    during, seconds = 0, 0.0
    for _ in range(most):
        before = counter.count
        started = time.perf_counter()
        result = work()
        seconds += time.perf_counter() - started
        during += counter.count - before
        if seconds >= least:
            break
    counter.stop = True
    counter.join()
    return result, during, seconds


def solo_rate():
    """How fast the counter counts with the main thread asleep, per second."""
    counter = Counter()
    counter.start()
    time.sleep(0.2)
    counter.stop = True
    counter.join()
    return counter.count / 0.2


def test_training_releases_the_gil(button_demos):
    rate = solo_rate()
    model, during, seconds = count_during(lambda: incontact.train(button_demos[:2], states=4, max_iterations=20))
    assert model.states == 4
    # Released, the counter runs beside the training at a good fraction of its solo rate;
    # held, it would get at most a switch interval or two (5 ms each) per call of about 0.2 s.
    assert during > 0.2 * rate * seconds, (during, rate, seconds)


def test_a_long_replay_releases_the_gil(button_model):
    rows = 200_000
    poses = np.tile([0.55, 0.0, 0.255, 1.0, 0.0, 0.0, 0.0], (rows, 1))
    poses[:, 2] -= np.linspace(0, 0.01, rows)
    rate = solo_rate()
    out, during, seconds = count_during(lambda: incontact.replay(button_model, poses))
    assert out["belief"].shape == (rows, 10)
    assert during > 0.2 * rate * seconds, (during, rate, seconds)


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
