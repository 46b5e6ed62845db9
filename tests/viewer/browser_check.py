#!/usr/bin/env python3
"""A plan's page in a real browser: writes the page of a stored plan with
aobest-view, opens it in headless chromium at two times and checks that

  - the page reports status "ok" and no JavaScript error (#status, --dump-dom),
  - it drew the plan's N planning particles and the M fresh grasps asked for,
  - screenshots at the two times differ where the planning cloud is
    (the cloud's box on the screen at either time, as #status gives it);

and, with --camera and --target (a close-up linked by its URL,
#t=T&camera=x,y,z&target=x,y,z), that

  - the page's three.js camera is where the URL put it, looking at the
    target (read back from #status), and the screenshot from that URL
    differs from the default camera's;
  - the planning particles' contact points are drawn there (at least
    --min-contacts of them);
  - a bad camera in the URL is refused on the page by name and value
    (#message) and the default camera is kept.

--break writes a syntax error into the page's viewer script first: the
check must then fail on it, and the script exits 0 only if it does (the
test that the check can fail). Exits 77 (ctest: skipped) when chromium is
missing.
"""

import argparse
import html
import os
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib

SKIP = 77
# Headless without a GPU: WebGL through ANGLE's SwiftShader (software).
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--hide-scrollbars", "--window-size=900,560"]


class CheckFailed(Exception):
    pass


def fail(message):
    raise CheckFailed(message)


def chromium(binary, page, fragment, *extra):
    url = "file://" + os.path.abspath(page) + "#" + fragment
    started = time.monotonic()
    run = subprocess.run([binary, *CHROMIUM_FLAGS, *extra, url], capture_output=True, text=True, timeout=120)
    return run, time.monotonic() - started


def page_status(binary, page, fragment):
    run, seconds = chromium(binary, page, fragment, "--dump-dom")
    match = re.search(r'<div id="status"([^>]*)>([^<]*)', run.stdout)
    if match is None:
        fail("t: %s: no #status in the page chromium loaded (exit %d): %s" % (fragment, run.returncode, run.stderr[-400:]))
    attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', match.group(1)))
    attributes["text"] = match.group(2)
    message = re.search(r'<div id="message"[^>]*>([^<]*)', run.stdout)
    attributes["message"] = html.unescape(message.group(1)) if message else ""
    return attributes, seconds


def vector(text, what):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        values = []
    if len(values) != 3:
        fail("%s: '%s' is not three numbers x,y,z" % (what, text))
    return values


def close(a, b, tolerance=1e-5):
    return all(abs(x - y) <= tolerance * max(1.0, abs(y)) for x, y in zip(a, b))


def read_png(path):
    """RGB(A) pixels of an 8-bit, non-interlaced PNG: (width, height, channels, rows)."""
    with open(path, "rb") as f:
        blob = f.read()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    at, idat, header = 8, b"", None
    while at < len(blob):
        length, kind = struct.unpack(">I4s", blob[at:at + 8])
        chunk = blob[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace != 0:
        fail("%s: a PNG of depth %d, colour type %d, interlace %d is not read here" % (path, depth, colour, interlace))
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        filter_type = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            upper_left = previous[i - channels] if i >= channels else 0
            if filter_type == 1:
                line[i] = (line[i] + left) & 255
            elif filter_type == 2:
                line[i] = (line[i] + up) & 255
            elif filter_type == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif filter_type == 4:
                p = left + up - upper_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - upper_left)
                predictor = left if pa <= pb and pa <= pc else up if pb <= pc else upper_left
                line[i] = (line[i] + predictor) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


