#!/usr/bin/env python3
"""Runs piglit's GL 1.x and GLX tests on FixedGL and on Mesa's OSMesa behind
the GLX shim, and checks FixedGL's results against an expectation file.

The test list is read at run time from the installed piglit (every test of
the 'spec@!opengl 1.0' .. '1.5' groups and of the 'glx' group in
opengl.xml.gz), so a new piglit brings its new tests in. The glx group is
taken whole: tests of extensions FixedGL does not advertise (the
GLX_ARB_create_context family, GLX_OML_sync_control, GLX_EXT_import_context,
which only indirect rendering has) skip quickly, and the file says so. Mesa's results are measured in the same run, never
stored: the expectation file holds FixedGL's side only.

The expectation file has one line per test, "NAME<TAB>RESULT[<TAB>WHY]",
RESULT being pass/fail/skip/warn/crash/timeout, or notrun for a test not
run at all (the reason says why: one that hangs on FixedGL's stubs, or runs
for minutes on llvmpipe). The run fails when
  - a test passes on Mesa and does not pass on FixedGL, unless the file
    expects that result and says why (a known gap, e.g. texturing);
  - a test's FixedGL result differs from the expected one (a regression, or
    a fix the file must be updated for: --update rewrites it, keeping the
    reasons);
  - a test is missing from the file.
It prints the pass counts of both and every disagreement.
"""
import argparse
import concurrent.futures
import gzip
import html
import os
import re
import subprocess
import sys
import time

PIGLIT = "/usr/lib/x86_64-linux-gnu/piglit"
GROUPS = re.compile(r"^(spec@!opengl 1\.[0-5]@|glx@)")
# The groups counted apart in the summary.
SUMMARY_GROUPS = (("piglit GL 1.x", "spec@"), ("piglit glx", "glx@"))
RESULT = re.compile(r'PIGLIT: \{"result": "([a-z]+)"')
RANK = {"pass": 3, "warn": 2, "skip": 1, "notrun": 1}  # anything else ranks 0


def piglit_tests():
    """(name, argv) of each GL 1.x test in the installed piglit's list."""
    text = gzip.open(os.path.join(PIGLIT, "tests", "opengl.xml.gz"), "rt").read()
    tests = []
    for m in re.finditer(r'<Test type="gl" name="([^"]*)">(.*?)</Test>', text, re.S):
        name = html.unescape(m.group(1))
        if not GROUPS.match(name):
            continue
        command = re.search(r'name="command" value="([^"]*)"', m.group(2))
        argv = eval(html.unescape(command.group(1)), {})  # a Python list literal
        tests.append((name, argv))
    return tests


def run_one(argv, libdir, timeout, log=None):
    """The piglit result of one test with libdir's libGL.so.1 in front; its
    output goes to the file `log` when given. A run that could not reach the
    X server (Xvfb refuses a connection now and then under load) says
    nothing about GL and is repeated."""
    env = dict(os.environ, LD_LIBRARY_PATH=libdir, PIGLIT_PLATFORM="glx")
    exe = os.path.join(PIGLIT, "bin", argv[0])
    if not os.access(exe, os.X_OK):
        return "notrun", 0.0  # listed, but Debian's package does not ship it
    start = time.monotonic()
    for attempt in range(4):
        try:
            out = subprocess.run([exe] + argv[1:] + ["-auto"], env=env, cwd=PIGLIT,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 timeout=timeout).stdout.decode(errors="replace")
        except subprocess.TimeoutExpired:
            return "timeout", timeout
        if "XOpenDisplay failed" not in out and "couldn't open display" not in out:
            break
        time.sleep(0.5 * (attempt + 1))
    if log:
        with open(log, "w") as f:
            f.write(out)
    found = RESULT.findall(out)
    return (found[-1] if found else "crash"), time.monotonic() - start


def read_expectations(path):
    expected = {}
    if os.path.exists(path):
        for line in open(path):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            fields = line.split("\t")
            expected[fields[0]] = (fields[1], fields[2] if len(fields) > 2 else "")
    return expected


