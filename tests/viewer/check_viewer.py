#!/usr/bin/python3
"""The grasp viewer page in headless Chromium (run by CTest; exit 77 = skipped).

usage: check_viewer.py QUADGRASP_CLI SOURCE_DIR WORK_DIR

Checks, on the demo bottle (plan --html and view --grasps) and on the YCB soup can scan:
- the page holds no external URL (http://, https://, or a protocol-relative //host in src,
  href, url() or import);
- it loads without a script error (the page's error sink #qg-errors stays empty, and
  Chromium's console log has no error) and records its first frame (data-first-frame-ms);
- it draws the object: a screenshot of the page without grasps has at least
  MIN_OBJECT_FRACTION of the 3-D view's pixels in the surfaces' colours;
- #grasp=2 selects rank 2 (data-selected) and changes the picture by at least
  MIN_CHANGED_FRACTION of the view's pixels.
"""
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

import numpy as np

SKIP = 77
WINDOW = (1000, 700)   # px, the screenshots' window
PANEL_WIDTH = 400      # px, the side panel (page.html's #qg-panel); the 3-D view is left of it
# A sphere-like object at the default camera covers some 5-15 % of the view; 1 % means it drew.
MIN_OBJECT_FRACTION = 0.01
# Another grasp re-frames the camera and moves the gripper: far more than 1 % of the pixels.
MIN_CHANGED_FRACTION = 0.01
HUE_TOLERANCE = 12.0   # degrees: Lambert shading scales a colour, keeping its hue
MIN_SATURATION = 0.2   # the background and the grey gripper/unassigned faces are below this

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--hide-scrollbars"]

EXTERNAL_URL = re.compile(
    r"https?://|(?:src|href|action)\s*=\s*[\"']?//|url\(\s*[\"']?//|import\s*\(?\s*[\"']//",
    re.IGNORECASE)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args, **kw):
    result = subprocess.run(args, capture_output=True, text=True, timeout=600, **kw)
    return result


