#!/usr/bin/env python3
"""ballmouse-sculpt --headless from the user's side: --open is the mesh the replay starts from,
a bad --open file stops the run before anything is written, an option the mode would ignore is
a usage error, a save never shrinks a mesh unless a command removed something, and --timings
writes one line per event, stops the run first when it cannot write, and keeps its file when
the replay fails."""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "app"))
from checks import Checks  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--program", required=True)
parser.add_argument("--workdir", required=True, type=pathlib.Path)
args = parser.parse_args()

shutil.rmtree(args.workdir, ignore_errors=True)
args.workdir.mkdir(parents=True)
work = args.workdir
# A clean environment: nothing of the user's, no display.
environment = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(work / "home"),
               "XDG_STATE_HOME": str(work / "state")}
check = Checks()


def run(*options):
    return subprocess.run([args.program, *map(str, options)], capture_output=True, text=True,
                          env=environment, cwd=work, timeout=60)


def described(result):
    return f"exit {result.returncode}, stdout {result.stdout!r}, stderr {result.stderr!r}"


def log(name, *lines):
    path = work / name
    path.write_text("".join(line + "\n" for line in lines))
    return path


make = log("make.jsonl", '{"ev":"cmd","name":"primitive","shape":"icosphere","level":3}')
turn = log("turn.jsonl", '{"ev":"viewport","w":800,"h":600}',
           '{"ev":"motion","axes":[0,0,0,0,40,0]}')
remove = log("remove.jsonl", '{"ev":"cmd","name":"select","vertices":[0]}',
             '{"ev":"cmd","name":"delete"}')
SPHERE = "642 vertices, 1280 faces"

# --open X --save X keeps the mesh, for every format, text and binary where both exist.
for name, text in [("m.obj", False), ("m.off", False), ("m.off", True), ("m.ply", False),
                   ("m.ply", True), ("m.stl", False), ("m.stl", True)]:
    kind = f"{name} {'ascii' if text else 'binary'}"
    ascii_option = ["--ascii"] if text else []
    mesh = work / ("ascii-" if text else "binary-") / name
    mesh.parent.mkdir(exist_ok=True)
    made = run("--headless", "--replay", make, "--save", mesh, *ascii_option)
    check(made.returncode == 0 and SPHERE in made.stdout, f"make {kind}: {described(made)}")
    trip = run("--headless", "--open", mesh, "--replay", turn, "--save", mesh, *ascii_option)
    check(trip.returncode == 0 and trip.stdout.endswith(f"events: {SPHERE}\n"),
          f"--open {kind} --save it: {described(trip)}")
    again = run("--headless", "--open", mesh, "--replay", turn)
    check(again.returncode == 0 and SPHERE in again.stdout,
          f"{kind} after the round trip: {described(again)}")

# The run: the replay starts from the opened mesh, and m.ply keeps its 642 vertices.
mesh = work / "binary-" / "m.ply"
before = mesh.read_bytes()
result = run("--headless", "--open", mesh, "--replay", turn, "--save", mesh)
check(result.returncode == 0 and result.stdout == f"replayed 2 events: {SPHERE}\n",
      f"--open m.ply --replay --save m.ply: {described(result)}")
check(mesh.read_bytes() == before, "turning the view changed the saved mesh")

# Without --open the replay starts from nothing: an empty mesh never replaces the file.
result = run("--headless", "--replay", turn, "--save", mesh)
check(result.returncode == 1 and "not saving" in result.stderr and str(mesh) in result.stderr and
      "empty" in result.stderr, f"saving an empty document: {described(result)}")
check(mesh.read_bytes() == before, "an empty document replaced the file")

# A replay whose command removes a vertex may shrink the file.
shrunk = work / "shrunk.ply"
shutil.copy(mesh, shrunk)
result = run("--headless", "--open", shrunk, "--replay", remove, "--save", shrunk)
check(result.returncode == 0 and "641 vertices" in result.stdout,
      f"a delete through a command: {described(result)}")
result = run("--headless", "--open", shrunk, "--replay", turn)
check(result.returncode == 0 and "641 vertices" in result.stdout, f"reopened: {described(result)}")

