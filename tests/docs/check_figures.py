#!/usr/bin/env python3
"""Figures in README.md and the docs that a committed record must hold.

usage: check_figures.py SOURCE_DIR [--selftest WORK_DIR | --write-unbacked]

tests/docs/figures.txt names, per figure sentence, the records that hold its numbers:

    DOC | FRAGMENT | RECORD [RECORD...]      (the numbers of FRAGMENT are in the records)
    DOC | FRAGMENT | command: TEXT            (a measurement of TEXT, no record committed)

The fragment is matched in the doc with whitespace collapsed. A figure of the fragment is held
when a record has it: a decimal (0.011 m) as a record's number rounded to its digits (0.01052),
a count k/n or "k of n" as "k/n", an instruction count as that integer. Scanned for figures:
all of README.md, docs/experiments.md's section "Campaigns" and its FRI paragraph "With the
defaults, one seed per scene", and every instruction count in docs/*.md. A scanned figure that
lies in no fragment fails, unless it is in tests/docs/unbacked.txt (DOC | FIGURE: the figures
known to lack a record, printed as such). Fails when a record no longer holds a figure.
"""
import os
import re
import shutil
import subprocess
import sys

DECIMAL = r"\d+\.\d+"
FIGURE = re.compile(r"(?P<dec>\d+\.\d+)\s?(?:m|mm|deg|N|x|s)\b"
                    r"|(?P<k>\d+)/(?P<n>\d+)\b"
                    r"|\b(?P<ko>\d+) of (?P<no>\d+)\b"
                    r"|(?P<ins>\d{1,3}(?:,\d{3})+) instructions")
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def squash(text):
    return re.sub(r"\s+", " ", text)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def rows(path):
    out = []
    for line in read(path).splitlines():
        if line.strip() and not line.startswith("#"):
            out.append([p.strip() for p in line.split(" | ")])
    return out


def figure_text(m):
    if m.group("dec"):
        return m.group("dec")
    if m.group("k"):
        return m.group("k") + "/" + m.group("n")
    if m.group("ko"):
        return m.group("ko") + "/" + m.group("no")
    return m.group("ins").replace(",", "")


def held(figure, kind, record_text, record_numbers):
    if kind == "dec":
        digits = len(figure.split(".")[1])
        want = float(figure)
        return any(abs(r - want) <= 0.5 * 10 ** -digits + 1e-12 for r in record_numbers)
    if kind == "count":
        k, n = figure.split("/")
        pattern = r"(?<![\d.])(?:%s/%s|%s of %s)(?![\d.])" % (k, n, k, n)
        return re.search(pattern, record_text) is not None
    return figure in record_text.replace(",", "")


def kind_of(m):
    if m.group("dec"):
        return "dec"
    if m.group("ins"):
        return "ins"
    return "count"


def scanned(src):
    """(doc, squashed text, start, end, instructions only): the windows scanned for figures."""
    readme = squash(read(os.path.join(src, "README.md")))
    windows = [("README.md", readme, 0, len(readme), False)]
    exp = squash(read(os.path.join(src, "docs/experiments.md")))
    m = re.search(r"## Campaigns.*?(?= ## )", exp)
    if m:
        windows.append(("docs/experiments.md", exp, m.start(), m.end(), False))
    m = re.search(r"\*\*With the defaults, one seed per scene\*\*.*?skill's\.", exp)
    if m:
        windows.append(("docs/experiments.md", exp, m.start(), m.end(), False))
    for name in sorted(os.listdir(os.path.join(src, "docs"))):
        if name.endswith(".md"):
            text = squash(read(os.path.join(src, "docs", name)))
            windows.append(("docs/" + name, text, 0, len(text), True))
    return windows


def inside(text, start, end, fragment):
    """[start, end) lies inside an occurrence of fragment in text."""
    at = text.find(fragment)
    while at >= 0:
        if at <= start and end <= at + len(fragment):
            return True
        at = text.find(fragment, at + 1)
    return False


