#!/usr/bin/env python3
"""`ballmouse bridge flash` against the real avrdude: a test-only AVR109 bootloader
(avr109_responder.py) on a pty stands where Caterina would, found the way the command finds
Caterina (a USB device with Caterina's VID:PID in sysfs, its ttyACM in /dev), with
BALLMOUSE_SYSFS_ROOT and BALLMOUSE_DEV_ROOT pointing at a tree the test builds. The command runs
as a user types it, with a clean environment; avrdude writes the firmware's .hex through the
command's own invocation, and the responder's flash must then equal the .hex byte for byte. A
write cut off halfway is reported and a second run succeeds; a byte stored wrong is a
verification failure; a wrong file, a missing avrdude and a missing bootloader are refused
before anything is erased. No bridge is there to come back, so each good write ends with the
command saying so. `bridge bootloader` finds each board's bootloader waiting in the same tree,
and for HalfKay and the DFU bootloader, which only a USB device can stand in for, programs of
the same names on PATH log what the command runs."""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "app"))
from avr109_responder import BOOTLOADER_START, FLASH_SIZE, Avr109Responder  # noqa: E402
from checks import Checks  # noqa: E402

check = Checks()


def hex_image(path):
    """The flash image an Intel HEX file describes, erased bytes 0xFF, read independently of the
    command under test."""
    image = bytearray(b"\xff" * FLASH_SIZE)
    base = 0
    for line in pathlib.Path(path).read_text().split():
        record = bytes.fromhex(line[1:])
        length, offset, kind, data = record[0], int.from_bytes(record[1:3], "big"), record[3], \
            record[4:4 + record[0]]
        if kind == 0:
            image[base + offset:base + offset + length] = data
        elif kind == 4:
            base = int.from_bytes(data, "big") << 16
        elif kind == 2:
            base = int.from_bytes(data, "big") << 4
    return image


