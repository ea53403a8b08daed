#!/usr/bin/env python3
"""Worst-case stack of a function from GCC's -fcallgraph-info=su graphs (.ci files).

    stack_report.py [--json] ROOT_SUBSTRING CI_FILE_OR_DIR...

The worst case is the root's own frame plus the deepest chain of callees, frames from the
.ci files. Library functions compiled without -fcallgraph-info (libm, libgcc, newlib) have
no node: they are listed as `external` and count 0 bytes, so a budget must keep a margin for
them (docs/porting.md). Recursion or dynamic (unbounded) frames make the result invalid and
the script exits 1.
"""
import json
import os
import re
import sys

NODE = re.compile(r'^node: \{ title: "([^"]*)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'^edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def key(title):
    # "path/file.cpp:mangled" for functions defined in a unit, "mangled" for the others.
    return title.rsplit(":", 1)[-1]


def load(paths):
    frames, kinds, names, calls = {}, {}, {}, {}
    files = []
    for p in paths:
        if os.path.isdir(p):
            for root, _, fs in os.walk(p):
                files += [os.path.join(root, f) for f in fs if f.endswith(".ci")]
        elif p.endswith(".ci"):
            files.append(p)
    for f in sorted(files):
        with open(f, encoding="utf-8", errors="replace") as fh:
            for line in fh:
                m = NODE.match(line)
                if m:
                    k = key(m.group(1))
                    fm = FRAME.search(m.group(2))
                    if fm:
                        size = int(fm.group(1))
                        if size >= frames.get(k, -1):
                            frames[k], kinds[k] = size, fm.group(2)
                        names[k] = m.group(2).split("\\n", 1)[0]
                    continue
                m = EDGE.match(line)
                if m:
                    calls.setdefault(key(m.group(1)), set()).add(key(m.group(2)))
    return files, frames, kinds, names, calls


def worst(root, frames, kinds, calls):
    """Deepest chain from root: (bytes, path, externals, problems). Iterative DFS."""
    best, via = {}, {}
    externals, problems = set(), []
    state = {}  # 1 = on the stack, 2 = done
    stack = [(root, iter(sorted(calls.get(root, ()))))]
    state[root] = 1
    while stack:
        fn, it = stack[-1]
        callee = next(it, None)
        if callee is None:
            stack.pop()
            state[fn] = 2
            own = frames.get(fn, 0)
            if fn not in frames:
                externals.add(fn)
            elif kinds.get(fn, "static") != "static":
                problems.append("%s has a %s frame" % (fn, kinds[fn]))
            deepest, chain = 0, None
            for c in sorted(calls.get(fn, ())):
                if chain is None or best.get(c, 0) > deepest:
                    deepest, chain = best.get(c, 0), c
            best[fn] = own + deepest
            via[fn] = chain
            continue
        if state.get(callee) == 1:
            problems.append("recursion through %s" % callee)
            continue
        if state.get(callee) == 2:
            continue
        state[callee] = 1
        stack.append((callee, iter(sorted(calls.get(callee, ())))))
    path, fn = [], root
    while fn is not None and len(path) < 200:
        path.append(fn)
        fn = via.get(fn)
    return best.get(root, 0), path, sorted(externals), problems


def main(argv):
    as_json = "--json" in argv
    argv = [a for a in argv if a != "--json"]
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 2
    pattern, paths = argv[0], argv[1:]
    files, frames, kinds, names, calls = load(paths)
    roots = sorted(k for k in frames if pattern in k)
    if not roots:
        sys.stderr.write("stack_report.py: no function matching '%s' in %d .ci files\n" % (pattern, len(files)))
        return 1
    results = []
    for root in roots:
        total, path, externals, problems = worst(root, frames, kinds, calls)
        results.append({"root": root, "name": names.get(root, root), "worst_bytes": total,
                        "path": [(p, frames.get(p, 0)) for p in path], "externals": externals,
                        "problems": problems})
    if as_json:
        print(json.dumps(results, indent=1))
    else:
        for r in results:
            print("%s: worst-case stack %d bytes" % (r["name"], r["worst_bytes"]))
            for p, size in r["path"]:
                print("  %6d  %s" % (size, names.get(p, p)[:110]))
            if r["externals"]:
                print("  externals (no frame info, counted 0): %s" % ", ".join(r["externals"]))
            for problem in r["problems"]:
                print("  PROBLEM: %s" % problem)
    return 1 if any(r["problems"] for r in results) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
