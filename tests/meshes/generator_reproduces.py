#!/usr/bin/env python3
"""The shipped STL files are what examples/scenes/meshes/make_meshes.py writes:
runs it into a fresh directory and compares every file byte for byte.

  generator_reproduces.py MESHES_DIR SCRATCH_DIR
"""

import filecmp
import os
import shutil
import subprocess
import sys


def main():
    meshes, scratch = sys.argv[1], sys.argv[2]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    subprocess.run([sys.executable, os.path.join(meshes, "make_meshes.py"), scratch], check=True)
    written = sorted(os.listdir(scratch))
    shipped = sorted(f for f in os.listdir(meshes) if f.endswith(".stl"))
    if written != shipped:
        sys.exit("the generator writes %s, the directory ships %s" % (written, shipped))
    for name in written:
        if not filecmp.cmp(os.path.join(scratch, name), os.path.join(meshes, name), shallow=False):
            sys.exit("%s differs from what make_meshes.py writes" % name)
    print("%d STL files as make_meshes.py writes them" % len(written))


if __name__ == "__main__":
    main()
