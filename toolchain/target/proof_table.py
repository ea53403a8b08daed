#!/usr/bin/env python3
"""The proof table of the cross builds (issue 3): per target and configuration, size
(text/data/bss), static RAM, worst-case stack of the control step (-fcallgraph-info=su) and
the painted high-water mark under QEMU, the heap (not linked on the boards; on Linux, calls
counted during the steps, which must be none), guest instructions per step under -icount,
and the golden replay's verdict. Exits 1 when a budget is exceeded or a replay fails.

    proof_table.py BUILD_DIR...      (cross build dirs: build/m4f build/m7 build/aarch64)
    proof_table.py --closed-loop BUILD_DIR...

--closed-loop prints the hardware-in-the-loop rows instead: per target, the last closed-loop
press of test hil.press (toolchain/target/hil-press.sh, its HIL_RESULT file): pressed or not,
the KRC's measurements and answers (late = after the answer window, 0.8 periods), the round
trip's percentiles (a measurement sent -> its answer received) and, for a board firmware, its
guest instructions per FRI cycle in CMD (frame in -> reply out, under -icount). Exits 1 when a
target's press is missing, or did not press on a platform that held the period (a press
skipped because it did not hold is reported as such).

Budgets: <= 25k instructions per step at N = 15, float, on the M4F (the fixture's replay and
the handle's through contact); <= 32 KiB static RAM (.data + .bss without the stacks) for the
float controller firmware of the fixture shapes (t_max 100) on the M4F: the duration tables
take 8 N bytes per step of t_max, so the handle's (t_max 126) is reported, not budgeted; step stack
(static worst case + LIBM_MARGIN for the libm leaves, and painted) <= STEP_STACK_BUDGET.
"""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
INSTRUCTION_BUDGET = 25000
BUDGETED_CONFIGS = ("n15_float", "handle_float")  # N = 15, float
RAM_BUDGETED_CONFIGS = ("n10_float", "n15_float")  # the fixture shapes, t_max 100
STATIC_RAM_BUDGET = 32 * 1024
STEP_STACK_BUDGET = 4096
LIBM_MARGIN = 256  # expf/logf/sinf/cosf leaves have no .ci node (stack_report.py)
FLASH_SECTIONS = {".isr_vector", ".text", ".rodata", ".ARM.extab", ".ARM.exidx", ".init_array"}
STACK_SECTIONS = {".stack", ".handler_stack"}


def cache(build):
    values = {}
    with open(os.path.join(build, "CMakeCache.txt")) as fh:
        for line in fh:
            m = re.match(r"^([A-Za-z_0-9]+):[A-Z]+=(.*)$", line.strip())
            if m:
                values[m.group(1)] = m.group(2)
    return values


def sizes(size_tool, elf, baremetal):
    if not baremetal:
        out = subprocess.run([size_tool, elf], capture_output=True, text=True, check=True).stdout
        text, data, bss = (int(v) for v in out.splitlines()[1].split()[:3])
        return {"text": text, "data": data, "bss": bss, "stack": 0}
    out = subprocess.run([size_tool, "-A", elf], capture_output=True, text=True, check=True).stdout
    s = {"text": 0, "data": 0, "bss": 0, "stack": 0}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 2 or not parts[1].isdigit():
            continue
        name, size = parts[0], int(parts[1])
        if name in FLASH_SECTIONS:
            s["text"] += size
        elif name == ".data":
            s["data"] += size
        elif name == ".bss":
            s["bss"] += size
        elif name in STACK_SECTIONS:
            s["stack"] += size
    return s


