#!/usr/bin/env python3
"""`cpack -G DEB` on the build tree, and the .deb it makes as Debian sees it: the control fields,
a Depends that names the package of every library the programs link (dpkg-shlibdeps), only the
user-facing files under /usr (unpacked with dpkg-deb -x), root ownership and the usual modes,
maintainer scripts that reload the udev rules and survive a system without udevadm, and a
lintian verdict without errors. The whole lintian output is printed."""
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "app"))
from checks import Checks  # noqa: E402
from install_support import (PROGRAMS, arguments, described, expected_files,  # noqa: E402
                             files_under)

check = Checks()


def main():
    args = arguments()
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-package-"))
    env = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "HOME": str(work), "LC_ALL": "C.UTF-8"}

    def run(*words, path=env["PATH"]):
        return subprocess.run(list(map(str, words)), capture_output=True, text=True,
                              env={**env, "PATH": path}, timeout=300)

    started = time.monotonic()
    built = run("cpack", "-G", "DEB", "--config", args.build / "CPackConfig.cmake", "-B", work)
    print(f"cpack took {time.monotonic() - started:.1f} s")
    check(built.returncode == 0, f"cpack: {described(built)}")
    debs = list(work.glob("*.deb"))
    check(len(debs) == 1, f"cpack made {debs}")
    if len(debs) != 1:
        check.finish()
    deb = debs[0]

    fields = {}
    for line in run("dpkg-deb", "--field", deb).stdout.splitlines():
        if not line.startswith(" ") and ":" in line:
            key, value = line.split(":", 1)
            fields[key] = value.strip()
    version = run(args.build / "ballmouse", "--version").stdout.split()[1]
    for key, wanted in [("Package", "ballmouse"), ("Version", version),
                        ("Architecture", run("dpkg", "--print-architecture").stdout.strip()),
                        ("Section", "utils"), ("Priority", "optional")]:
        check(fields.get(key) == wanted, f"{key}: {fields.get(key)!r}, not {wanted!r}")
    check(re.fullmatch(r".+ <[^@ ]+@[^> ]+>", fields.get("Maintainer", "")),
          f"Maintainer: {fields.get('Maintainer')!r}")
    check(fields.get("Description", "").startswith("vintage serial 6-DOF"),
          f"Description: {fields.get('Description')!r}")

    # Depends names the package of every shared library the programs need.
    root = work / "root"
    run("dpkg-deb", "-x", deb, root)
    depends = {re.split(r"[ (]", d.strip())[0] for d in fields.get("Depends", "").split(",")}
    for program in PROGRAMS:
        dump = run("objdump", "-p", root / "usr" / program).stdout
        for library in re.findall(r"^\s+NEEDED\s+(\S+)$", dump, re.M):
            found = run("dpkg", "-S", f"*/{library}").stdout.splitlines()
            owners = {line.split(":")[0] for line in found if line}
            check(owners & depends, f"{program} needs {library} ({owners}), Depends has {depends}")

    # Exactly the user-facing files, under /usr, owned by root, with the usual modes.
    expected = ["usr/" + name for name in expected_files(args.source)]
    unpacked = files_under(root)
    check(unpacked == expected, f"package files: extra {sorted(set(unpacked) - set(expected))}, "
          f"missing {sorted(set(expected) - set(unpacked))}")
    for line in run("dpkg-deb", "--contents", deb).stdout.splitlines():
        mode, owner, _, _, _, name = line.split(None, 5)
        check(owner == "root/root", f"{name} is owned by {owner}")
        wanted = ("drwxr-xr-x" if mode.startswith("d") else
                  "-rwxr-xr-x" if name.lstrip("./") in ["usr/" + p for p in PROGRAMS] else
                  "-rw-r--r--")
        check(mode == wanted, f"{name} has mode {mode}, not {wanted}")

    # The maintainer scripts reload the rules where udevadm is, and never fail where it is not.
    control = work / "control"
    run("dpkg-deb", "--control", deb, control)
    fake = work / "fake-bin"
    fake.mkdir()
    calls = work / "udevadm-calls"
    # A stand-in for systemd-sysusers too, so the test never adds a group to this machine.
    for tool in ["udevadm", "systemd-sysusers"]:
        (fake / tool).write_text(f'#!/bin/sh\necho "{tool} $*" >> "{calls}"\nexit 1\n')
        os.chmod(fake / tool, 0o755)
    for script, argument in [("postinst", "configure"), ("postrm", "remove")]:
        path = control / script
        check(path.exists() and (path.stat().st_mode & 0o777) == 0o755,
              f"{script} missing or not 0755")
        calls.unlink(missing_ok=True)
        with_udevadm = run("sh", path, argument, path=f"{fake}:/usr/bin:/bin")
        check(with_udevadm.returncode == 0, f"{script} with a failing udevadm: {described(with_udevadm)}")
        check(calls.exists() and "control --reload-rules" in calls.read_text(),
              f"{script} did not reload the udev rules")
        if script == "postinst":
            check(calls.exists() and "systemd-sysusers ballmouse.conf" in calls.read_text(),
                  "postinst did not create the group of /dev/uhid")
        bare = fake.parent / "bare-bin"
        bare.mkdir(exist_ok=True)
        for tool in ["sh", "true"]:
            if not (bare / tool).exists():
                (bare / tool).symlink_to(f"/bin/{tool}")
        without = run("/bin/sh", path, argument, path=str(bare))
        check(without.returncode == 0, f"{script} without udevadm: {described(without)}")

    started = time.monotonic()
    lintian = run("lintian", "--fail-on", "error", "--tag-display-limit", "0", "--display-info",
                  deb)
    print(f"lintian took {time.monotonic() - started:.1f} s; its output:")
    print(lintian.stdout + lintian.stderr or "(nothing)")
    errors = [line for line in lintian.stdout.splitlines() if line.startswith("E:")]
    check(lintian.returncode == 0 and not errors,
          f"lintian: {errors or described(lintian)}")
    check.finish()


if __name__ == "__main__":
    main()
