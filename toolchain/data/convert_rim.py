#!/usr/bin/python3
"""Converts the LASA rim-wiping recordings to the demo CSV (docs/demo-format.md).

Source: github.com/nbfigueroa/ICSC-HMM, commit 58f6778f6d1528e5b4204d6deb5cf216b1f33946,
file test-data/Wiping/demos_rim_processed_data.mat (SimPL-2.0; fixtures/demos/rim/README.md).
Run with Debian's /usr/bin/python3 (python3-numpy, python3-scipy):

    toolchain/data/convert_rim.py demos_rim_processed_data.mat fixtures/demos

writes DIR/rim/demo_01.csv .. demo_05.csv (the clean demonstrations) and DIR/rim-faults/*.csv
(the faulty ones, inputs of the data-quality checks); --report prints the set's properties.

The rules (each recording stores its samples and one mean interval dt, no timestamps):
- time: source sample k is at k * dt; output sample j at j * 0.01 s, for every j with
  j * 0.01 <= (n - 1) * dt (the last output time is not past the last source sample);
- position and force: linear interpolation between the two source samples around j * 0.01;
  orientation: slerp between them (no filter: the rates are 74-103 Hz, near 100 Hz);
- force: the sensor's wrench is the load on the tool in the tool frame; the force the tool
  exerts, in the base frame, is f = -R f_tool with R the tool's rotation (the stored
  quaternion, which agrees with the stored pose matrix), turned at each source sample;
  torques likewise (about the sensor), written with --wrench only;
- quaternion (stored w, x, y, z): made continuous along each recording (a sample whose dot
  with the previous one is negative is negated), then each demonstration is put on the
  hemisphere of the first sample of recording 1 (negated whole if its first sample's dot with
  it is negative);
- recording 6 holds several wipes: it is cut at the maintainers' phase labels
  (load_wiping_dataset.m, True_states{6}): cycle 1 = source samples 0..1230, cycle 2 =
  1231..2383, cycle 3 = 2384..4220; samples 4221..5045 (a further wipe, unlabelled, cut off
  in contact) are not used. Each cycle's time starts at 0;
- numbers: time to 0.01 s, position to 1e-6 m, quaternion to 1e-9, force to 1e-3 N (torque
  1e-3 N m), fixed-point, no negative zero.
"""
import argparse
import hashlib
import os
import sys

import numpy as np
import scipy.io

SOURCE_SHA256 = "12f53e51f09276f8f73b50b4938cb357fbe99da0e7cb5a4c1a2c28baea2fd70e"
PERIOD = 0.01
HEADER = "t,x,y,z,qw,qx,qy,qz,fx,fy,fz"
HEADER_WRENCH = HEADER + ",tx,ty,tz"

# The maintainers' phase labels (approach, wipe, retract: sample counts), load_wiping_dataset.m.
PHASES = {
    1: [(234, 547, 181)],
    2: [(208, 794, 237)],
    3: [(243, 623, 230)],
    4: [(284, 940, 233)],
    5: [(304, 610, 206)],
    # Recording 6: three cycles; the third wipes twice (a lift labelled 4 between, 190 samples).
    6: [(224, 831, 176), (174, 765, 214), (230, 651 + 190 + 595, 171)],
}

# (directory, file, recording, cycle, what it is)
OUTPUTS = [
    ("rim", "demo_01.csv", 1, 0, "recording 1"),
    ("rim", "demo_02.csv", 2, 0, "recording 2"),
    ("rim", "demo_03.csv", 3, 0, "recording 3"),
    ("rim", "demo_04.csv", 6, 0, "recording 6, cycle 1"),
    ("rim", "demo_05.csv", 6, 1, "recording 6, cycle 2"),
    ("rim-faults", "frozen_ft.csv", 4, 0, "recording 4: F/T frozen for its first 4 s"),
    ("rim-faults", "stale_ft.csv", 5, 0, "recording 5: stale, stepping F/T"),
    ("rim-faults", "offset_ft.csv", 6, 2, "recording 6, cycle 3: a force offset in free space"),
]