def record(address, data, kind=0):
    body = bytes([len(data), address >> 8 & 0xFF, address & 0xFF, kind]) + bytes(data)
    return ":" + (body + bytes([-sum(body) & 0xFF])).hex().upper() + "\n"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ballmouse", required=True)
    parser.add_argument("--hex", required=True)
    arguments = parser.parse_args()
    if shutil.which("avrdude") is None:
        print("FAIL: avrdude is not installed (scripts/setup.sh installs it)", file=sys.stderr)
        sys.exit(1)
    expected = hex_image(arguments.hex)

    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-flash-"))
    sysfs, dev, home = work / "sys", work / "dev", work / "home"
    for folder in (dev, home, work / "nothing"):
        folder.mkdir()
    usb = sysfs / "bus" / "usb" / "devices"
    (usb / "1-2" / "1-2:1.0" / "tty" / "ttyACM0").mkdir(parents=True)
    (usb / "1-2" / "idVendor").write_text("1b4f\n")  # SparkFun's Pro Micro 5 V Caterina
    (usb / "1-2" / "idProduct").write_text("9205\n")
    port = dev / "ttyACM0"
    env = {"PATH": "/usr/bin:/bin", "HOME": str(home), "BALLMOUSE_SYSFS_ROOT": str(sysfs),
           "BALLMOUSE_DEV_ROOT": str(dev)}

    def flash(*options, environment=env):
        return subprocess.run([arguments.ballmouse, "bridge", "flash", *map(str, options)],
                              capture_output=True, text=True, env=environment, timeout=120)

    def flash_into(responder, *options, environment=env):
        """Stands the responder where sysfs says Caterina's port is, runs the command, and hangs
        the responder up."""
        if port.is_symlink():
            port.unlink()
        port.symlink_to(responder.port)
        result = flash(*options, environment=environment)
        responder.close()
        return result

    def described(result):
        return f"exit {result.returncode}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}"

    # A whole write, found through sysfs.
    responder = Avr109Responder()
    result = flash_into(responder, arguments.hex, "--board", "pro_micro", "--timeout", "3")
    check(f"Caterina is already waiting at {port} (USB device 1-2)" in result.stdout,
          "the waiting bootloader was not found: " + described(result))
    check("written and verified" in result.stdout, "no success line: " + described(result))
    check(responder.flash == expected, "the flash does not equal the .hex: " + described(result))
    check("e" in responder.commands and responder.commands[-1] == "E",
          f"avrdude did not erase, or did not end with E: {''.join(responder.commands)}")
    check(result.returncode == 1 and "the bridge did not come back within 3 s" in result.stderr,
          "no bridge can come back here, and the command must say so: " + described(result))

    # Cut off halfway: reported, then a second run (given the port) succeeds.
    responder = Avr109Responder(cut_after_blocks=40)
    result = flash_into(responder, arguments.hex, "--timeout", "3")
    check(result.returncode == 1 and "avrdude made no progress for 3 s" in result.stderr
          and "run this command again" in result.stderr,
          "the cut-off write was not reported: " + described(result))
    check(responder.flash != expected and responder.blocks_written == 40,
          f"the cut did not happen after 40 blocks ({responder.blocks_written})")
    responder = Avr109Responder(flash=responder.flash)
    result = flash(arguments.hex, "--port", responder.port, "--timeout", "3")
    responder.close()
    check("written and verified" in result.stdout and responder.flash == expected,
          "the second run did not write the whole file: " + described(result))

    # A byte stored wrong: avrdude's read-back finds it.
    responder = Avr109Responder(corrupt_address=0x100)
    result = flash_into(responder, arguments.hex, "--timeout", "3")
    check(result.returncode == 1 and "verification failed" in result.stderr
          and "short RST to GND twice" in result.stderr,
          "the verification failure was not reported: " + described(result))

    # Refused before anything is sent: the responder must see no command at all.
    wrong = {
        "past the bootloader": (record(0x6FF0, [0] * 32) + record(0, [], 1),
                                "past the bootloader's start at 0x7000"),
        "another chip's signature": (record(0, [0] * 16) + record(0, [0x00, 0x84], 4)
                                     + record(0, [0x1E, 0x95, 0x0F]) + record(0, [], 1),
                                     "built for another chip"),
        "a bad checksum": (record(0, [0] * 16)[:-3] + "00\n" + record(0, [], 1),
                           "checksum mismatch"),
        "a cut-short file": (record(0, [0] * 16), "no end-of-file record"),
    }
    for name, (text, message) in wrong.items():
        path = work / "wrong.hex"
        path.write_text(text)
        responder = Avr109Responder()
        result = flash_into(responder, path, "--timeout", "3")
        check(result.returncode == 1 and message in result.stderr
              and "nothing was erased" in result.stderr and not responder.commands,
              f"{name}: not refused before anything was sent: " + described(result)
              + f"\ncommands: {responder.commands}")

    responder = Avr109Responder()
    result = flash_into(responder, arguments.hex, "--timeout", "3",
                        environment=dict(env, PATH=str(work / "nothing")))
    check(result.returncode == 1 and "avrdude not found on PATH" in result.stderr
          and "apt-get install avrdude" in result.stderr and not responder.commands,
          "a missing avrdude was not reported: " + described(result))

    def ballmouse(*words, environment=env):
        return subprocess.run([arguments.ballmouse, "bridge", *map(str, words)],
                              capture_output=True, text=True, env=environment, timeout=120)

    result = ballmouse("bootloader", "--board", "leonardo")
    check(result.returncode == 0
          and f"Caterina is already waiting at {port} (USB device 1-2)" in result.stdout,
          "bridge bootloader did not find the waiting Caterina: " + described(result))

    # HalfKay and the DFU bootloader are USB devices their programs find themselves; what the
    # command runs is shown by a program of the same name on PATH that logs its arguments (the
    # real ones need a USB device, which no pty can stand in for).
    programs = work / "programs"
    programs.mkdir()
    calls = work / "calls"
    for name in ("teensy_loader_cli", "dfu-programmer"):
        script = programs / name
        script.write_text(f'#!/bin/sh\necho "$(basename "$0") $*" >> {calls}\n')
        script.chmod(0o755)
    with_programs = dict(env, PATH=f"{programs}:/usr/bin:/bin")
    loaders = {
        "teensy2": ("1-3", "16c0", "0478", "HalfKay",
                    [f"teensy_loader_cli --mcu=atmega32u4 -w -v {arguments.hex}"],
                    "HalfKay cannot read the flash back"),
        "dfu": ("1-4", "03eb", "2ff4", "the factory DFU bootloader",
                ["dfu-programmer atmega32u4 erase",
                 f"dfu-programmer atmega32u4 flash {arguments.hex}",
                 "dfu-programmer atmega32u4 start"], "written and verified"),
    }
    for board, (device, vendor, product, name, expected_calls, written) in loaders.items():
        (usb / device).mkdir()
        (usb / device / "idVendor").write_text(vendor + "\n")
        (usb / device / "idProduct").write_text(product + "\n")
        result = ballmouse("bootloader", "--board", board)
        check(result.returncode == 0
              and f"{name} is already waiting at USB device {device}" in result.stdout,
              f"bridge bootloader did not find {name}: " + described(result))
        calls.unlink(missing_ok=True)
        result = ballmouse("flash", arguments.hex, "--board", board, "--timeout", "1",
                           environment=with_programs)
        logged = calls.read_text().splitlines() if calls.exists() else []
        check(logged == expected_calls and written in result.stdout,
              f"{board}: ran {logged}, not {expected_calls}: " + described(result))
        shutil.rmtree(usb / device)

    shutil.rmtree(usb / "1-2")
    result = flash(arguments.hex, "--timeout", "3")
    check(result.returncode == 1 and "no ballmouse bridge found" in result.stderr
          and "nor is Caterina waiting" in result.stderr,
          "no bridge and no bootloader was not reported: " + described(result))
    result = ballmouse("bootloader")
    check(result.returncode == 1 and "nor is Caterina waiting" in result.stderr,
          "bridge bootloader without a bridge was not reported: " + described(result))

    shutil.rmtree(work)
    check.finish()


if __name__ == "__main__":
    main()
