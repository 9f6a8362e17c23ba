#!/usr/bin/env python3
"""`ballmouse decode` as a user runs it: bytes in, exact JSON lines out, and clear failures."""
import json
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "app"))
from checks import Checks  # noqa: E402

BALLMOUSE = sys.argv[1]
check = Checks()


def decode(data, *options):
    return subprocess.run([BALLMOUSE, "decode", *options, "-"], input=data,
                          capture_output=True)


def expect_events(name, data, expected, *options):
    result = decode(data, *options)
    got = [json.loads(line) for line in result.stdout.decode().splitlines()]
    check(result.returncode == 0 and got == expected,
          f"{name}: exit {result.returncode}\n  expected {expected}\n  got      {got}"
          f"\n  stderr {result.stderr.decode()}")


def magellan_nibbles(value):
    # docs/protocols.md §2.2 and §2.4: four nibble characters, high first, of value + 32768.
    table = "0AB3D56GH9:K<MN?"
    word = value + 32768
    return "".join(table[(word >> shift) & 0xF] for shift in (12, 8, 4, 0))


# docs/protocols.md §1.4 / docs/testing.md §7.3: a D packet with period 0x0010.
spaceball_d = bytes.fromhex("44 0010 0064 ff38 012c 0028 ffce 003c 0d")
motion = {"type": "motion", "axes": [100, -200, 300, 40, -50, 60],
          "raw": [100, -200, 300, 40, -50, 60], "period": 16}
expect_events("spaceball D", spaceball_d, [motion], "--protocol", "spaceball")
expect_events("spaceball D, auto", spaceball_d, [motion])

# A first `.` packet: the model becomes 4000FLX, left-handed (orientation bit clear), button 1.
expect_events("4000 button", b".@A\r", [
    {"type": "device", "family": "spaceball", "model": "4000FLX", "lefty": True},
    {"type": "buttons", "mask": 1}], "--protocol", "spaceball")

# Magellan standard d: canonical Z and C are the negated wire Z and C.
values = [100, -200, 300, 40, -50, 60]
magellan_d = ("d" + "".join(magellan_nibbles(v) for v in values) + "\r").encode()
expect_events("magellan d, auto", magellan_d, [
    {"type": "motion", "axes": [100, -200, -300, 40, -50, -60], "raw": values}])

# A bad escape is one error event, and the next packet decodes normally.
expect_events("bad escape then D", b"K@^x\r" + spaceball_d,
              [{"type": "error", "what": "bad escape", "header": "K"}, motion],
              "--protocol", "spaceball")

result = subprocess.run([BALLMOUSE, "decode", "/nonexistent/stream.bin"], capture_output=True)
check(result.returncode != 0 and b"/nonexistent/stream.bin" in result.stderr,
      f"unreadable file: exit {result.returncode}, stderr {result.stderr!r}")

result = subprocess.run([BALLMOUSE, "decode", "--protocol", "serial", "-"], input=b"",
                        capture_output=True)
check(result.returncode != 0 and result.stderr,
      f"bad --protocol: exit {result.returncode}, stderr {result.stderr!r}")

with tempfile.NamedTemporaryFile() as empty:
    result = subprocess.run([BALLMOUSE, "decode", empty.name], capture_output=True)
    check(result.returncode == 0 and not result.stdout,
          f"empty file: exit {result.returncode}, stdout {result.stdout!r}")

check.finish()