def changed_share(first, second, box=None):
    """Share of the pixels inside box (x0, y0, x1, y1; default the whole) that differ between two screenshots."""
    w, h, channels, a = read_png(first)
    w2, h2, channels2, b = read_png(second)
    if (w, h, channels) != (w2, h2, channels2):
        fail("the two screenshots differ in size")
    box = box or (0, 0, w, h)
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(w, box[2]), min(h, box[3])
    if x1 <= x0 or y1 <= y0:
        fail("the cloud's box %s lies outside the %dx%d screenshot" % (box, w, h))
    changed = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            pa = a[y][x * channels:x * channels + 3]
            pb = b[y][x * channels:x * channels + 3]
            changed += max(abs(pa[c] - pb[c]) for c in range(3)) > 24
    return changed / ((x1 - x0) * (y1 - y0)), (x0, y0, x1, y1)


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--view", required=True, help="the aobest-view program")
    parser.add_argument("--plan", required=True, help="a stored plan (PREFIX.json)")
    parser.add_argument("--work", required=True, help="a directory for the page and the screenshots")
    parser.add_argument("--fresh", type=int, default=5)
    parser.add_argument("--times", default="0,2", help="two times in seconds")
    parser.add_argument("--chromium", default=shutil.which("chromium") or shutil.which("chromium-browser"))
    parser.add_argument("--camera", help="x,y,z: a camera position to link to (metres)")
    parser.add_argument("--target", help="x,y,z: what that camera looks at (metres)")
    parser.add_argument("--camera-time", default="2", help="the time of the linked view in seconds")
    parser.add_argument("--min-contacts", type=int, default=1, help="contact points the linked view must draw")
    parser.add_argument("--break", dest="broken", action="store_true", help="inject a syntax error first")
    return parser.parse_args(argv)


def run_check(args):
    os.makedirs(args.work, exist_ok=True)
    page = os.path.join(args.work, "page.html")
    made = subprocess.run([args.view, "--plan", args.plan, "--fresh", str(args.fresh), "--threads", "2",
                           "--html", page], capture_output=True, text=True)
    print(made.stdout.strip())
    if made.returncode != 0:
        fail("aobest-view exited %d: %s" % (made.returncode, made.stderr.strip()))
    with open(page, encoding="utf-8") as f:
        text = f.read()
    particles = int(re.search(r'"particles":"([0-9]+)"', text).group(1))
    if args.broken:
        marker = "// The plan page's viewer"
        if marker not in text:
            fail("the page holds no viewer script to break")
        with open(page, "w", encoding="utf-8") as f:
            f.write(text.replace(marker, "this is not ( javascript\n" + marker, 1))
        print("broke the page: a syntax error before the viewer script")

    times = args.times.split(",")
    boxes = []
    for t in times:
        status, seconds = page_status(args.chromium, page, "t=" + t)
        print("t = %s s: status %r, errors %s, particles drawn %s of %d, fresh grasps drawn %s of %d, cloud box %s "
              "(loaded in %.2f s)" % (t, status.get("status"), status.get("errors"), status.get("particles-drawn"),
                                      particles, status.get("fresh-drawn"), args.fresh, status.get("cloud-box"), seconds))
        if status.get("status") != "ok":
            fail("t = %s s: the page's status is %r, not 'ok': %s" % (t, status.get("status"), status["text"]))
        if status.get("errors") != "0":
            fail("t = %s s: %s JavaScript errors" % (t, status.get("errors")))
        if status.get("particles-drawn") != str(particles):
            fail("t = %s s: %s planning particles drawn, the plan has %d" % (t, status.get("particles-drawn"), particles))
        if status.get("fresh-drawn") != str(args.fresh):
            fail("t = %s s: %s fresh grasps drawn, %d asked for" % (t, status.get("fresh-drawn"), args.fresh))
        boxes.append([int(v) for v in status["cloud-box"].split(",")])

    shots = []
    for t in times:
        shot = os.path.join(args.work, "t%s.png" % t)
        if os.path.exists(shot):
            os.remove(shot)
        run, _ = chromium(args.chromium, page, "t=" + t, "--screenshot=" + shot)
        if not os.path.exists(shot):
            fail("no screenshot at t = %s s: %s" % (t, run.stderr[-400:]))
        shots.append(shot)
    for t, box in zip(times, boxes):
        share, region = changed_share(shots[0], shots[1], box)
        print("pixels changed between t = %s s and t = %s s inside the cloud's box at t = %s s %s: %.1f %%"
              % (times[0], times[1], t, region, 100 * share))
        if share < 0.05:
            fail("the screenshots hardly differ where the cloud was at t = %s s (%.1f %% of its box)" % (t, 100 * share))
    if args.camera or args.target:
        check_linked_camera(args, page)


