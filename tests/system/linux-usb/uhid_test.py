#!/usr/bin/env python3
"""`ballmouse serve` in front of the real Linux HID stack through uhid (docs/testing.md §6.11).

The same stock Debian kernel as linux_usb_test.py (whose kernel, initramfs and expectation code
this test imports) boots in QEMU with uhid; its second 16550 UART, ttyS1, is a socket chardev
whose other end is here: a relay to the pty of a fresh `ballmouse emulate` (Spaceball 4000 FLX)
for each script the guest asks for. In the guest `ballmouse serve` runs on ttyS1 and
guest/uhid_init.sh runs the checks: hid-generic binds, evdev and `ballmouse monitor --hid` read
the scripted motion and buttons, `ballmouse bridge set sensitivity 0.5` halves what follows,
and the chardev closed for 4 s and restored finds the ball again with serve still running, its
motion then read by our HID reader and by spacenavd's libspnav client at once. Every
expectation comes from `ballmouse decode` of the bytes the emulated ball sent, through the
bridge's documented mapping.
"""
import json
import os
import pathlib
import re
import select
import shutil
import socket
import subprocess
import sys
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import linux_usb_test as guest  # noqa: E402

MODULES = [
    "drivers/hid/hid.ko",
    "drivers/hid/uhid.ko",
    "drivers/hid/hid-generic.ko",
    "drivers/input/evdev.ko",
]
APPLETS = ["sh", "mount", "insmod", "sleep", "usleep", "cat", "dmesg", "grep", "sed", "echo",
           "poweroff", "kill", "mkdir", "ln"]
GUEST_TIMEOUT_S = 90
UNPLUGGED_S = 4
SENSITIVITY = 0.5  # what the settings check sets


def script(motion_at, length):
    """The motion and buttons of linux_usb_test.motion_script, from `motion_at` seconds (after
    serve has initialised the fresh ball); `length` is how long the ball then stays."""
    steps = [{"t": motion_at + 0.2, "raw": guest.MOTION},
             {"t": motion_at + 0.6, "raw": [-v for v in guest.MOTION]},
             {"t": motion_at + 1.0, "raw": [0] * 6}]
    steps += [{"t": motion_at + 1.2 + 0.2 * i, "buttons": mask}
              for i, mask in enumerate(guest.BUTTONS)]
    return "".join(json.dumps(step) + "\n" for step in steps), length


# The scripts the guest plays: (motion from, ball stays for), in seconds from the ball's start.
SCRIPTS = {
    "evdev": (3.5, 7),
    "settings": (3.5, 7),
    # Unplugged once serve has initialised the ball, for UNPLUGGED_S; found again (after the
    # presence rule's 3 s and the probe's back-off) and initialised once more before the motion.
    "reattach": (16.0, 19),
}


class SerialLine:
    """The host end of the guest's ttyS1: QEMU's socket chardev, relayed to the pty of the ball
    playing now. Closing the socket is unplugging the line."""

    def __init__(self, args, work, chardev):
        self.args, self.work, self.chardev = args, work, chardev
        self.lock = threading.Lock()
        self.sock = None
        self.pty = None
        self.emulator = None
        self.received = None  # what the ball receives, recorded since the last mark
        self.stopping = False
        self.thread = threading.Thread(target=self.relay, daemon=True)

    def connect(self):
        for _ in range(100):
            try:
                sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
                sock.connect(str(self.chardev))
                with self.lock:
                    self.sock = sock
                return True
            except OSError:
                time.sleep(0.05)
        return False

    def start(self):
        if not self.connect():
            raise guest.Failure(f"QEMU's chardev {self.chardev} never accepted a connection")
        self.thread.start()

    def play(self, name):
        text, length = script(*SCRIPTS[name])
        (self.work / f"{name}.jsonl").write_text(text)
        link = self.work / f"ball-{name}"
        self.stop_ball()
        self.emulator = subprocess.Popen(
            [self.args.ballmouse, "emulate", "--model", guest.MODEL, "--script",
             str(self.work / f"{name}.jsonl"), "--link", str(link), "--duration", str(length),
             "--out", str(self.work / f"{name}.device.bin")],
            stdout=subprocess.DEVNULL, stderr=open(self.work / f"emulate-{name}.log", "w"))
        for _ in range(100):
            if link.is_symlink():
                break
            time.sleep(0.02)
        with self.lock:
            self.pty = os.open(link, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)

    def mark(self, name):
        with self.lock:
            if self.received:
                self.received.close()
            self.received = open(self.work / f"{name}.received.bin", "wb")

    def unplug(self):
        """Closes the chardev for UNPLUGGED_S, then connects again; the ball plays on."""
        def cycle():
            with self.lock:
                sock, self.sock = self.sock, None
            sock.close()
            time.sleep(UNPLUGGED_S)
            self.connect()
        threading.Thread(target=cycle, daemon=True).start()

    def stop_ball(self):
        with self.lock:
            if self.pty is not None:
                os.close(self.pty)
            self.pty = None
        if self.emulator:
            self.emulator.terminate()
            self.emulator.wait(timeout=10)
            self.emulator = None

    def relay(self):
        while not self.stopping:
            with self.lock:
                ends = [fd for fd in (self.sock, self.pty) if fd is not None]
            if not ends:
                time.sleep(0.01)
                continue
            try:
                ready, _, _ = select.select(ends, [], [], 0.05)
                with self.lock:
                    for end in ready:
                        if end is self.sock and self.sock is not None:
                            data = self.sock.recv(4096)
                            if data and self.pty is not None:
                                os.write(self.pty, data)
                            if data and self.received:
                                self.received.write(data)
                        elif end == self.pty and self.pty is not None:
                            data = os.read(self.pty, 4096)
                            if data and self.sock is not None:
                                self.sock.sendall(data)
            except OSError:
                # The ball's pty closes when its emulator ends; the socket while unplugged.
                time.sleep(0.01)

    def close(self):
        self.stopping = True
        self.stop_ball()
        if self.received:
            self.received.close()
        if self.sock:
            self.sock.close()