def read_png(path):
    """RGB array of an 8-bit RGB or RGBA PNG (what Chromium writes), no interlace."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + ": not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                fail(path + ": unsupported PNG (depth %d, colour type %d)" % (depth, color))
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    out = bytearray(height * stride)
    prev = bytearray(stride)
    for y in range(height):  # undo the PNG filters (RFC 2083, 6)
        base = y * (stride + 1)
        f, line = raw[base], raw[base + 1:base + 1 + stride]
        cur = bytearray(line)
        if f == 1:
            for x in range(channels, stride):
                cur[x] = (cur[x] + cur[x - channels]) & 255
        elif f == 2:
            for x in range(stride):
                cur[x] = (cur[x] + prev[x]) & 255
        elif f == 3:
            for x in range(stride):
                a = cur[x - channels] if x >= channels else 0
                cur[x] = (cur[x] + ((a + prev[x]) >> 1)) & 255
        elif f == 4:
            for x in range(stride):
                a = cur[x - channels] if x >= channels else 0
                b = prev[x]
                c = prev[x - channels] if x >= channels else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                cur[x] = (cur[x] + (a if pa <= pb and pa <= pc else (b if pb <= pc else c))) & 255
        out[y * stride:(y + 1) * stride] = cur
        prev = cur
    out = np.frombuffer(bytes(out), dtype=np.uint8).astype(np.int32)
    return out.reshape(height, width, channels)[:, :, :3]


def hue_saturation(rgb):
    rgb = rgb.astype(np.float64) / 255.0
    mx, mn = rgb.max(axis=-1), rgb.min(axis=-1)
    d = np.where(mx - mn == 0, 1e-9, mx - mn)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    h = np.where(mx == r, (g - b) / d % 6, np.where(mx == g, (b - r) / d + 2, (r - g) / d + 4))
    s = np.where(mx == 0, 0, (mx - mn) / np.where(mx == 0, 1, mx))
    return 60.0 * h, s


def page_data(html):
    m = re.search(r'<script type="application/json" id="qg-data">(.*?)</script>', html, re.S)
    if not m:
        fail("the page has no qg-data block")
    return json.loads(m.group(1))


def chromium_dom(page, fragment=""):
    profile = tempfile.mkdtemp()
    try:
        url = "file://" + os.path.abspath(page) + (("#" + fragment) if fragment else "")
        r = run(["chromium"] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile,
                "--window-size=%d,%d" % WINDOW, "--enable-logging=stderr", "--v=0",
                "--dump-dom", url])
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    return r.stdout, r.stderr


def check_loads(page, fragment=""):
    dom, log = chromium_dom(page, fragment)
    errors = re.search(r'<pre id="qg-errors">(.*?)</pre>', dom, re.S)
    if errors is None:
        fail(page + ": the page did not render its panel:\n" + dom[:2000])
    if errors.group(1).strip():
        fail(page + ": script errors: " + errors.group(1))
    console = [l for l in log.splitlines() if ":CONSOLE" in l and
               re.search(r"error|uncaught", l, re.I) and "GL Driver Message" not in l]
    if console:
        fail(page + ": console errors:\n" + "\n".join(console))
    frame = re.search(r'data-first-frame-ms="([0-9.]+)"', dom)
    if not frame:
        fail(page + ": no first frame recorded")
    selected = re.search(r'data-selected="([0-9]*)"', dom)
    return float(frame.group(1)), selected.group(1) if selected else ""


def screenshot(source_dir, page, png, fragment=""):
    args = [os.path.join(source_dir, "scripts", "screenshot.sh"), page, png,
            "%dx%d" % WINDOW] + ([fragment] if fragment else [])
    r = run(args)
    if r.returncode != 0:
        fail("screenshot.sh failed: " + r.stderr)
    return read_png(png)[:, :WINDOW[0] - PANEL_WIDTH]


def check_no_url(page):
    html = open(page, encoding="utf-8").read()
    m = EXTERNAL_URL.search(html)
    if m:
        fail(page + ": external URL at %d: %r" % (m.start(), html[max(0, m.start() - 40):m.end() + 40]))
    return html


def object_fraction(view, surfaces):
    hue, sat = hue_saturation(view)
    match = np.zeros(hue.shape, dtype=bool)
    for s in surfaces:
        sh, ss = hue_saturation(np.array([[s["color"]]], dtype=np.uint8))
        if ss[0, 0] < MIN_SATURATION:
            continue
        dh = np.abs((hue - sh[0, 0] + 180.0) % 360.0 - 180.0)
        match |= (dh < HUE_TOLERANCE) & (sat >= MIN_SATURATION)
    return match.mean()


def cli(quadgrasp, *args):
    r = run([quadgrasp] + list(args))
    if r.returncode not in (0, 5):
        fail("quadgrasp " + " ".join(args) + " exited %d: %s" % (r.returncode, r.stderr))
    return r


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    quadgrasp, source_dir, work = sys.argv[1:]
    if shutil.which("chromium") is None:
        print("SKIP: chromium is not installed (Debian: apt-get install chromium; "
              "scripts/install-deps.sh installs it)")
        return SKIP
    os.makedirs(work, exist_ok=True)
    demo = os.path.join(source_dir, "data", "models", "demo_bottle.stl")
    soup = os.path.join(source_dir, "tests", "data", "ycb", "005_tomato_soup_can.ply")
    plan = os.path.join(work, "demo_plan.json")
    from_plan = os.path.join(work, "demo_plan_view.html")
    cli(quadgrasp, "plan", "--out", plan, "--html", from_plan)
    demo_view = os.path.join(work, "demo_view.html")
    cli(quadgrasp, "view", demo, "--unit", "m", "--grasps", plan, "--out", demo_view)
    bare = os.path.join(work, "demo_bare.html")
    cli(quadgrasp, "view", demo, "--unit", "m", "--out", bare)
    soup_plan = os.path.join(work, "soup_plan.json")
    soup_view = os.path.join(work, "soup_view.html")
    cli(quadgrasp, "plan", soup, "--out", soup_plan)
    cli(quadgrasp, "view", soup, "--grasps", soup_plan, "--out", soup_view)

    for page in (from_plan, demo_view, bare, soup_view):
        check_no_url(page)
        ms, _ = check_loads(page)
        print("ok: %s loads without error, first frame at %.0f ms" % (os.path.basename(page), ms))

    data = page_data(open(bare, encoding="utf-8").read())
    fraction = object_fraction(screenshot(source_dir, bare, os.path.join(work, "bare.png")),
                               data["surfaces"])
    print("object pixels in surface colours: %.3f of the view" % fraction)
    if fraction < MIN_OBJECT_FRACTION:
        fail("the object is not drawn (%.4f < %.2f of the view)" % (fraction, MIN_OBJECT_FRACTION))

    grasps = page_data(open(demo_view, encoding="utf-8").read())["grasps"]
    if len(grasps) < 2:
        fail("the demo plan gives fewer than 2 feasible grasps")
    _, selected = check_loads(demo_view, "grasp=2")
    if selected != "2":
        fail("#grasp=2 selected %r" % selected)
    first = screenshot(source_dir, demo_view, os.path.join(work, "grasp1.png"))
    second = screenshot(source_dir, demo_view, os.path.join(work, "grasp2.png"), "grasp=2")
    changed = (np.abs(first - second).sum(axis=-1) > 0).mean()
    print("#grasp=2 changed %.3f of the view's pixels" % changed)
    if changed < MIN_CHANGED_FRACTION:
        fail("#grasp=2 did not change the picture (%.4f)" % changed)
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
