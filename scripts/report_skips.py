#!/usr/bin/python3
"""The skipped tests of the last ctest run, with their reasons; fails on a skip not allowed.

  scripts/report_skips.py [BUILD_DIR]   (default: $BUILD_DIR or build/; run by scripts/test.sh)

Reads BUILD_DIR/Testing/Temporary/LastTest.log (ctest --output-on-failure does not show why a
test was skipped; the log holds every test's output). A test counts as skipped when CTest says so
("Skip regular expression found in output", gtest_discover_tests' "[  SKIPPED ]") or its output
has a "[  SKIPPED ]" line; its reason is the GTEST_SKIP message (the lines after
"file:line: Skipped"). When CTest cut a long output short and the message is not in the log, the
test's own command (from the log) is run again to read it. Prints the count and each skip with its
reason; exits 1 when a skip does not match an entry of tests/allowed_skips.txt, 2 without a log.
"""
import fnmatch
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ALLOWED = os.path.join(ROOT, "tests", "allowed_skips.txt")


def allowed_entries():
    entries = []
    with open(ALLOWED, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = [p.strip() for p in line.split(" | ", 2)]
            if len(parts) != 3 or not all(parts):
                sys.exit(f"{ALLOWED}:{n}: want 'test glob | reason regex | why'")
            entries.append((parts[0], re.compile(parts[1]), parts[2]))
    return entries


def reason_in(output):
    """The GTEST_SKIP message(s) in a gtest output, or None."""
    reasons, lines = [], output.splitlines()
    for i, line in enumerate(lines):
        if re.search(r":\d+: Skipped$", line) or line == "Skipped":
            msg = []
            for follow in lines[i + 1:]:
                if follow.startswith("[  SKIPPED ]") or follow.startswith("["):
                    break
                msg.append(follow)
            reasons.append("\n".join(m for m in msg if m.strip()).strip() or "(no message)")
    return "; ".join(reasons) if reasons else None


def skipped_tests(log):
    """[(name, reason or None, command)] of the skipped tests in a LastTest.log."""
    out = []
    blocks = re.split(r"^\d+/\d+ Testing: ", log, flags=re.M)[1:]
    for b in blocks:
        name = b.split("\n", 1)[0].strip()
        m = re.search(r"^Output:\n-+\n(.*?)^<end of output>", b, re.S | re.M)
        output = m.group(1) if m else ""
        ctest_skip = "Skip regular expression found in output" in b or \
            re.search(r"^Test (Skipped|Not Run)", b, re.M)
        if not (ctest_skip or re.search(r"^\[  SKIPPED \] ", output, re.M)):
            continue
        cmd = re.search(r"^Command: (.*)$", b, re.M)
        cwd = re.search(r"^Directory: (.*)$", b, re.M)
        out.append((name, reason_in(output),
                    (cmd.group(1) if cmd else None, cwd.group(1) if cwd else None)))
    return out


def rerun_reason(command, cwd):
    """Runs a test's command line (quoted words, as CTest logs it) again for its skip message."""
    if not command:
        return None
    argv = re.findall(r'"((?:[^"\\]|\\.)*)"', command)
    try:
        r = subprocess.run(argv, cwd=cwd or None, capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return reason_in(r.stdout)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("BUILD_DIR", "build")
    if not os.path.isabs(build):
        build = os.path.join(ROOT, build)
    path = os.path.join(build, "Testing", "Temporary", "LastTest.log")
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            log = f.read()
    except OSError as e:
        print(f"report_skips: no ctest log to read ({e})", file=sys.stderr)
        return 2
    entries = allowed_entries()
    if not re.search(r"^\d+/\d+ Testing: ", log, re.M):
        print(f"report_skips: {path} holds no test run (a later `ctest -N` rewrites it: run this "
              f"right after the ctest that ran the tests)", file=sys.stderr)
        return 2
    skips = skipped_tests(log)
    bad = 0
    print(f"report_skips: {len(skips)} test{'s' if len(skips) != 1 else ''} skipped"
          + (":" if skips else ""))
    for name, reason, (cmd, cwd) in sorted(skips):
        if reason is None:
            reason = rerun_reason(cmd, cwd)
        reason = reason or "(no reason found in the log or on a rerun)"
        ok = any(fnmatch.fnmatchcase(name, g) and rx.search(reason) for g, rx, _ in entries)
        bad += not ok
        print(f"  {name}: {reason}" + ("" if ok else
              "   <- NOT an allowed skip (tests/allowed_skips.txt)"))
    if bad:
        print(f"report_skips: {bad} skip{'s are' if bad != 1 else ' is'} not on the allowed list "
              f"(tests/allowed_skips.txt): install what the test needs (scripts/setup.sh) or, "
              f"if the machine cannot have it, add an entry saying why", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
