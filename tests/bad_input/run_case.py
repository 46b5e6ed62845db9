#!/usr/bin/env python3
"""Runs one case of the bad-input suite (tests/bad_input/cases.txt).

A case is a tool, a scene made from a shipped one by a few edits, and the
words its refusal must contain. The case passes when the tool exits with
status 2 (a refusal, not a signal), within the hang guard, before any
planning (the commands ask for 30 s of it), having written nothing and
changed no file it was given, and its standard error holds every word; a
refusal of a scene file must also give the file and a line.

    run_case.py CASES NAME --bin DIR --scenes DIR --files DIR --work DIR
"""

import argparse
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time

TOOLS = {"plan": "aobest-plan", "bench": "aobest-bench", "campaign": "aobest-campaign", "view": "aobest-view",
         "demo": "aobest-demo"}
DEFAULT_COMMAND = "plan {scene} --time 30 --out {out}"
HANG_GUARD_S = 10.0


def read_cases(path):
    cases = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            columns = [c.strip() for c in line.rstrip("\n").split(" | ")]
            if len(columns) != 4:
                sys.exit(f"{path}:{number}: a case has 4 columns (name | command | edits | words), "
                         f"this line has {len(columns)}")
            name, command, edits, words = columns
            if name in cases:
                sys.exit(f"{path}:{number}: case '{name}' is defined twice")
            cases[name] = (command or DEFAULT_COMMAND, edits, words)
    return cases


def split_path(path):
    """'environment.boxes[0].position_m' -> ['environment', 'boxes', 0, 'position_m']."""
    keys = []
    for part in path.split("."):
        match = re.fullmatch(r"([^\[\]]*)((?:\[\d+\])*)", part)
        if match is None:
            sys.exit(f"bad member path '{path}'")
        if match.group(1):
            keys.append(match.group(1))
        keys += [int(i) for i in re.findall(r"\[(\d+)\]", match.group(2))]
    return keys


def with_fixtures(value, files):
    """Strings '@NAME' become the absolute path of the fixture file NAME."""
    if isinstance(value, str) and value.startswith("@"):
        return os.path.join(files, value[1:])
    if isinstance(value, list):
        return [with_fixtures(v, files) for v in value]
    if isinstance(value, dict):
        return {k: with_fixtures(v, files) for k, v in value.items()}
    return value


def make_scene(edits, scenes, files, target):
    """Writes the case's scene file to `target` and copies its fixtures beside
    it; returns whether the scene was edited (its refusal must then give a line)."""
    base, document, raw = "peg-3d", None, None
    operations = [e.strip() for e in edits.split(" && ") if e.strip()]
    for op in operations:
        if op.startswith("copy "):
            source = os.path.join(files, op[5:].strip())
            shutil.copyfile(source, os.path.join(os.path.dirname(target), os.path.basename(source)))
    operations = [op for op in operations if not op.startswith("copy ")]
    if not operations:
        return False
    edited = operations != ["unchanged"]
    for op in operations:
        if op.startswith("base "):
            base = op[5:].strip()
    source = os.path.join(scenes, base + ".json")
    with open(source, encoding="utf-8") as f:
        document = json.load(f)
    # Mesh paths are relative to the shipped scene; the copy lives elsewhere.
    for owner in ("part", "environment"):
        for mesh in document.get(owner, {}).get("meshes", []):
            mesh["path"] = os.path.join(scenes, mesh["path"])
    for op in operations:
        if op.startswith("base ") or op == "unchanged":
            continue
        if op.startswith("raw "):
            with open(os.path.join(files, op[4:].strip()), "rb") as f:
                raw = f.read()
        elif op.startswith("nested "):
            raw = b"[" * int(op[7:])
        elif op.startswith("delete "):
            keys = split_path(op[7:].strip())
            parent = document
            for k in keys[:-1]:
                parent = parent[k]
            del parent[keys[-1]]
        elif " = " in op:
            path, value = op.split(" = ", 1)
            keys = split_path(path.strip())
            parent = document
            for k in keys[:-1]:
                parent = parent.setdefault(k, {}) if isinstance(parent, dict) else parent[k]
            parent[keys[-1]] = with_fixtures(json.loads(value), files)
        else:
            sys.exit(f"unknown edit '{op}' (base NAME, raw FILE, nested DEPTH, delete PATH, PATH = JSON, "
                     f"unchanged, copy FILE)")
    with open(target, "wb") as f:
        f.write(raw if raw is not None else json.dumps(document, indent=2).encode("utf-8"))
    return edited


def contents(paths):
    """The bytes of each regular file among `paths`."""
    out = {}
    for path in paths:
        if os.path.isfile(path):
            with open(path, "rb") as f:
                out[path] = f.read()
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cases")
    parser.add_argument("name")
    parser.add_argument("--bin", required=True)
    parser.add_argument("--scenes", required=True)
    parser.add_argument("--files", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()

    command, edits, words = read_cases(args.cases)[args.name]
    work = os.path.join(args.work, args.name)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    scene = os.path.join(work, "scene.json")
    edited = make_scene(edits, args.scenes, args.files, scene)
    fifo = os.path.join(work, "fifo")
    if "{fifo}" in command:
        os.mkfifo(fifo)
    before = set(os.listdir(work))

    places = {"scene": scene, "out": os.path.join(work, "out"), "fifo": fifo, "dir": work,
              "files": args.files, "scenes": args.scenes}
    argv = [a.format(**places) for a in shlex.split(command)]
    # The files in the case's directory and those the command names (a
    # shipped scene): a refusal leaves each byte for byte as it was.
    given = [os.path.join(work, name) for name in os.listdir(work)] + [os.path.join(work, a) for a in argv[1:]]
    before_bytes = contents(given)
    tool = TOOLS.get(argv[0])
    if tool is None:
        sys.exit(f"unknown tool '{argv[0]}' (one of {', '.join(TOOLS)})")
    argv[0] = os.path.join(args.bin, tool)
    print("$", shlex.join(argv))

    started = time.monotonic()
    try:
        run = subprocess.run(argv, capture_output=True, text=True, errors="replace", timeout=HANG_GUARD_S,
                             stdin=subprocess.DEVNULL, cwd=work)
    except subprocess.TimeoutExpired:
        sys.exit(f"FAIL: still running after {HANG_GUARD_S} s (a hang, or planning before refusing)")
    elapsed = time.monotonic() - started
    print(run.stderr, end="")
    print(f"exit status {run.returncode} after {elapsed:.3f} s")

    failures = []
    if run.returncode < 0:
        failures.append(f"killed by signal {-run.returncode}")
    elif run.returncode != 2:
        failures.append(f"exit status {run.returncode}, a refusal exits with 2")
    for word in [w.strip() for w in words.split(" && ") if w.strip()]:
        word = word.format(**places)
        if word not in run.stderr:
            failures.append(f"the error does not say '{word}'")
    if edited and not re.search(re.escape(scene) + r":\d+", run.stderr):
        failures.append(f"the error does not give the scene file and a line ({scene}:LINE)")
    written = sorted(set(os.listdir(work)) - before)
    if written:
        failures.append(f"it wrote {', '.join(written)}")
    for path, data in before_bytes.items():
        if contents([path]).get(path) != data:
            failures.append(f"it changed {path}")
    for failure in failures:
        print("FAIL:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
