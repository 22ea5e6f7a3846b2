"""The Transform view in a real VS Code (code-server, headless Chromium, WebGL on SwiftShader),
debugging tests/vscode/view_scene.cpp under GDB 18's DAP and lldb-vscode-16.

The checks read the picture itself: the view's test hook says where its own camera projects a
world point, and the canvas's colour there must be the colour of what the value puts there
(computed here from the values' definitions with numpy, not from the view's numbers): the
x-axis of ``T=(1, 2, 3) R=(0°, 0°, 30°) S=(2, 3, 4)`` red where the rotated, scaled x-axis
lies and not where an unrotated one would; a perspective matrix's near and far planes at the
depths its parameters give; 1000 instances as 1000 points, the planted mirrored one red; a
million as a sample, the planted anomaly off the sample's grid among its points; a lookAt
view matrix as a camera at its eye, its "up" triangle above its line of sight.
Times of each stage of an update are printed and written to view-times.json beside the
screenshots (never asserted: bench/bench_view.py measures them on their own).  With
$MATRIX_SCREENSHOTS set, the pictures are copied there (the README's).
"""

import json

import glob
import math
import os
import re
import shutil
import subprocess
import sys

import numpy
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
for _directory in ("gdb", "lldb"):
    sys.path.insert(0, os.path.join(os.path.dirname(HERE), _directory))

import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import vscode_harness  # noqa: E402
from vscode_harness import ROOT  # noqa: E402

SOURCE = os.path.join(HERE, "view_scene.cpp")
SCREENSHOTS = os.environ.get("MATRIX_SCREENSHOTS")
RED, GREEN, BLUE = (255, 0, 0), (0, 192, 0), (0, 0, 255)
NEAR, FAR, POINT = (255, 140, 0), (142, 36, 170), (30, 136, 229)
CAMERA = (0, 137, 123)
# the view's drawing of a camera (media/view.js): the image rectangle SIZE (a fifth of the
# eye's distance from the origin, at least 0.5) ahead of the eye, 0.45 * SIZE high each side
# of its line of sight; the "up" triangle on its top edge, 0.6 half-heights high
CAMERA_HALF_HEIGHT, CAMERA_UP_HEIGHT = 0.45, 0.6
SAMPLE = 200000  # the view asks for --sample 200000
TIMEOUT_SETTING = "matrixPrinters.transformView.timeout"


def _planted(name="planted"):
    with open(SOURCE, encoding="utf-8") as handle:
        return int(re.search(r"^int %s = (\d+);" % name, handle.read(), re.M).group(1))


def _look_at(eye, centre, up):
    """The camera glm::lookAt(eye, centre, up) describes: its eye, forward, up and right."""
    eye = numpy.asarray(eye, dtype=float)
    forward = numpy.asarray(centre, dtype=float) - eye
    forward /= numpy.linalg.norm(forward)
    right = numpy.cross(forward, up)
    right /= numpy.linalg.norm(right)
    return {"eye": eye, "forward": forward, "right": right, "up": numpy.cross(right, forward)}


VIEW_CAMERA = _look_at([-3, 2, 4], [1, 0, 0], [0, 1, 0])  # view_scene.cpp's `view`


def _camera_size(camera):
    return max(0.2 * float(numpy.linalg.norm(camera["eye"])), 0.5)


def _up_triangle(camera, backwards=False):
    """The middle of the camera's "up" triangle (of a camera looking the other way: BACKWARDS):
    two corners on the image's top edge, the third CAMERA_UP_HEIGHT half-heights above."""
    size = _camera_size(camera)
    centre = camera["eye"] + (-size if backwards else size) * camera["forward"]
    middle = CAMERA_HALF_HEIGHT * size * (2 + (1 + CAMERA_UP_HEIGHT)) / 3
    return [float(v) for v in centre + middle * camera["up"]]