# A bad --open file is an error naming the file and the fault, before anything is written.
bad = work / "bad"
bad.mkdir()
(bad / "empty.ply").write_bytes(b"")
(bad / "truncated.ply").write_bytes(before[: len(before) // 2])
stl = (work / "binary-" / "m.stl").read_bytes()
(bad / "truncated.stl").write_bytes(stl[: len(stl) - 30])
off = (work / "ascii-" / "m.off").read_text()
(bad / "truncated.off").write_text(off[: len(off) // 2])
(bad / "garbage.obj").write_bytes(bytes(range(256)) * 4)
(bad / "mesh.txt").write_text("v 0 0 0\n")
cases = [("empty.ply", "the file is empty"), ("truncated.ply", "the file ends inside face"),
         ("truncated.stl", "but the file has"), ("truncated.off", "the file ends after"),
         ("garbage.obj", "has no vertices"), ("mesh.txt", "unknown format '.txt'"),
         ("missing.ply", "No such file or directory")]
for name, fault in cases:
    path = bad / name
    out = work / "never.ply"
    recording = work / "never.jsonl"
    result = run("--headless", "--open", path, "--replay", turn, "--save", out)
    check(result.returncode == 1 and result.stdout == "" and str(path) in result.stderr and
          result.stderr.startswith("ballmouse-sculpt: --open: ") and fault in result.stderr and
          len(result.stderr.splitlines()) == 1, f"--open {name}: {described(result)}")
    check(not out.exists(), f"--open {name} still saved")
    # The window's path checks it as early: before a recording or a recovery folder exists.
    result = run("--open", path, "--out", recording, "--recovery-dir", work / "never-recovery")
    check(result.returncode == 1 and str(path) in result.stderr,
          f"window --open {name}: {described(result)}")
    check(not recording.exists() and not (work / "never-recovery").exists(),
          f"window --open {name} wrote something first")

# An option the mode would ignore is a usage error naming the option and the mode, and nothing
# runs: not even the save the command line asked for.
recording = work / "device.jsonl"
recording.write_text("")
ignored_by_headless = [
    (["--screenshot", "s.png"], "--screenshot"),
    (["--turntable", "spin"], "--turntable"),
    (["--turntable", "spin", "--frames", "4"], "--turntable"),
    (["--size", "320x240"], "--size"),
    (["--exit-after-replay"], "--exit-after-replay"),
    (["--out", "r.jsonl"], "--out"),
    (["--record", "r.jsonl"], "--record"),
    (["--recovery-dir", "rescue"], "--recovery-dir"),
    (["--restore"], "--restore"),
    (["--no-device"], "--no-device"),
    (["--spacenav"], "--spacenav"),
    (["--serial", "/dev/null"], "--serial"),
    (["--device-recording", recording], "--device-recording"),
]
saved = work / "usage.ply"
for options, named in ignored_by_headless:
    result = run("--headless", "--replay", make, "--save", saved, *options)
    check(result.returncode == 2 and named in result.stderr and "--headless" in result.stderr and
          result.stderr.startswith("ballmouse-sculpt: "),
          f"--headless {' '.join(map(str, options))}: {described(result)}")
    check(not saved.exists(), f"--headless {' '.join(map(str, options))} saved anyway")
result = run("--headless", "--demo")
check(result.returncode == 2 and "--demo does nothing with --headless" in result.stderr,
      f"--headless --demo: {described(result)}")
result = run("--headless")
check(result.returncode == 2 and "--headless needs --replay" in result.stderr,
      f"--headless alone: {described(result)}")

# The window's usage errors, found before any window is asked for.
window_cases = [
    (["--ascii"], "--ascii does nothing without --save"),
    (["--headless", "--replay", make, "--ascii"], "--ascii does nothing without --save"),
    (["--restore", "--replay", make], "--restore does nothing with --replay"),
    (["--restore", "--demo"], "--restore does nothing with --demo"),
    (["--open", mesh, "--demo"], "--open does nothing with --demo"),
    (["--restore", "--exit-after-replay"], "--restore with --exit-after-replay needs "
                                           "--recovery-dir"),
]
# What acts when a scripted run ends would act on an interactive window's first frame.
for option, value in (("--save", saved), ("--screenshot", work / "shot.png"),
                      ("--screenshot-window", work / "window.png"), ("--turntable", work / "turn")):
    window_cases.append(([option, value], f"{option} does nothing in an interactive window"))
    window_cases.append((["--open", mesh, option, value],
                         f"{option} does nothing in an interactive window"))
for options, message in window_cases:
    result = run(*options)
    check(result.returncode == 2 and message in result.stderr,
          f"{' '.join(map(str, options))}: {described(result)}")
check(not (work / "state").exists(), "a usage error touched the state folder")

# --timings FILE: one JSON line per applied event. Line 3 is blank, line 6 is refused (a redo
# while a deformation runs).
session = log("session.jsonl",
              '{"ev":"viewport","w":800,"h":600}',
              '{"ev":"cmd","name":"primitive","shape":"icosphere","level":3}',
              '',
              '{"ev":"cmd","name":"select-all","element":"vertex"}',
              '{"ev":"cmd","name":"deform","apex":0,"offset":[0,0,0.2]}',
              '{"ev":"cmd","name":"redo"}',
              '{"ev":"key","key":"enter"}',
              '{"ev":"motion","axes":[0,0,0,0,40,0]}')
timings = work / "timings.jsonl"
result = run("--headless", "--replay", session, "--timings", timings)
check(result.returncode == 0 and result.stdout == "replayed 7 events: 642 vertices, 1280 faces\n",
      f"--timings: {described(result)}")
lines = timings.read_text().splitlines() if timings.exists() else []
records = [json.loads(line) for line in lines]
expected = [(1, "viewport", None, "done"), (2, "cmd", "primitive", "done"),
            (4, "cmd", "select-all", "done"), (5, "cmd", "deform", "done"),
            (6, "cmd", "redo", "refused"), (7, "key", None, "done"), (8, "motion", None, "done")]
check([(r.get("line"), r.get("ev"), r.get("name"), r.get("outcome")) for r in records] == expected,
      f"one line per event with its line, kind, name and outcome: {lines}")
check(all(isinstance(r.get("ms"), (int, float)) and r["ms"] >= 0 for r in records),
      f"every line has a duration in ms: {lines}")
check(all(set(r) <= {"line", "ev", "name", "outcome", "ms"} for r in records),
      f"nothing but the documented fields: {lines}")
check(sorted(p.name for p in work.iterdir() if p.name.startswith(".timings")) == [],
      "the partial file was left behind")

# A FILE that cannot be written: exit 1 before anything runs, so --save writes nothing either.
saved = work / "timed.ply"
for target, reason in [(work / "no-such-folder" / "t.jsonl", "does not exist"),
                       (work, "it is a folder")]:
    result = run("--headless", "--replay", session, "--timings", target, "--save", saved)
    check(result.returncode == 1 and result.stderr.startswith("ballmouse-sculpt: --timings: ") and
          str(target) in result.stderr and reason in result.stderr and result.stdout == "",
          f"--timings {target}: {described(result)}")
    check(not saved.exists(), f"--timings {target}: the replay ran and saved anyway")

# A replay that fails (line 2 is not an event) leaves an existing FILE as it was.
broken = log("broken.jsonl", '{"ev":"viewport","w":800,"h":600}', 'not json')
timings.write_text("kept\n")
result = run("--headless", "--replay", broken, "--timings", timings)
check(result.returncode == 1 and "broken.jsonl:2:" in result.stderr,
      f"--timings with a broken log: {described(result)}")
check(timings.read_text() == "kept\n", "a failed replay replaced the timing file")
check(sorted(p.name for p in work.iterdir() if p.name.startswith(".timings")) == [],
      "a failed replay left the partial file behind")

# Only the headless replay is timed.
result = run("--replay", session, "--timings", timings)
check(result.returncode == 2 and "--timings does nothing without --headless" in result.stderr,
      f"--timings without --headless: {described(result)}")

check.finish()
