#!/usr/bin/env python3
"""`ballmouse serve` as a user runs it where the kernel offers no uhid (this machine): each
mistake gets its own clear message and exit status 1 (2 for a usage error), in the order a user
meets them: the settings file, the serial port, /dev/uhid. A settings file that cannot be read
is left as it was. What serve does with a real /dev/uhid is the kernel test's
(tests/system/linux-usb/uhid_test.py)."""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

failures = []


def check(name, condition, detail=""):
    if not condition:
        failures.append(f"{name}: {detail}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ballmouse", required=True)
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-serve-cli-"))
    env = {"PATH": "/usr/bin:/bin", "HOME": str(work), "LC_ALL": "C.UTF-8"}

    def run(*words, extra_env=None):
        return subprocess.run([args.ballmouse, "serve", *words], capture_output=True, text=True,
                              env={**env, **(extra_env or {})}, timeout=30)

    result = run("--help")
    check("--help", result.returncode == 0 and "--serial" in result.stdout, result.stderr)

    result = run("--serial", "/dev/ttyS0", "--personality", "joystick")
    check("an unknown personality is a usage error",
          result.returncode == 2 and "joystick" in result.stderr,
          f"exit {result.returncode}, stderr {result.stderr}")

    bad = work / "bad.conf"
    bad_text = "# mine\nsensitivity lots\n"
    bad.write_text(bad_text)
    result = run("--serial", "/dev/ttyS0", "--config", str(bad))
    check("a bad settings line names the file and line",
          result.returncode == 1 and f"ballmouse serve: {bad}:2: " in result.stderr,
          f"exit {result.returncode}, stderr {result.stderr}")
    check("the bad settings file is left as it was", bad.read_text() == bad_text, bad.read_text())

    missing = work / "no-such-port"
    result = run("--serial", str(missing), "--config", str(work / "a.conf"))
    check("a port that cannot be opened is named with the reason",
          result.returncode == 1 and
          f"ballmouse serve: cannot open {missing}: " in result.stderr,
          f"exit {result.returncode}, stderr {result.stderr}")

    result = run("--serial", "/dev/ttyS0", extra_env={"HOME": ""})
    check("no HOME nor XDG_CONFIG_HOME asks for --config",
          result.returncode == 1 and "--config FILE" in result.stderr,
          f"exit {result.returncode}, stderr {result.stderr}")

    # A working port (an emulated ball on a pty), and no uhid node: the message says what to do.
    link = work / "ttyBALL"
    emulator = subprocess.Popen([args.ballmouse, "emulate", "--model", "4000flx", "--link",
                                 str(link), "--duration", "20"],
                                env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(100):
            if link.is_symlink():
                break
            time.sleep(0.05)
        uhid = work / "uhid"
        result = run("--serial", str(link), "--uhid", str(uhid), "--personality", "generic",
                     extra_env={"XDG_CONFIG_HOME": str(work / "config")})
        check("no uhid node says to load the module",
              result.returncode == 1 and f"cannot open {uhid}: No such file or directory" in
              result.stderr and "modprobe uhid" in result.stderr,
              f"exit {result.returncode}, stderr {result.stderr}")
        saved = work / "config" / "ballmouse" / "serve-ttyBALL.conf"
        check("--personality is kept in the settings file under XDG_CONFIG_HOME",
              saved.exists() and "personality generic\n" in saved.read_text(),
              saved.read_text() if saved.exists() else "no file")
        if not os.path.exists("/dev/uhid"):
            result = run("--serial", str(link), "--config", str(work / "b.conf"))
            check("this machine's missing /dev/uhid is named",
                  result.returncode == 1 and "cannot open /dev/uhid" in result.stderr,
                  f"exit {result.returncode}, stderr {result.stderr}")
    finally:
        emulator.terminate()
        emulator.wait(timeout=30)

    shutil.rmtree(work, ignore_errors=True)
    if failures:
        print("\n".join(failures), file=sys.stderr)
        sys.exit(1)
    print("serve: usage, settings, port and uhid errors all as expected")


if __name__ == "__main__":
    main()