def build_initramfs(args, kernel, abi, work):
    rootfs = work / "rootfs"
    shutil.rmtree(rootfs, ignore_errors=True)
    busybox = shutil.which("busybox")
    spacenavd = shutil.which("spacenavd")
    if busybox is None or spacenavd is None:
        raise guest.Failure("busybox-static or spacenavd is missing (scripts/setup.sh)")
    for directory in ["bin", "dev", "proc", "sys", "tmp", "run", "var", "modules"]:
        (rootfs / directory).mkdir(parents=True)
    shutil.copy2(busybox, rootfs / "bin" / "busybox")
    for applet in APPLETS:
        (rootfs / "bin" / applet).symlink_to("busybox")
    shutil.copy2(args.evdev_dump, rootfs / "bin" / "evdev_dump")
    for program, name in [(args.ballmouse, "ballmouse"), (args.spnav_client, "spnav_client"),
                          (spacenavd, "spacenavd")]:
        guest.copy_with_libraries(program, rootfs, f"/bin/{name}")
    modules = kernel / "lib" / "modules" / abi / "kernel"
    for module in MODULES:
        shutil.copy2(modules / module, rootfs / "modules" / pathlib.Path(module).name)
    (rootfs / "modules" / "order").write_text(
        "".join(pathlib.Path(m).name + "\n" for m in MODULES))
    return guest.pack_initramfs(rootfs, busybox, args.init, work)


def run_guest(args, work, kernel, initramfs):
    chardev = work / "ttyS1.sock"
    command = [
        shutil.which("qemu-system-x86_64"), "-accel", "tcg", "-m", "512", "-smp", "1",
        "-nographic", "-no-reboot", "-kernel", str(kernel / "vmlinuz"), "-initrd", str(initramfs),
        "-append", "console=ttyS0 quiet panic=-1", "-nic", "none",
        "-chardev", f"socket,id=ball,path={chardev},server=on,wait=off",
        "-serial", "mon:stdio", "-serial", "chardev:ball"]
    line = SerialLine(args, work, chardev)
    boot = time.monotonic()
    qemu = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, text=True, errors="replace")
    timer = threading.Timer(GUEST_TIMEOUT_S, qemu.kill)
    timer.start()
    console = []
    try:
        line.start()
        for text in qemu.stdout:
            console.append(text)
            request = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]|\r", "", text).strip()
            if request.startswith("@@"):
                print(f"{time.monotonic() - boot:5.1f} s: {request}")
            if request.startswith("@@play "):
                line.play(request.split(" ", 1)[1])
            elif request.startswith("@@mark "):
                line.mark(request.split(" ", 1)[1])
            elif request == "@@unplug":
                line.unplug()
        qemu.wait()
    finally:
        timer.cancel()
        line.close()
    status = (f"QEMU exited with status {qemu.returncode}" if qemu.returncode >= 0 else
              f"QEMU did not finish within {GUEST_TIMEOUT_S} s (killed)")
    print(f"guest ran {time.monotonic() - boot:.1f} s; {status}")
    text = "".join(console)
    (work / "guest.log").write_text(text)
    return text, status