def write_expectations(path, tests, fixedgl, mesa, expected):
    """Rewrites the file with this run's results; tests not run keep theirs."""
    ran = {name for name, _ in tests}
    with open(path, "w") as f:
        f.write("# FixedGL's expected result for each piglit GL 1.x and glx test\n"
                "# (see run_piglit.py).\n"
                "# NAME<TAB>RESULT[<TAB>why it differs from Mesa's pass]\n")
        for name, _ in tests:
            # A reason stays while FixedGL does not pass: Mesa's own result
            # may differ from run to run (a timeout under load).
            why = expected.get(name, ("", ""))[1]
            if fixedgl[name] == "pass":
                why = ""
            elif not why and mesa[name] == "pass":
                why = "TODO: explain (Mesa: %s)" % mesa[name]
            f.write("\t".join(filter(None, [name, fixedgl[name], why])) + "\n")
        for name, (result, why) in sorted(expected.items()):
            if name not in ran:
                f.write("\t".join(filter(None, [name, result, why])) + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fixedgl", required=True, help="folder of FixedGL's libGL.so.1")
    ap.add_argument("--mesa", required=True, help="folder of the Mesa GLX shim's libGL.so.1")
    ap.add_argument("--expect", required=True, help="the expectation file")
    ap.add_argument("--jobs", type=int, default=os.cpu_count())
    ap.add_argument("--timeout", type=int, default=60)
    ap.add_argument("--filter", default="", help="only tests whose name contains this")
    ap.add_argument("--log", help="folder for each run's output")
    ap.add_argument("--update", action="store_true", help="rewrite the expectation file")
    args = ap.parse_args()
    args.fixedgl, args.mesa = os.path.abspath(args.fixedgl), os.path.abspath(args.mesa)

    tests = [t for t in piglit_tests() if args.filter in t[0]]
    expected = read_expectations(args.expect)
    fixedgl, mesa, seconds = {}, {}, {}
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = {}
        for name, argv in tests:
            if expected.get(name, ("", ""))[0] == "notrun":
                fixedgl[name] = mesa[name] = "notrun"
                continue
            for table, lib, tag in ((fixedgl, args.fixedgl, "fixedgl"), (mesa, args.mesa, "mesa")):
                log = args.log and os.path.join(args.log, re.sub(r"[^\w.-]+", "_", name) + "." + tag)
                jobs[pool.submit(run_one, argv, lib, args.timeout, log)] = (table, name)
        for job in concurrent.futures.as_completed(jobs):
            table, name = jobs[job]
            table[name], spent = job.result()
            seconds[name] = max(seconds.get(name, 0.0), spent)

    problems = []
    for name, _ in tests:
        f, m = fixedgl[name], mesa[name]
        want, why = expected.get(name, (None, ""))
        if want is None:
            problems.append("%s: not in the expectation file (FixedGL %s, Mesa %s)" % (name, f, m))
        elif f != want:
            problems.append("%s: FixedGL %s, expected %s (Mesa %s)" % (name, f, want, m))
        elif m == "pass" and f != "pass" and not why:
            problems.append("%s: passes on Mesa, %s on FixedGL, no reason given" % (name, f))

    gaps = [n for n, _ in tests if mesa[n] == "pass" and fixedgl[n] != "pass"]
    for title, prefix in SUMMARY_GROUPS:
        names = [n for n, _ in tests if n.startswith(prefix)]
        count = lambda table: sum(1 for n in names if table[n] == "pass")
        print("%s: %d tests; pass on FixedGL %d, on Mesa %d; passing on Mesa but not on "
              "FixedGL: %d" % (title, len(names), count(fixedgl), count(mesa),
                               sum(1 for n in names if n in gaps)))
    slow = sorted(seconds, key=seconds.get, reverse=True)[:5]
    print("slowest: " + ", ".join("%s %.1f s" % (n.split("@")[-1], seconds[n]) for n in slow))
    for name in gaps:
        print("  gap: %s (FixedGL %s) %s" % (name, fixedgl[name], expected.get(name, ("", ""))[1]))
    if args.update:
        write_expectations(args.expect, tests, fixedgl, mesa, expected)
        print("wrote", args.expect)
        return 0
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
