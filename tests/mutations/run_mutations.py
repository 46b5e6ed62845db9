#!/usr/bin/env python3
"""Shows that tests fail on a deliberately broken build (mutations.txt).

    python3 tests/mutations/run_mutations.py [--work DIR]

Copies the working tree (the files git knows) to DIR (default: a fresh
temporary directory), configures a Release build there, and for each line of
mutations.txt: builds its targets and runs its tests unbroken (they must
pass), applies the mutation, builds and runs them again (one must fail),
and restores the file. Prints one verdict a line and exits 1 unless every
mutation was caught. Takes about ten minutes on two cores.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def read_mutations(path):
    mutations = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split(" | ")
            if len(fields) != 5:
                sys.exit("%s:%d: expected 5 fields split by ' | ', got %d" % (path, number, len(fields)))
            tests, targets, file, text, replacement = fields
            mutations.append({"line": number, "tests": tests.split(), "targets": [] if targets == "-" else targets.split(),
                              "file": file, "text": text, "replacement": replacement})
    return mutations


def run(command, cwd, log):
    log.write("$ %s\n" % " ".join(command))
    log.flush()
    return subprocess.run(command, cwd=cwd, stdout=log, stderr=subprocess.STDOUT).returncode


def copy_tree(work):
    files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True, stdout=subprocess.PIPE).stdout
    for name in files.decode().split("\0"):
        if not name or not os.path.isfile(os.path.join(ROOT, name)):
            continue
        os.makedirs(os.path.dirname(os.path.join(work, name)) or work, exist_ok=True)
        shutil.copy2(os.path.join(ROOT, name), os.path.join(work, name))


def tests_pass(work, build, mutation, log):
    """Builds the mutation's targets and runs its tests in order: True when all pass."""
    for target in mutation["targets"]:
        if run(["cmake", "--build", build, "-j2", "--target", target], work, log) != 0:
            return False
    for test in mutation["tests"]:
        if run(["ctest", "--test-dir", build, "--output-on-failure", "-R", "^%s$" % test.replace(".", "\\.")],
               work, log) != 0:
            return False
    return True


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--work", help="directory to copy the tree to (emptied first)")
    args = parser.parse_args()
    work = args.work or tempfile.mkdtemp(prefix="aobest-mutations-")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    copy_tree(work)
    build = os.path.join(work, "build")
    log_path = os.path.join(work, "mutations.log")
    caught = 0
    mutations = read_mutations(os.path.join(HERE, "mutations.txt"))
    with open(log_path, "w", encoding="utf-8") as log:
        if run(["cmake", "-S", work, "-B", build, "-DCMAKE_BUILD_TYPE=Release"], work, log) != 0:
            sys.exit("configuring failed; see " + log_path)
        for m in mutations:
            what = "%s (mutations.txt:%d, %s)" % (" ".join(m["tests"]), m["line"], m["file"])
            start = time.time()
            if not tests_pass(work, build, m, log):
                print("NOT SHOWN  %s: fails on the unbroken build" % what)
                continue
            path = os.path.join(work, m["file"])
            with open(path, encoding="utf-8") as f:
                original = f.read()
            if original.count(m["text"]) != 1:
                print("NOT SHOWN  %s: the text occurs %d times, not once" % (what, original.count(m["text"])))
                continue
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m["text"], m["replacement"]))
            log.write("--- mutated %s\n" % m["file"])
            broken_passes = tests_pass(work, build, m, log)
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
            if broken_passes:
                print("MISSED     %s: passes on the broken build" % what)
            else:
                caught += 1
                print("CAUGHT     %s: passes unbroken, fails broken (%.0f s)" % (what, time.time() - start))
            sys.stdout.flush()
    print("%d of %d mutations caught; log: %s" % (caught, len(mutations), log_path))
    return 0 if caught == len(mutations) else 1


if __name__ == "__main__":
    sys.exit(main())