def scaled(canonical, sensitivity):
    """bridge_scale, then the sensitivity step of protocol/bridge_mapping.h."""
    return [guest.round_half_away(v * sensitivity) for v in guest.bridge_scale(canonical)]


def check_guest(args, work, console, status):
    results = guest.Results()
    sections, notes, done = guest.console_sections(console)
    for note in notes:
        print(f"guest: {note}")
    if not results.check("the guest ran every check and powered off", done,
                         f"{status}; console in {work / 'guest.log'}"):
        print(console[-3000:])

    def section(name):
        if name not in sections:
            results.check(f"{name}: the guest printed its results", False, "section missing")
        return sections.get(name)

    def decoded(name):
        recording = work / f"{name}.device.bin"
        if not recording.exists():
            raise guest.Failure(f"the ball of {name} sent nothing")
        return guest.decoded_events(args.ballmouse, recording)

    dmesg = sections.get("dmesg", [])
    virtual = [line for line in dmesg if re.search(r"hid-generic|input: |uhid", line)]
    print("dmesg, the virtual device:\n  " + "\n  ".join(virtual))
    bound = [line for line in dmesg if re.search(
        r"hid-generic 0003:256F:C631\.\w+: input,hidraw\d: USB HID v\d+\.\d+ Multi-Axis "
        r"Controller \[3Dconnexion SpaceMouse Pro Wireless\] on ballmouse-serve/ttyS1", line)]
    results.check("hid-generic binds serve's 256F:C631 as a Multi-Axis Controller", bool(bound),
                  bound[0].split("]", 1)[-1].strip() if bound else "no such dmesg line")
    guest.check_kernel_quiet(results, dmesg)

    identity = dict(l.split("=", 1) for l in sections.get("identity", []) if "=" in l)
    results.check("identity: the bridge's IDs and name, a serial number starting \"ballmouse\"",
                  identity.get("HID_ID") == "0003:0000256F:0000C631" and
                  identity.get("HID_NAME") == "3Dconnexion SpaceMouse Pro Wireless" and
                  identity.get("HID_UNIQ", "").startswith("ballmouse"), json.dumps(identity))

    if (lines := section("evdev")) is not None:
        guest.check_evdev(results, lines, decoded("evdev"))
    if (lines := section("monitor")) is not None:
        guest.check_monitor(results, "monitor --hid", lines, decoded("evdev"))
    if (lines := section("spacenavd")) is not None:
        guest.check_spacenavd(results, lines, decoded("reattach"))
    if (lines := section("settings")) is not None:
        results.check("bridge set: accepted, read back, kept in serve's settings file; reset",
                      "set done" in lines and f"get sensitivity {SENSITIVITY}" in lines and
                      f"file sensitivity {SENSITIVITY}" in lines and "reset done" in lines,
                      "; ".join(l for l in lines if not l.startswith("{")))
        led = work / "led.received.bin"
        received = led.read_bytes() if led.exists() else b""
        # docs/bridge.md §4.4: on a 4000 the LED going on is a beep, the command S.
        results.check("LED report: the emulated ball receives the beep",
                      b"S" in received and "written 04 01" in lines,
                      f"the ball received {received!r} after the report")
        events = decoded("settings")
        got = guest.json_lines(lines)
        expected = [scaled(e["axes"], SENSITIVITY) for e in events if e["type"] == "motion"]
        guest.compare_motion(results, f"after sensitivity {SENSITIVITY}", expected,
                             [e["axes"] for e in got if e.get("type") == "motion"], 1)
    serve_log = sections.get("serve", [])
    if (lines := section("reattach")) is not None:
        found = [i for i, l in enumerate(serve_log) if "initialised" in l]
        gone = [i for i, l in enumerate(serve_log) if "disconnected" in l]
        results.check("chardev closed and restored: serve counts the ball gone and finds it "
                      "again, still running",
                      len(found) >= 4 and any(found[-2] < i < found[-1] for i in gone) and
                      "serve still running" in lines, "; ".join(serve_log[-6:]))
        guest.check_monitor(results, "after the chardev came back", lines, decoded("reattach"))
    results.check("serve stops cleanly on SIGTERM", "serve exit 0" in serve_log,
                  "; ".join(serve_log[-3:]))
    return results


def main():
    return guest.guest_test(__doc__, ["--ballmouse", "--evdev-dump", "--spnav-client", "--init",
                                      "--workdir"],
                            MODULES, "-uhid", build_initramfs, run_guest, check_guest)


if __name__ == "__main__":
    sys.exit(main())
