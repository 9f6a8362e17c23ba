#!/usr/bin/env python3
"""A serial device that floods garbage at full speed: `ballmouse monitor --serial` on a pty that
is fed random bytes as fast as the pty takes them keeps up (the writer never waits long on it),
its memory stays flat, and it ends cleanly when its --duration is over.

Usage: serial_flood_test.py --ballmouse PATH [--seconds N]   (CI runs 10 s; the issue's minute
is --seconds 60)."""
import argparse
import os
import pathlib
import random
import select
import subprocess
import sys
import threading
import time
import tty

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "app"))
from checks import Checks  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--ballmouse", required=True)
parser.add_argument("--seconds", type=float, default=10)
args = parser.parse_args()

# The writer may find the pty full for a moment while the monitor decodes; a reader that stopped
# reading would hold it full for good.
LONGEST_STALL_S = 1.0
# Resident memory, from the first second on: a few pages of slack, never a growing buffer.
RSS_SLACK_KIB = 1024

check = Checks()


def resident_kib(pid):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


master, slave = os.openpty()
tty.setraw(master)
port = os.ttyname(slave)
monitor = subprocess.Popen([args.ballmouse, "monitor", "--serial", port, "--json", "--duration",
                            str(args.seconds + 1)], env={"PATH": os.environ.get("PATH", "")},
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
output = {"stdout": 0, "stderr": b""}


def drain_stdout():
    for line in monitor.stdout:
        output["stdout"] += 1


def drain_stderr():
    output["stderr"] = monitor.stderr.read()


readers = [threading.Thread(target=drain_stdout), threading.Thread(target=drain_stderr)]
for reader in readers:
    reader.start()

garbage = random.Random(16)
written = 0
longest_stall = 0.0
samples = []
started = time.monotonic()
next_sample = started + 1
while time.monotonic() - started < args.seconds:
    chunk = garbage.randbytes(4096)
    while chunk:
        waited = time.monotonic()
        readable, writable, _ = select.select([master], [master], [], LONGEST_STALL_S * 2)
        longest_stall = max(longest_stall, time.monotonic() - waited)
        if master in readable:
            os.read(master, 4096)  # the monitor's probes
        if master in writable:
            sent = os.write(master, chunk)
            written += sent
            chunk = chunk[sent:]
        if not readable and not writable:
            break
    if time.monotonic() >= next_sample:
        samples.append(resident_kib(monitor.pid))
        next_sample += 1
status = monitor.wait(timeout=30)
for reader in readers:
    reader.join()
os.close(master)
os.close(slave)

elapsed = time.monotonic() - started
known = [kib for kib in samples if kib is not None]
print(f"{written / 1e6:.1f} MB of garbage in {elapsed:.1f} s ({written / elapsed / 1e6:.1f} MB/s), "
      f"longest wait on the pty {longest_stall * 1000:.0f} ms, resident memory "
      f"{known[0] if known else '?'} -> {known[-1] if known else '?'} KiB, "
      f"{output['stdout']} JSON lines")
check(status == 0, f"monitor exit {status}: {output['stderr'].decode(errors='replace')}")
check(longest_stall < LONGEST_STALL_S,
      f"the monitor left the pty full for {longest_stall:.2f} s: it did not keep up")
check(written > 1_000_000 * args.seconds / 10, f"only {written} bytes went through")
check(len(known) >= args.seconds - 2, f"memory was read only {len(known)} times: {samples}")
# AddressSanitizer holds freed memory in quarantine, so there resident memory grows by design;
# the default build checks it, and LeakSanitizer checks leaks at the monitor's exit.
if b"__asan_init" in pathlib.Path(args.ballmouse).read_bytes():
    print("resident memory not judged: the program is built with AddressSanitizer")
else:
    check(known and max(known) <= known[0] + RSS_SLACK_KIB,
          f"resident memory grew from {known[0] if known else '?'} KiB to "
          f"{max(known) if known else '?'} KiB: {known}")
check.finish()