def _rotation(axis, degrees):
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return {"y": numpy.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": numpy.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def _instance(i):
    """view_scene.cpp's instance(i): its translation."""
    return [i % 10, (i // 10) % 10, i // 100]


def _along(origin, column, fraction=0.8):
    return [float(v) for v in numpy.asarray(origin) + fraction * numpy.asarray(column)]


def _probes():
    raw_t = numpy.array([1.0, 2.0, 3.0])
    raw_linear = _rotation("z", 30) @ numpy.diag([2.0, 3.0, 4.0])
    tan = math.tan(math.radians(30))  # perspective(60°, 4/3, 1, 10): half the fovy
    spin = _rotation("y", 45)
    flat = numpy.array([[math.cos(math.pi / 6), -math.sin(math.pi / 6)],
                        [math.sin(math.pi / 6), math.cos(math.pi / 6)]]) @ numpy.diag([2.0, 1.0])
    planted = _planted()
    return [
        {"how": "variables", "expression": "raw", "shot": "view-frame", "probes": {
            "x": _along(raw_t, raw_linear[:, 0]), "y": _along(raw_t, raw_linear[:, 1]),
            "unrotated x": _along(raw_t, [2.0, 0.0, 0.0])}},
        {"how": "variables", "expression": "instances", "shot": "view-scan",
         "probes": {"planted": [float(v) for v in _instance(planted)],
                    "ordinary": [float(v) for v in _instance(5)]},
         "pick": [float(v) for v in _instance(planted)]},
        {"how": "watch", "expression": "mirrored", "shot": "view-mirrored"},
        {"how": "command", "expression": "projection", "shot": "view-frustum", "probes": {
            "near top": [0.0, tan * 1, -1.0], "far top": [0.0, tan * 10, -10.0],
            "beyond far": [0.0, tan * 15, -15.0]}},
        {"how": "command", "expression": "box"},
        {"how": "command", "expression": "view", "shot": "view-camera", "probes": {
            "up": _up_triangle(VIEW_CAMERA), "backwards up": _up_triangle(VIEW_CAMERA, True)}},
        {"how": "command", "expression": "spin", "probes": {"x": _along([0, 0, 0], spin[:, 0])}},
        {"how": "command", "expression": "flat", "shot": "view-2d", "probes": {
            "x": _along([1.0, 1.0, 0.0], list(flat[:, 0]) + [0.0])}},
        {"how": "command", "expression": "broken"},
        {"how": "command", "expression": "counter"},
        {"how": "command", "expression": "crowd"},
        {"how": "command", "expression": "multitude", "shot": "view-sampled",
         "probes": {"planted": [float(v) for v in _instance(_planted("planted_far"))]}},
    ]


def _near(colour, wanted, tolerance=70):
    return all(abs(a - b) <= tolerance for a, b in zip(colour, wanted))


def _shows(probe, wanted):
    return any(_near(colour, wanted) for colour in probe["colours"])


@pytest.fixture(scope="module")
def program(tmp_path_factory):
    output = str(tmp_path_factory.mktemp("view") / "view_scene")
    subprocess.run(["g++", "-g", "-O0", "-std=c++17", "-I/usr/include/eigen3", "-o", output,
                    SOURCE], check=True, timeout=300)
    return output


def _configuration(adapter, program):
    if adapter == "gdb-dap":
        gdb = gdb_harness.gdb18()
        if not gdb:
            pytest.skip(gdb_harness.SKIP_REASONS["gdb18"])
        return {"name": "view (GDB DAP)", "type": "gdb-dap", "request": "launch",
                "program": program, "cwd": ROOT, "gdbPath": gdb}
    path = shutil.which(lldb_harness.LLDB_VSCODE)
    if not path:
        pytest.skip("lldb-vscode-16 not found (apt-get install lldb-16)")
    return {"name": "view (lldb-dap)", "type": "lldb-dap", "request": "launch",
            "program": program, "cwd": ROOT, "debugAdapterExecutable": path}


def _extension_errors(code_server):
    """Errors the extension host logged from the Transform view's code."""
    found = []
    for log in glob.glob(os.path.join(code_server.user_data, "logs", "**", "*.log"),
                         recursive=True):
        with open(log, encoding="utf-8", errors="replace") as handle:
            found += [line for line in handle if "transform_view" in line or
                      ("matrix-printers" in line and "[error]" in line)]
    return found


# the README's pictures: (view, adapter)
README_PICTURES = {("view-frame", "gdb-dap"), ("view-mirrored", "lldb-dap"),
                   ("view-frustum", "gdb-dap"), ("view-scan", "lldb-dap"),
                   ("view-step", "gdb-dap"), ("view-2d", "lldb-dap"),
                   ("view-camera", "gdb-dap"), ("view-sampled", "lldb-dap")}


def _keep_pictures(result, adapter):
    if not SCREENSHOTS:
        return
    os.makedirs(SCREENSHOTS, exist_ok=True)
    for path in result["screenshots"]:
        view = re.search(r"-(view-[\w-]+)\.png$", path)
        if view and (view.group(1), adapter) in README_PICTURES:
            shutil.copyfile(path, os.path.join(SCREENSHOTS, "vscode-%s-%s.png"
                                               % (view.group(1), adapter)))


def _times(adapter, result):
    """Each stage of the updates, in ms: the debugger's answer to evaluate (the command and its
    transport), reading it in the extension host, passing it to the webview, drawing; and the
    updates after a step against the Variables view's own."""
    views, times = result["views"], {"adapter": adapter}
    for name in ("raw", "crowd", "multitude"):
        state = views[name]["state"]
        stages = state["stages"] or {}
        times[name] = {"shown after the command": views[name]["ms"],
                       "debugger (evaluate)": stages.get("evaluateMs"),
                       "bytes": stages.get("bytes"),
                       "extension host (parse)": stages.get("parseMs"),
                       "to the webview": state["transferMs"], "drawing": state["lastDrawMs"],
                       "points": state["points"],
                       "longest wait for the page": views[name]["watch"].get("longestMs")}
    step, many = result["step"], result["stepMany"]
    times["step"] = {"one matrix: key to drawn": step["viewMs"],
                     "one matrix: stop to drawn": step["state"]["lastStopToDrawnMs"],
                     "Variables view: key to shown": step["variablesMs"],
                     "100 000 elements: key to drawn": many["viewMs"],
                     "100 000 elements: stop to drawn": many["state"]["lastStopToDrawnMs"]}
    if step["variablesMs"]:
        times["step"]["ratio one matrix / Variables"] = round(
            step["viewMs"] / step["variablesMs"], 2)
        times["step"]["ratio 100 000 / Variables"] = round(
            many["viewMs"] / step["variablesMs"], 2)
    return times


def _report_times(adapter, result, shots):
    times = _times(adapter, result)
    print("\n" + json.dumps(times, indent=1))
    with open(os.path.join(shots, "view-times.json"), "w", encoding="utf-8") as handle:
        json.dump(times, handle, indent=1)


@pytest.mark.parametrize("adapter", ["gdb-dap", "lldb-dap"])
def test_transform_view_draws_what_the_values_are(code_server, program, tmp_path, adapter):
    configuration = _configuration(adapter, program)
    folder = vscode_harness.workspace(tmp_path, configuration)
    shots = str(tmp_path / "screenshots")
    os.makedirs(shots)
    result = vscode_harness.drive({
        "url": code_server.url(folder), "shots": shots, "name": adapter,
        "profile": str(tmp_path / "chromium-profile"), "onlyMain": "raw",
        "views": _probes(), "step": "moving", "stepMany": "crowd",
        "settings": os.path.join(folder, ".vscode", "settings.json"),
        "timeout": {"expression": "instances", "settings": {TIMEOUT_SETTING: 0.001}}},
        timeout=1500, script="drive_view.js")
    assert "error" not in result, result.get("error")
    views = result["views"]
    assert views["raw"]["state"]["webgl"], views["raw"]["state"]

    raw = views["raw"]
    assert raw["state"]["summary"] == "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
    assert _shows(raw["probes"]["x"], RED), raw["probes"]["x"]
    assert _shows(raw["probes"]["y"], GREEN), raw["probes"]["y"]
    assert not _shows(raw["probes"]["unrotated x"], RED), raw["probes"]["unrotated x"]
    assert not raw["state"]["mirrored"]

    mirrored = views["mirrored"]["state"]
    assert mirrored["mirrored"] and "mirrored" in mirrored["summary"], mirrored

    frustum = views["projection"]
    assert _shows(frustum["probes"]["near top"], NEAR), frustum["probes"]["near top"]
    assert _shows(frustum["probes"]["far top"], FAR), frustum["probes"]["far top"]
    assert not _shows(frustum["probes"]["beyond far"], FAR)
    assert numpy.allclose(frustum["state"]["frustum"]["nearCentre"], [0, 0, -1], atol=1e-4)
    assert numpy.allclose(frustum["state"]["frustum"]["farCentre"], [0, 0, -10], atol=1e-3)
    box = views["box"]["state"]["frustum"]  # ortho(-2, 2, -1, 1, 0.5, 5)
    assert numpy.allclose(box["nearCentre"], [0, 0, -0.5], atol=1e-4), box
    assert numpy.allclose(box["farCentre"], [0, 0, -5], atol=1e-3), box
    assert numpy.allclose(sorted(c[0] for c in box["near"]), [-2, -2, 2, 2], atol=1e-4)

    assert _shows(views["spin"]["probes"]["x"], RED), views["spin"]["probes"]["x"]
    assert _shows(views["flat"]["probes"]["x"], RED), views["flat"]["probes"]["x"]

    scan = views["instances"]
    planted = _planted()
    assert scan["state"]["points"] == 1000, scan["state"]
    assert scan["state"]["highlighted"] == [planted], scan["state"]["highlighted"]
    assert _shows(scan["probes"]["planted"], RED), scan["probes"]["planted"]
    assert _shows(scan["probes"]["ordinary"], POINT), scan["probes"]["ordinary"]
    assert not _shows(scan["probes"]["ordinary"], RED)
    assert scan["picked"]["index"] == planted and "mirrored" in scan["picked"]["summary"]

    for name in ("broken", "counter"):  # no picture: the marker's or the debugger's line
        state = views[name]["state"]
        assert state["line"] and "\n" not in state["line"], (name, state)
    assert "non-finite" in views["broken"]["state"]["line"]
    assert views["crowd"]["state"]["points"] == 100000 and not views["crowd"]["state"]["sampled"]
    multitude, far = views["multitude"]["state"], _planted("planted_far")
    step = -(-1000000 // SAMPLE)
    assert far % step, "the planted anomaly must lie off the sample's grid"
    assert multitude["points"] == len(range(0, 1000000, step)) + 1, multitude
    assert multitude["highlighted"] == [far], multitude["highlighted"]
    assert multitude["sampled"].startswith("a sample of 1000000 elements: one in every %d"
                                           % step), multitude["sampled"]
    assert multitude["sampled"] in multitude["line"]  # the note is in the view, not only the state
    assert _shows(views["multitude"]["probes"]["planted"], RED)
    # the page answered while the debugger worked, and said it was reading
    assert views["multitude"]["watch"]["busy"] == "reading multitude…", views["multitude"]["watch"]

    camera = views["view"]["state"]["camera"]
    assert camera and numpy.allclose(camera["eye"], VIEW_CAMERA["eye"], atol=1e-4), camera
    assert numpy.allclose(camera["forward"], VIEW_CAMERA["forward"], atol=1e-5), camera
    assert numpy.allclose(camera["up"], VIEW_CAMERA["up"], atol=1e-5), camera
    assert camera["size"] == pytest.approx(_camera_size(VIEW_CAMERA), rel=1e-4)
    assert _shows(views["view"]["probes"]["up"], CAMERA), views["view"]["probes"]["up"]
    assert not _shows(views["view"]["probes"]["backwards up"], CAMERA)
    assert "drawn as a camera" in views["view"]["state"]["line"]
    assert views["raw"]["state"]["camera"] is None  # a frame: its name says no view

    step = result["step"]["state"]
    assert step["summary"].startswith("T=(4, 0, 0)") and step["ghost"], step
    assert "timed out" in result["timeout"]["line"], result["timeout"]
    assert "ended" in result["ended"]["line"], result["ended"]
    assert not _extension_errors(code_server)
    _report_times(adapter, result, shots)
    _keep_pictures(result, adapter)