def rotation(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def slerp(a, b, u):
    d = float(np.dot(a, b))
    if d > 0.9995:
        q = a + u * (b - a)
    else:
        theta = np.arccos(d)
        q = (np.sin((1 - u) * theta) * a + np.sin(u * theta) * b) / np.sin(theta)
    return q / np.linalg.norm(q)


def cycle_range(recording, cycle):
    start = sum(sum(p) for p in PHASES[recording][:cycle])
    return start, start + sum(PHASES[recording][cycle])


def demonstration(rec, recording, cycle):
    """The resampled demonstration: t (m), position (m x 3), q (m x 4), wrench (m x 6), phases (s)."""
    X = rec.X
    begin, end = cycle_range(recording, cycle)
    if end > X.shape[1]:
        sys.exit(f"recording {recording}: {X.shape[1]} samples, the labels need {end}")
    dt = float(rec.dt)
    pos = X[0:3, begin:end].T
    q = X[3:7, begin:end].T.copy()
    for k in range(1, len(q)):
        if np.dot(q[k], q[k - 1]) < 0:
            q[k] = -q[k]
    wrench = np.empty((end - begin, 6))
    for k in range(end - begin):
        R = rotation(q[k])
        wrench[k, 0:3] = -R @ X[7:10, begin + k]
        wrench[k, 3:6] = -R @ X[10:13, begin + k]
    last = (end - begin - 1) * dt
    m = int(np.floor(last / PERIOD + 1e-9)) + 1
    t = np.arange(m) * PERIOD
    s = t / dt
    k0 = np.minimum(np.floor(s).astype(int), end - begin - 2)
    u = s - k0
    out_pos = pos[k0] + u[:, None] * (pos[k0 + 1] - pos[k0])
    out_wrench = wrench[k0] + u[:, None] * (wrench[k0 + 1] - wrench[k0])
    out_q = np.array([slerp(q[a], q[a + 1], b) for a, b in zip(k0, u)])
    approach, wipe, _ = PHASES[recording][cycle]
    phases = (approach * dt, (approach + wipe) * dt)
    return dict(t=t, pos=out_pos, q=out_q, wrench=out_wrench, phases=phases, dt=dt,
                source_samples=end - begin)


def on_hemisphere(demo, reference):
    if np.dot(demo["q"][0], reference) < 0:
        demo["q"] = -demo["q"]


def write_csv(path, demo, with_torque):
    lines = [HEADER_WRENCH if with_torque else HEADER]
    n = 6 if with_torque else 3
    for j in range(len(demo["t"])):
        fields = [f"{j * PERIOD:.2f}"]
        fields += [f"{v:.6f}" for v in demo["pos"][j]]
        fields += [f"{v:.9f}" for v in demo["q"][j]]
        fields += [f"{v:.3f}" for v in demo["wrench"][j, :n]]
        lines.append(",".join(f if f not in ("-0.000", "-0.000000", "-0.000000000") else f[1:] for f in fields))
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


def properties(name, demo, reference):
    """One line: duration, source rate, contact force (wipe phase) and free-space force (first and last 0.5 s)."""
    t, f = demo["t"], demo["wrench"][:, 0:3]
    a, b = demo["phases"]
    wipe = (t >= a) & (t < b)
    fz = f[wipe, 2]
    first = f[t < 0.5].mean(axis=0)
    last = f[t > t[-1] - 0.5].mean(axis=0)
    mind = float(np.min(demo["q"] @ reference))
    return (f"{name:26s} {t[-1]:6.2f} s  {1 / demo['dt']:6.1f} Hz  contact {a:5.2f}-{b:5.2f} s"
            f"  fz p5/median/p95 {np.percentile(fz, 5):6.1f} {np.median(fz):6.1f} {np.percentile(fz, 95):6.1f} N"
            f"  (min {fz.min():6.1f})  free |f| first {np.linalg.norm(first):4.1f} last {np.linalg.norm(last):4.1f} N"
            f"  (fz {first[2]:5.1f} / {last[2]:5.1f})  min q.q_ref {mind:.3f}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("mat", help="demos_rim_processed_data.mat")
    p.add_argument("out", nargs="?", help="directory for rim/ and rim-faults/ (nothing written without it)")
    p.add_argument("--wrench", action="store_true", help="write tx,ty,tz too (the wrench extension)")
    p.add_argument("--report", action="store_true", help="print each demonstration's properties")
    a = p.parse_args()
    with open(a.mat, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    if digest != SOURCE_SHA256:
        sys.exit(f"{a.mat}: sha256 {digest}, expected {SOURCE_SHA256} (ICSC-HMM commit 58f6778)")
    recordings = scipy.io.loadmat(a.mat, squeeze_me=True, struct_as_record=False)["proc_data"]
    reference = None
    for directory, name, recording, cycle, what in OUTPUTS:
        demo = demonstration(recordings[recording - 1], recording, cycle)
        if reference is None:
            reference = demo["q"][0].copy()
        on_hemisphere(demo, reference)
        if a.out:
            os.makedirs(os.path.join(a.out, directory), exist_ok=True)
            write_csv(os.path.join(a.out, directory, name), demo, a.wrench)
        if a.report:
            print(properties(f"{directory}/{name}", demo, reference))


if __name__ == "__main__":
    main()
