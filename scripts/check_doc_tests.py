#!/usr/bin/python3
"""Every test named in the docs is a test of the suite.

  scripts/check_doc_tests.py [BUILD_DIR]     (default: $BUILD_DIR or build/; run by scripts/test.sh)

Lists the test names cited in README.md and docs/**/*.md and resolves each against the suite's
real list, `ctest --test-dir BUILD_DIR -N` (so the build must be complete: a test executable that
is not built shows there as <target>_NOT_BUILT, and the check refuses to judge). A name counts as
cited when it looks like a test:
  - GoogleTest: `Suite.Name`, `Suite.*`, `Suite.Name/Param`, `Instance/Suite.Name/Param`, with an
    optional ctest prefix (`asan.Suite.*`); Suite and Name in CamelCase, so file names (foo.yaml),
    config keys (eval.seed) and C++ names (ppo::Foo) are not taken for tests;
  - plain ctest names such as `cli.export_random_and_bench_policy`: lower_case.with_dots, taken for
    a test only when the part before the first dot is the prefix of a real test ("cli."), so a
    config key (reward.action_cost) is never one.
A GoogleTest name without its instance or parameter matches every instance (`Suite.Name` matches
`Instance/Suite.Name/Param`); `*` matches as in a shell pattern. Exits 1 naming each cited name
that is not a test (with the file and line of each citation), 2 if the list cannot be had.
"""
import fnmatch
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# A candidate token: letters, digits, _ . / * (a name with its instance, parameter or wildcard).
TOKEN = re.compile(r"[A-Za-z0-9_./*]+")
GTEST = re.compile(
    r"^(?:[a-z][a-z0-9_]*\.)?"          # ctest prefix (TEST_PREFIX), e.g. asan.
    r"(?:[A-Za-z_][A-Za-z0-9_]*/)?"     # instance of a parametrized suite
    r"[A-Z][A-Za-z0-9_]*\."             # Suite
    r"(?:\*|[A-Z][A-Za-z0-9_]*\*?)"     # Name, Name*, *
    r"(?:/[A-Za-z0-9_*]+)?$")           # /Param
CTEST = re.compile(r"^[a-z][a-z0-9_]*\.[a-z0-9_]+[a-z0-9_.]*$")


def source_tests():
    """Suite.Name of every TEST, TEST_F and TEST_P in tests/ (for executables not built)."""
    names = set()
    for path in glob.glob(os.path.join(ROOT, "tests", "**", "*.cc"), recursive=True):
        with open(path, encoding="utf-8", errors="replace") as f:
            for m in re.finditer(r"\b(?:TEST|TEST_F|TEST_P|TYPED_TEST)\(\s*(\w+)\s*,\s*(\w+)\s*\)",
                                 f.read()):
                names.add(f"{m.group(1)}.{m.group(2)}")
    return names


def real_tests(build):
    """The ctest names; for a test executable not built, its sources' names (with a note)."""
    try:
        out = subprocess.run(["ctest", "--test-dir", build, "-N"], capture_output=True,
                             text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"check_doc_tests: cannot list the tests (ctest --test-dir {build} -N): {e}",
              file=sys.stderr)
        sys.exit(2)
    tests = re.findall(r"^\s*Test\s+#\d+: (\S+)", out, re.M)
    if not tests:
        print(f"check_doc_tests: ctest --test-dir {build} -N lists no tests (not configured?)",
              file=sys.stderr)
        sys.exit(2)
    not_built = sorted(t[:-len("_NOT_BUILT")] for t in tests if t.endswith("_NOT_BUILT"))
    tests = {t for t in tests if not t.endswith("_NOT_BUILT")}
    if not_built:
        print(f"check_doc_tests: not built in {build}: " + ", ".join(not_built) +
              "; their tests are taken from the sources in tests/")
        tests |= source_tests()
    return tests, bool(not_built)


def doc_files():
    files = [os.path.join(ROOT, "README.md")]
    files += glob.glob(os.path.join(ROOT, "docs", "**", "*.md"), recursive=True)
    return sorted(f for f in set(files) if os.path.isfile(f))


def citations(files):
    """{name: [(file, line), ...]} of every token that looks like a test name."""
    found = {}
    for path in files:
        with open(path, encoding="utf-8") as f:
            for lineno, line in enumerate(f, 1):
                for m in TOKEN.finditer(line):
                    tok = m.group(0).strip("./")  # a sentence's full stop, a leading ./
                    while tok.endswith(".") or tok.endswith("/"):
                        tok = tok[:-1]
                    if GTEST.match(tok) or CTEST.match(tok):
                        found.setdefault(tok, []).append((os.path.relpath(path, ROOT), lineno))
    return found


def strip_instance_and_param(name):
    """Instance/Suite.Name/Param -> Suite.Name (a ctest prefix such as asan. is kept)."""
    m = re.match(r"^((?:[a-z][a-z0-9_]*\.)?)(?:[A-Za-z_][A-Za-z0-9_]*/)?([A-Z][A-Za-z0-9_]*\.[A-Za-z0-9_]+)(?:/.*)?$",
                 name)
    return m.group(1) + m.group(2) if m else name


def resolves(cited, tests, bare):
    if "*" in cited:
        return any(fnmatch.fnmatchcase(t, cited) for t in tests) or \
            any(fnmatch.fnmatchcase(b, cited) for b in bare)
    return cited in tests or cited in bare


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("BUILD_DIR", "build")
    if not os.path.isabs(build):
        build = os.path.join(ROOT, build)
    tests, partial = real_tests(build)
    bare = {strip_instance_and_param(t) for t in tests}
    if partial:  # a TEST_PREFIX (asan.) before the sources' names of executables not built
        cmake = "".join(open(f, encoding="utf-8").read() for f in
                        glob.glob(os.path.join(ROOT, "tests", "**", "CMakeLists.txt"), recursive=True))
        for prefix in set(re.findall(r'TEST_PREFIX\s+"([^"]+)"', cmake)):
            bare |= {prefix + t for t in source_tests()}
    prefixes = {t.split(".", 1)[0] for t in tests if CTEST.match(t) or GTEST.match(t)}
    prefixes = {p for p in prefixes if p[:1].islower()}  # cli., asan.

    checked, missing = [], []
    for name, where in sorted(citations(doc_files()).items()):
        if CTEST.match(name) and not GTEST.match(name) and name.split(".", 1)[0] not in prefixes:
            continue  # a config key or a file name, not a ctest name
        checked.append(name)
        if not resolves(name, tests, bare):
            missing.append((name, where))
    for name, where in missing:
        at = ", ".join(f"{f}:{n}" for f, n in where)
        print(f"check_doc_tests: `{name}` is cited in {at} but is not a test of the suite",
              file=sys.stderr)
    print(f"check_doc_tests: {len(checked)} test names cited in README.md and docs/ checked "
          f"against {len(tests)} tests; {len(missing)} missing")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
