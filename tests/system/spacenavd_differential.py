#!/usr/bin/env python3
"""Differential test against a real peer: Debian's spacenavd reads our emulated Spaceball 4000 FLX
on a pty, and a libspnav client must receive the same motion and buttons that `ballmouse decode`
produces from the very bytes the emulator sent (docs/testing.md §7).

spacenavd binds /run/spnav.sock, so it and the client run in a private mount namespace with a
tmpfs over /run: parallel runs cannot collide and the machine's /run is left alone.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

# Wire-order values and `.`-packet button masks. The second line puts 0x11, 0x13, 0x0D and 0x5E
# bytes into the payload, so every escape is exercised. Values stay clear of spacenavd's dead zone.
# Buttons change one at a time: spacenavd reports each bit as its own event, so two bits changing
# in one packet would show an intermediate mask that the packet never held.
SCRIPT = [
    {"t": 5.0, "raw": [100, -200, 300, 40, -50, 60]},
    {"t": 5.6, "raw": [4371, 3422, 24077, -4371, 1000, -1000]},
    {"t": 6.2, "raw": [0, 0, 0, 0, 0, 0]},
    {"t": 6.8, "buttons": 0x001},
    {"t": 7.2, "buttons": 0x000},
    {"t": 7.6, "buttons": 0x800},
    {"t": 8.0, "buttons": 0x840},
    {"t": 8.4, "buttons": 0x800},
    {"t": 8.8, "buttons": 0x000},
    {"t": 9.2, "raw": [-8000, 8000, -300, 1600, -1600, 500]},
    {"t": 9.8, "raw": [0, 0, 0, 0, 0, 0]},
    {"t": 10.2, "raw": [0, 0, 0, 0, 0, 777]},
    {"t": 10.6, "raw": [0, 0, 0, 0, 0, 0]},
]
EMULATOR_SECONDS = 15
CLIENT_SECONDS = 12


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def read_events(text):
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def motion_sequence(events):
    """Distinct successive non-zero motion states: spacenavd and the decoder may differ in how
    many identical packets they pass on, never in which values arrive in which order."""
    states = []
    for event in events:
        if event["type"] != "motion" or not any(event["axes"]):
            continue
        if not states or states[-1] != event["axes"]:
            states.append(event["axes"])
    return states


def button_sequence(events):
    masks = []
    for event in events:
        if event["type"] != "buttons":
            continue
        if masks or event["mask"]:
            if not masks or masks[-1] != event["mask"]:
                masks.append(event["mask"])
    return masks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ballmouse", required=True)
    parser.add_argument("--client", required=True)
    parser.add_argument("--workdir", required=True)
    args = parser.parse_args()

    if shutil.which("spacenavd") is None:
        fail("spacenavd is not installed (scripts/setup.sh installs it)")
    work = pathlib.Path(args.workdir).resolve()
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    script = work / "script.jsonl"
    script.write_text("".join(json.dumps(step) + "\n" for step in SCRIPT))
    link = work / "ttyEMU"
    device_bytes = work / "device.bin"
    config = work / "spnavrc"
    config.write_text(f"serial = {link}\n")
    log = work / "spacenavd.log"
    client_out = work / "client.jsonl"

    emulator = subprocess.Popen(
        [args.ballmouse, "emulate", "--model", "4000flx", "--script", str(script),
         "--link", str(link), "--record", str(device_bytes),
         "--duration", str(EMULATOR_SECONDS)],
        stdout=subprocess.DEVNULL)
    for _ in range(50):
        if link.is_symlink():
            break
        time.sleep(0.1)
    else:
        emulator.kill()
        fail("the emulator did not create its pty link")

    inner = f"""
set -e
mount -t tmpfs tmpfs /run
cd /
spacenavd -d -v -c '{config}' -l '{log}' &
daemon=$!
for i in $(seq 50); do [ -S /run/spnav.sock ] && break; sleep 0.1; done
'{args.client}' {CLIENT_SECONDS} > '{client_out}'
kill $daemon
wait $daemon || true
"""
    namespace = ["unshare", "-m", "--propagation", "private"]
    if os.geteuid() != 0:
        namespace = ["unshare", "-Urm", "--propagation", "private"]
    peer = subprocess.run(namespace + ["sh", "-c", inner], timeout=CLIENT_SECONDS + 30)
    emulator.wait(timeout=EMULATOR_SECONDS + 10)
    if peer.returncode != 0:
        fail(f"spacenavd or its client failed (exit {peer.returncode}); log: {log}")

    decoded = subprocess.run([args.ballmouse, "decode", "--protocol", "spaceball",
                              str(device_bytes)], capture_output=True, text=True, check=True)
    ours = read_events(decoded.stdout)
    theirs = read_events(client_out.read_text())

    expected_motion = motion_sequence(ours)
    expected_buttons = button_sequence(ours)
    if len(expected_motion) < 4 or len(expected_buttons) < 4:
        fail(f"the emulator's bytes decode to too little: {expected_motion} {expected_buttons}")
    got_motion = motion_sequence(theirs)
    got_buttons = button_sequence(theirs)
    ok = True
    if got_motion != expected_motion:
        print(f"motion differs:\n  ballmouse decode: {expected_motion}\n  spacenavd client: "
              f"{got_motion}", file=sys.stderr)
        ok = False
    if got_buttons != expected_buttons:
        print(f"buttons differ:\n  ballmouse decode: {expected_buttons}\n  spacenavd client: "
              f"{got_buttons}", file=sys.stderr)
        ok = False
    if not ok:
        print(f"spacenavd log: {log}", file=sys.stderr)
        sys.exit(1)
    print(f"spacenavd and ballmouse decode agree on {len(expected_motion)} motion states "
          f"and {len(expected_buttons)} button states")


if __name__ == "__main__":
    main()
