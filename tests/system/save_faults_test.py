#!/usr/bin/env python3
"""A save that cannot finish leaves the old file as it was and says so. `ballmouse record --out`
writes through the same replacement file (host/common/atomic_file.h) as the sculptor's mesh
saves and its recovery files: onto a full disk (a small tmpfs in a private mount namespace) and
into a read-only folder it fails naming the reason and keeps the old file byte for byte, with no
temporary file left; killed with SIGKILL at any moment, it leaves the old file or the new one,
whole, never a torn one."""
import argparse
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "app"))
from checks import Checks  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--ballmouse", required=True)
parser.add_argument("--workdir", required=True, type=pathlib.Path)
args = parser.parse_args()

shutil.rmtree(args.workdir, ignore_errors=True)
args.workdir.mkdir(parents=True)
work = args.workdir
environment = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(work / "home"),
               "XDG_CONFIG_HOME": str(work / "config")}
check = Checks()

# The replay the recordings are made from: a device that connects, then 20,000 motion events
# over 0.4 s, about 1 MB recorded: far more than the full disk's room.
EVENTS = 20000
replay = work / "replay.jsonl"
with replay.open("w") as out:
    out.write(json.dumps({"t": 0.0, "type": "connected", "device": "recording",
                          "message": "initialised"}) + "\n")
    for k in range(EVENTS):
        out.write(json.dumps({"t": 0.1 + 0.4 * k / EVENTS, "type": "motion",
                              "axes": [k % 350, 0, 0, 0, 0, -(k % 350)]}) + "\n")
old = work / "old.jsonl"
old.write_text('{"t":0.0,"type":"connected","device":"old","message":"initialised"}\n')


def record(out):
    return [args.ballmouse, "record", "--replay", str(replay), "--out", str(out)]


def whole(recording):
    """A complete recording of the replay: every line whole, and every event there."""
    lines = recording.splitlines()
    try:
        events = [json.loads(line) for line in lines]
    except ValueError:
        return False
    return recording.endswith(b"\n") and len(events) == EVENTS + 1


# Inside a private mount namespace (root needs only that; anyone else a user namespace around
# it): a tmpfs holding the old file, full or read-only, and the save onto it. What the save left
# is recorded outside the tmpfs, which goes with the namespace.
IN_NAMESPACE = r"""
set -e
folder=$1 old=$2 report=$3 options=$4
shift 4
mount -t tmpfs -o "$options" tmpfs "$folder"
cp "$old" "$folder/r.jsonl"
if [ "$READ_ONLY" = 1 ]; then mount -o remount,ro "$folder"; fi
set +e
"$@" >"$report/stdout" 2>"$report/stderr"
echo $? >"$report/exit"
cmp -s "$old" "$folder/r.jsonl" && touch "$report/intact"
ls -A "$folder" >"$report/listing"
"""


def save_in_namespace(name, options, read_only):
    folder, report = work / name, work / f"{name}.report"
    folder.mkdir()
    report.mkdir()
    namespace = ["unshare", "-m"] if os.getuid() == 0 else ["unshare", "-Urm"]
    started = subprocess.run(
        [*namespace, "--propagation", "private", "sh", "-c", IN_NAMESPACE, "sh", folder, old,
         report, options, *record(folder / "r.jsonl")],
        env=dict(environment, READ_ONLY="1" if read_only else "0"), capture_output=True,
        text=True, timeout=60)
    check(started.returncode == 0 and (report / "exit").exists(),
          f"{name}: the private namespace did not run: {started.stderr.strip()}")

    def read(file):
        return (report / file).read_text() if (report / file).exists() else ""

    return read("exit").strip(), read("stderr"), (report / "intact").exists(), read("listing")


for name, options, read_only, reason in [
        ("full-disk", "size=64k", False, "No space left on device"),
        ("read-only", "size=1m", True, "Read-only file system")]:
    status, stderr, intact, listing = save_in_namespace(name, options, read_only)
    check(status not in ("", "0"), f"{name}: the save reported success (exit {status!r})")
    check(reason in stderr and "the old 'r.jsonl' is kept as it was" in stderr,
          f"{name}: the message does not say why and that the old file is kept: {stderr!r}")
    check(intact, f"{name}: the old file changed")
    check(listing.split() == ["r.jsonl"], f"{name}: the save left {listing.split()}")

# SIGKILL at moments spread over whole runs: the file is always the old one or a whole new one.
new = work / "new.jsonl"
started = time.monotonic()
made = subprocess.run(record(new), env=environment, capture_output=True, text=True, timeout=60)
whole_run = time.monotonic() - started
check(made.returncode == 0 and new.exists() and whole(new.read_bytes()),
      f"the new file was not made whole: exit {made.returncode}, {made.stderr!r}")
target = work / "killed" / "r.jsonl"
target.parent.mkdir()
outcomes = {"old": 0, "new": 0}
KILLS = 12
for k in range(KILLS):
    shutil.copyfile(old, target)
    recorder = subprocess.Popen(record(target), env=environment, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
    time.sleep(whole_run * (0.2 + 1.0 * k / (KILLS - 1)))
    recorder.send_signal(signal.SIGKILL)
    recorder.wait()
    now = target.read_bytes()
    kind = "old" if now == old.read_bytes() else "new" if whole(now) else None
    check(kind is not None, f"kill {k + 1}: a torn file of {len(now)} bytes")
    if kind:
        outcomes[kind] += 1
print(f"SIGKILL during the save, {KILLS} times over {whole_run:.2f} s runs: "
      f"old file {outcomes['old']} times, new file {outcomes['new']} times")
check(outcomes["old"] > 0 and outcomes["new"] > 0,
      "the kills did not span the save: both outcomes must be seen")
check.finish()