def shoot(args, page, fragment, name):
    shot = os.path.join(args.work, name)
    if os.path.exists(shot):
        os.remove(shot)
    run, _ = chromium(args.chromium, page, fragment, "--screenshot=" + shot)
    if not os.path.exists(shot):
        fail("no screenshot of #%s: %s" % (fragment, run.stderr[-400:]))
    return shot


def check_linked_camera(args, page):
    if not (args.camera and args.target):
        fail("--camera and --target go together")
    camera, target = vector(args.camera, "--camera"), vector(args.target, "--target")
    t = args.camera_time
    fragment = "t=%s&camera=%s&target=%s" % (t, args.camera, args.target)
    status, _ = page_status(args.chromium, page, fragment)
    print("#%s: status %r, camera %s, target %s, %s contact points drawn (%s N), message %r"
          % (fragment, status.get("status"), status.get("camera"), status.get("target"), status.get("contacts-drawn"),
             status.get("contact-force"), status["message"]))
    if status.get("status") != "ok" or status.get("url-errors") != "0":
        fail("#%s: status %r with %s URL errors: %s" % (fragment, status.get("status"), status.get("url-errors"),
                                                       status["message"] or status["text"]))
    if not close(vector(status.get("camera", ""), "the page's camera"), camera):
        fail("the page's camera is at %s, the URL put it at %s" % (status.get("camera"), args.camera))
    if not close(vector(status.get("target", ""), "the page's target"), target):
        fail("the page's camera looks at %s, the URL said %s" % (status.get("target"), args.target))
    if int(status.get("contacts-drawn", "0")) < args.min_contacts:
        fail("#%s: %s contact points drawn, at least %d expected" % (fragment, status.get("contacts-drawn"),
                                                                   args.min_contacts))
    default, _ = page_status(args.chromium, page, "t=" + t)
    linked_shot = shoot(args, page, fragment, "linked.png")
    default_shot = shoot(args, page, "t=" + t, "default-camera.png")
    share, _ = changed_share(linked_shot, default_shot)
    print("pixels changed between the linked camera's screenshot and the default camera's: %.1f %%" % (100 * share))
    if share < 0.2:
        fail("the screenshot from the linked camera hardly differs from the default camera's (%.1f %%)" % (100 * share))

    bad = "t=%s&camera=1,2&target=%s" % (t, args.target)
    refused, _ = page_status(args.chromium, page, bad)
    print("#%s: status %r, camera %s, message %r" % (bad, refused.get("status"), refused.get("camera"),
                                                   refused["message"]))
    if refused.get("status") != "ok" or refused.get("url-errors") != "1":
        fail("#%s: status %r with %s URL errors, not 'ok' with one" % (bad, refused.get("status"),
                                                                      refused.get("url-errors")))
    if "camera: value '1,2'" not in refused["message"]:
        fail("#%s: the page's message %r does not name camera and its value '1,2'" % (bad, refused["message"]))
    if refused.get("camera") != default.get("camera") or refused.get("target") != default.get("target"):
        fail("#%s: the camera moved to %s looking at %s; the default is %s looking at %s"
             % (bad, refused.get("camera"), refused.get("target"), default.get("camera"), default.get("target")))


def main():
    args = parse(sys.argv[1:])
    if not args.chromium:
        print("SKIPPED: chromium is not installed (Debian: apt-get install chromium; bash cmake/install-deps.sh)")
        return SKIP
    try:
        run_check(args)
    except CheckFailed as failure:
        print("viewer check FAILED: %s" % failure)
        if args.broken and "SyntaxError" in str(failure):
            print("as it must: the broken page fails the check")
            return 0
        return 1
    if args.broken:
        print("the broken page PASSED the check: the check cannot see a broken page")
        return 1
    print("viewer check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