def check(src, manifest, unbacked_path):
    failures, notes = [], []
    spans = {}  # doc -> fragments (squashed)
    for row in rows(manifest):
        if len(row) != 3:
            failures.append("figures.txt: not DOC | FRAGMENT | RECORDS: " + " | ".join(row))
            continue
        doc, fragment, records = row
        text = squash(read(os.path.join(src, doc)))
        if fragment not in text:
            failures.append("%s: the fragment is no longer there: '%s'" % (doc, fragment))
            continue
        spans.setdefault(doc, []).append(fragment)
        if records.startswith("command:"):
            notes.append("%s: '%s...' is measured by %s, no record" % (doc, fragment[:50], records[8:].strip()))
            continue
        record_text = ""
        for r in records.split():
            path = os.path.join(src, r)
            if not os.path.exists(path):
                failures.append("%s: record %s does not exist" % (doc, r))
                continue
            record_text += read(path) + "\n"
        numbers = [float(x) for x in NUMBER.findall(record_text)]
        for m in FIGURE.finditer(fragment):
            if not held(figure_text(m), kind_of(m), record_text, numbers):
                failures.append("%s: %s ('%s...') is in none of %s" % (doc, m.group(0), fragment[:50], records))
    known = {(r[0], r[1]) for r in rows(unbacked_path) if len(r) == 2}
    seen_known = set()
    for doc, text, start, end, instructions_only in scanned(src):
        for m in FIGURE.finditer(text, start, end):
            if instructions_only and not m.group("ins"):
                continue
            if any(inside(text, m.start(), m.end(), fr) for fr in spans.get(doc, [])):
                continue
            if (doc, m.group(0)) in known:
                seen_known.add((doc, m.group(0)))
                continue
            failures.append("%s: '%s' (...%s...) is held by no record in tests/docs/figures.txt"
                            % (doc, m.group(0), text[max(0, m.start() - 40):m.end() + 20]))
    for doc, figure in sorted(seen_known):
        notes.append("%s: '%s' has no committed record (tests/docs/unbacked.txt)" % (doc, figure))
    return failures, notes, len(seen_known)


def selftest(src, work):
    """The check fails on a changed record and on an unbacked figure."""
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(src, work, ignore=shutil.ignore_patterns("build", "out", ".git", "*.png", "*.csv", "*.model"))
    for r in rows(os.path.join(src, "tests/docs/figures.txt")):
        for rec in r[2].split():
            if rec.endswith(".csv"):
                os.makedirs(os.path.dirname(os.path.join(work, rec)), exist_ok=True)
                shutil.copy(os.path.join(src, rec), os.path.join(work, rec))
    manifest = os.path.join(work, "tests/docs/figures.txt")
    unbacked = os.path.join(work, "tests/docs/unbacked.txt")
    failures, _, _ = check(work, manifest, unbacked)
    if failures:
        print("selftest: the copy fails before any change:\n  " + "\n  ".join(failures))
        return 1
    ok = True
    record = "fixtures/golden/campaign/handle/CAMPAIGN.md"
    text = read(os.path.join(work, record))
    worst = re.search(r"\(worst (\d+\.\d\d)x\)", text).group(1)  # the handle's worst peak, which README.md cites
    changed = "%.2f" % (float(worst) + 0.04)
    with open(os.path.join(work, record), "w") as f:
        f.write(text.replace(worst, changed))
    failures, _, _ = check(work, manifest, unbacked)
    if not any(worst + "x" in x for x in failures):
        print("selftest: a changed record (%s -> %s) was not caught" % (worst, changed))
        ok = False
    with open(os.path.join(work, record), "w") as f:
        f.write(text)
    readme = os.path.join(work, "README.md")
    with open(readme, "a") as f:
        f.write("\nThe skill also presses in 17/19 runs at 0.777 m.\n")
    failures, _, _ = check(work, manifest, unbacked)
    if not (any("'17/19'" in x for x in failures) and any("'0.777 m'" in x for x in failures)):
        print("selftest: unbacked figures 17/19 and 0.777 m were not caught")
        ok = False
    print("selftest: " + ("a changed record and unbacked figures fail the check" if ok else "FAILED"))
    return 0 if ok else 1


def write_unbacked(src):
    """Writes tests/docs/unbacked.txt as every scanned figure no fragment holds (a baseline)."""
    path = os.path.join(src, "tests/docs/unbacked.txt")
    open(path, "w").close()
    failures, _, _ = check(src, os.path.join(src, "tests/docs/figures.txt"), path)
    found = sorted({tuple(re.match(r"(\S+): '([^']+)' \(", f).groups()) for f in failures if "held by no record" in f})
    with open(path, "w") as f:
        f.write("# Figures of README.md and the docs with no committed record (check_figures.py): DOC | FIGURE.\n"
                "# Written by check_figures.py SOURCE_DIR --write-unbacked; each line is a figure to back with a\n"
                "# record (and a line of figures.txt) or to remove from the doc.\n")
        for doc, figure in found:
            f.write("%s | %s\n" % (doc, figure))
    print("wrote %s: %d figures" % (path, len(found)))
    return 0


def main():
    src = sys.argv[1]
    if len(sys.argv) > 3 and sys.argv[2] == "--selftest":
        return selftest(src, sys.argv[3])
    if len(sys.argv) > 2 and sys.argv[2] == "--write-unbacked":
        return write_unbacked(src)
    failures, notes, known = check(src, os.path.join(src, "tests/docs/figures.txt"),
                                   os.path.join(src, "tests/docs/unbacked.txt"))
    for n in notes:
        print("note " + n)
    for f in failures:
        print("FAIL " + f)
    print("%d failures; %d figures known to lack a record" % (len(failures), known))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