def run_replay(machine, elf, golden):
    cmd = [os.path.join(HERE, "run-qemu.sh"), "--machine", machine, "--icount", elf, golden + ".bin",
           "fri=" + golden + ".fri"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    out = p.stdout + p.stderr
    proof = {}
    for line in out.splitlines():
        if line.startswith("PROOF "):
            for field in line.split()[1:]:
                k, _, v = field.partition("=")
                proof[k] = v
    return p.returncode, proof, out


def static_stack(build, firmware):
    dirs = [os.path.join(build, "tests/target/firmware/CMakeFiles", firmware + ".dir"),
            os.path.join(build, "tests/target/firmware/CMakeFiles/incontact_target_platform.dir")]
    p = subprocess.run([sys.executable, os.path.join(HERE, "stack_report.py"), "control_step"] + dirs,
                       capture_output=True, text=True)
    m = re.search(r"worst-case stack (\d+) bytes", p.stdout)
    return (int(m.group(1)) if m else None), p.returncode == 0


def main(builds):
    rows, failures = [], []
    for build in builds:
        c = cache(build)
        baremetal = c.get("INCONTACT_TARGET_KIND") == "baremetal"
        machine = c.get("INCONTACT_BOARD") if baremetal else "linux-aarch64"
        golden_dir = c.get("INCONTACT_TARGET_GOLDEN_DIR", "")
        fw_dir = os.path.join(build, "tests/target/firmware")
        elves = sorted(f for f in os.listdir(fw_dir) if f.startswith("fw_skill_") and f.endswith(".elf"))
        if not elves:
            failures.append("%s: no skill firmware built" % build)
        for elf in elves:
            firmware = elf[:-4]
            cfg = firmware[len("fw_skill_"):]
            s = sizes(c["CMAKE_SIZE"], os.path.join(fw_dir, elf), baremetal)
            rc, proof, out = run_replay(machine, os.path.join(fw_dir, elf),
                                        os.path.join(golden_dir, "skill_%s" % cfg))
            worst, stack_ok = static_stack(build, firmware)
            row = {"target": machine, "config": cfg, "size": s, "proof": proof, "rc": rc,
                   "static_stack": worst}
            rows.append(row)
            name = "%s %s" % (machine, cfg)
            if rc != 0 or proof.get("mismatches") != "0" or proof.get("fri_mismatches") != "0":
                failures.append("%s: golden replay failed (exit %d)\n%s" % (name, rc, out[-2000:]))
            if not stack_ok or worst is None:
                failures.append("%s: static stack analysis failed" % name)
            elif worst + LIBM_MARGIN > STEP_STACK_BUDGET:
                failures.append("%s: step stack %d + %d > %d" % (name, worst, LIBM_MARGIN, STEP_STACK_BUDGET))
            if "step_stack_painted" not in proof:
                failures.append("%s: no painted step stack reported" % name)
            elif int(proof["step_stack_painted"]) > STEP_STACK_BUDGET:
                failures.append("%s: painted step stack %s > %d" % (name, proof["step_stack_painted"],
                                                                  STEP_STACK_BUDGET))
            if not baremetal and proof.get("heap_calls_in_steps") != "0":
                failures.append("%s: heap calls during the steps: %s" % (name, proof.get("heap_calls_in_steps")))
            if machine == "mps2-an386" and cfg in BUDGETED_CONFIGS:
                if int(proof.get("instructions_max", "0")) > INSTRUCTION_BUDGET or "instructions_max" not in proof:
                    failures.append("%s: instructions per step %s > %d" % (name, proof.get("instructions_max"),
                                                                         INSTRUCTION_BUDGET))
            if machine == "mps2-an386" and cfg in RAM_BUDGETED_CONFIGS:
                if s["data"] + s["bss"] > STATIC_RAM_BUDGET:
                    failures.append("%s: static RAM %d > %d" % (name, s["data"] + s["bss"], STATIC_RAM_BUDGET))

    header = ("target", "config", "text", "data", "bss", "static RAM", "controller", "stack (st+libm/painted)",
              "boot stack", "heap in steps", "instr/step mean", "max", "FRI cycle max", "replay (skill + FRI)")
    table = []
    for r in rows:
        s, p = r["size"], r["proof"]
        st = "%s+%d / %s" % (r["static_stack"], LIBM_MARGIN, p.get("step_stack_painted", "n/a"))
        heap = "not linked" if r["target"] != "linux-aarch64" else "%s (%s at boot)" % (
            p.get("heap_calls_in_steps", "?"), p.get("heap_calls_at_boot", "?"))
        table.append((r["target"], r["config"], str(s["text"]), str(s["data"]), str(s["bss"]),
                      str(s["data"] + s["bss"]), p.get("controller_bytes", "?"), st,
                      p.get("boot_stack_high_water", "n/a"), heap, p.get("instructions_mean", "n/a"),
                      p.get("instructions_max", "n/a"), p.get("fri_cycle_instructions_max", "n/a"),
                      "ok (%s steps, worst rel %s)" % (p.get("steps"), p.get("worst_relative"))
                      if r["rc"] == 0 else "FAILED"))
    widths = [max(len(h), *(len(t[i]) for t in table)) if table else len(h) for i, h in enumerate(header)]
    print("  ".join(h.ljust(w) for h, w in zip(header, widths)))
    for t in table:
        print("  ".join(v.ljust(w) for v, w in zip(t, widths)))
    print("budgets: instructions/step <= %d (N=15 float, M4F: %s); static RAM <= %d B (M4F: %s); "
          "step stack <= %d B" % (INSTRUCTION_BUDGET, ", ".join(BUDGETED_CONFIGS), STATIC_RAM_BUDGET,
                                  ", ".join(RAM_BUDGETED_CONFIGS), STEP_STACK_BUDGET))
    print("n10/n15: the fixture models on random poses, a synthetic press in the middle third; button/handle: the "
          "golden experiments' skills on their recorded reproductions, the measured wrench through contact")
    print("bytes; static RAM = .data + .bss without the stacks; text = flash (code, rodata, model); "
          "aarch64 sizes are a static glibc program, its step stack painted on a mapped stack and its "
          "heap calls counted (--wrap) around every step after initialisation")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


def closed_loop(builds):
    header = ("target", "remote", "pressed", "sent", "answered", "late", "answer p50 us", "p99", "p99.9", "max",
              "cycle instr/CMD mean", "max")
    table, failures = [], []
    for build in builds:
        c = cache(build)
        machine = c.get("INCONTACT_BOARD") if c.get("INCONTACT_TARGET_KIND") == "baremetal" else "linux-aarch64"
        path = os.path.join(build, "hil", "hil.press.txt")
        if not os.path.exists(path):
            failures.append("%s: no closed-loop press (test hil.press) in %s" % (machine, build))
            continue
        with open(path) as fh:
            r = dict(w.partition("=")[::2] for w in fh.read().split())
        pressed = r.get("pressed") == "1"
        if not pressed and r.get("platform_held") != "0":
            failures.append("%s: the closed-loop press did not press" % machine)
        table.append((machine, r.get("remote", "?"),
                      "yes" if pressed else ("NO" if r.get("platform_held") != "0" else "no (platform did not hold)"),
                      r.get("sent", "?"), r.get("answered", "?"), r.get("late", "?"), r.get("answer_p50_us", "?"),
                      r.get("answer_p99_us", "?"), r.get("answer_p999_us", "?"), r.get("answer_max_us", "?"),
                      r.get("command_instructions_mean", "n/a"), r.get("command_instructions_max", "n/a")))
    widths = [max(len(h), *(len(t[i]) for t in table)) if table else len(h) for i, h in enumerate(header)]
    print("  ".join(h.ljust(w) for h, w in zip(header, widths)))
    for t in table:
        print("  ".join(v.ljust(w) for v, w in zip(t, widths)))
    print("closed loop: incontact robot (button, condition 3, friOpen(10 ms), SCHED_FIFO 30) against the "
          "target's remote (SCHED_FIFO 20) for 7 s in CMD; answer times are the KRC's wall-clock round trip, "
          "instructions the firmware's guest count (QEMU counts instructions, not cycles)")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "--closed-loop":
        sys.exit(closed_loop(sys.argv[2:]))
    if len(sys.argv) < 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1:]))
