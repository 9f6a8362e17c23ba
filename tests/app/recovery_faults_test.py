#!/usr/bin/env python3
"""A recovery file that is truncated or corrupt never crashes the start: events cut off in the
middle of a line give back the mesh with a notice; events and mesh both unusable are reported,
set aside in a folder beside them (kept byte for byte, never offered again, never overwritten),
and the start goes on with a new document. Run under xvfb-run."""
import os
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from checks import Checks, window_test_arguments  # noqa: E402

args = window_test_arguments()

shutil.rmtree(args.workdir, ignore_errors=True)
args.workdir.mkdir(parents=True)
work = args.workdir
environment = dict(os.environ, XDG_STATE_HOME=str(work / "state"))
check = Checks()
SPHERE = "162 vertices, 320 faces"


def run(*options):
    return subprocess.run([args.program, *map(str, options)], capture_output=True, text=True,
                          env=environment, timeout=120)


def described(result):
    return f"exit {result.returncode}, stderr {result.stderr!r}"


def restore_into(folder, name):
    """A start that restores without asking, saves what it has, and exits."""
    saved = work / f"{name}.ply"
    return run("--recovery-dir", folder, "--restore", "--exit-after-replay", "--save", saved), saved


make = work / "make.jsonl"
make.write_text('{"ev":"cmd","name":"primitive","shape":"icosphere","level":2}\n')
mesh = work / "sphere.ply"
made = run("--headless", "--replay", make, "--save", mesh)
check(made.returncode == 0 and SPHERE in made.stdout, f"making the mesh: {described(made)}")
look = work / "look.jsonl"
look.write_text('{"ev":"viewport","w":800,"h":600}\n')
header = '{"ballmouse-recovery":1,"base":"' + str(work) + '"}\n'

# Events cut off in the middle of a line, the mesh whole: the mesh comes back, with a notice.
cut = work / "cut"
cut.mkdir()
(cut / "recovery.jsonl").write_text(header + '{"ev":"cmd","name":"primitive","sha')
shutil.copyfile(mesh, cut / "mesh.ply")
result, saved = restore_into(cut, "cut")
check(result.returncode == 0, f"truncated events: {described(result)}")
check("restored the mesh only" in result.stderr and "line 2" in result.stderr,
      f"truncated events: no notice naming the line: {result.stderr!r}")
opened = run("--headless", "--open", saved, "--replay", look) if saved.exists() else None
check(opened is not None and SPHERE in opened.stdout,
      f"truncated events: the restored mesh is not the sphere: {opened and described(opened)}")

# Both unusable: garbage for events, half a mesh. Reported, set aside, and the start goes on.
for name, events, mesh_bytes in [
        ("corrupt", b"\x00\xff garbage \x1b[2J\n\x89PNG", mesh.read_bytes()[:200]),
        ("empty", b"", None)]:
    folder = work / name
    folder.mkdir()
    (folder / "recovery.jsonl").write_bytes(events)
    if mesh_bytes is not None:
        (folder / "mesh.ply").write_bytes(mesh_bytes)
    result, saved = restore_into(folder, name)
    check(result.returncode in (0, 1), f"{name}: the start crashed: {described(result)}")
    aside = folder / "unrestorable-1"
    check("cannot restore" in result.stderr and f"set aside in '{aside}'" in result.stderr,
          f"{name}: not reported with where the files went: {result.stderr!r}")
    check((aside / "recovery.jsonl").exists() and (aside / "recovery.jsonl").read_bytes() == events,
          f"{name}: the events were not kept aside as they were")
    if mesh_bytes is not None:
        check((aside / "mesh.ply").exists() and (aside / "mesh.ply").read_bytes() == mesh_bytes,
              f"{name}: the mesh was not kept aside as it was")
    check(not (folder / "recovery.jsonl").exists() and not (folder / "mesh.ply").exists(),
          f"{name}: the unusable files are still where the next start looks")
    check(saved.exists(), f"{name}: the start did not go on to its save")
    again, _ = restore_into(folder, f"{name}-again")
    check(again.returncode == 0 and "restore" not in again.stderr,
          f"{name}: the next start still tried a restore: {described(again)}")
    check(sorted(path.name for path in folder.iterdir()) == ["lock", "unrestorable-1"],
          f"{name}: the folder holds {sorted(path.name for path in folder.iterdir())}")

check.finish()
