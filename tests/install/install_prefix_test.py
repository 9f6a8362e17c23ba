#!/usr/bin/env python3
"""`cmake --install` into a temporary prefix, and the installed programs run from there as a
user runs them: exactly the expected files with the usual modes, `ballmouse` decoding what its
emulator sends, `ballmouse-sculpt` replaying and saving a mesh headless, the man pages opened
by man, the completion loaded by bash, the desktop entry valid and the copyright file in
Debian's machine-readable format."""
import gzip
import pathlib
import stat
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "app"))
from checks import Checks  # noqa: E402
from install_support import (DOC, PROGRAMS, arguments, described,  # noqa: E402
                             expected_files, files_under)

check = Checks()


def main():
    args = arguments()
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-install-"))
    prefix = work / "prefix with space"
    env = {"PATH": f"{prefix / 'bin'}:/usr/bin:/bin", "HOME": str(work / "home"),
           "XDG_STATE_HOME": str(work / "state"), "XDG_CONFIG_HOME": str(work / "config"),
           "LC_ALL": "C.UTF-8"}

    def run(*words, **options):
        return subprocess.run(list(words), capture_output=True, text=True, env=env, timeout=120,
                              cwd=work, **options)

    result = run("cmake", "--install", str(args.build), "--prefix", str(prefix))
    check(result.returncode == 0, f"cmake --install: {described(result)}")
    installed = files_under(prefix)
    expected = expected_files(args.source)
    check(installed == expected, f"installed files: extra {sorted(set(installed) - set(expected))}"
          f", missing {sorted(set(expected) - set(installed))}")
    for name in installed:
        mode = stat.S_IMODE((prefix / name).stat().st_mode)
        wanted = 0o755 if name in PROGRAMS else 0o644
        check(mode == wanted, f"{name} has mode {mode:o}, not {wanted:o}")

    # The installed programs, found on PATH, nothing of the build tree on the way.
    version = run("ballmouse", "--version")
    check(version.returncode == 0 and version.stdout.startswith("ballmouse "),
          f"ballmouse --version: {described(version)}")
    session = run("sh", "-c", "ballmouse emulate --model 3003 --offline | ballmouse decode")
    check(session.returncode == 0 and '"model":"3003"' in session.stdout
          and '"type":"motion"' in session.stdout, f"emulate | decode: {described(session)}")
    log = work / "session.jsonl"
    log.write_text('{"ev":"cmd","name":"primitive","shape":"icosphere","level":2}\n')
    mesh = work / "out.ply"
    sculpt = run("ballmouse-sculpt", "--headless", "--replay", str(log), "--save", str(mesh))
    check(sculpt.returncode == 0 and mesh.exists() and mesh.stat().st_size > 1000,
          f"ballmouse-sculpt --headless: {described(sculpt)}")

    man = run("man", "-P", "cat", "-l", str(prefix / "share/man/man1/ballmouse-sculpt.1.gz"))
    check(man.returncode == 0 and "--device-recording" in man.stdout.replace("\u2010", "-"),
          f"man ballmouse-sculpt: {described(man)}")
    completion = run("bash", "--norc", "--noprofile", "-c",
                     f"source '{prefix}/share/bash-completion/completions/ballmouse'; "
                     "complete -p ballmouse")
    check(completion.stdout.strip() == "complete -F _ballmouse ballmouse",
          f"installed completion: {described(completion)}")
    desktop = run("desktop-file-validate", str(prefix / "share/applications/ballmouse-sculpt.desktop"))
    check(desktop.returncode == 0 and desktop.stdout == "", f"desktop-file-validate: {described(desktop)}")

    copyright_text = (prefix / DOC / "copyright").read_text()
    license_text = (args.source / "LICENSE").read_text()
    check(copyright_text.startswith(
        "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/\n"),
        "copyright: no Format line")
    check("\nFiles: *\n" in copyright_text and "\nLicense: Expat\n" in copyright_text,
          f"copyright: no Files/License stanza in {copyright_text[:300]!r}")
    last_line = license_text.strip().splitlines()[-1]
    check(f" {last_line}\n" in copyright_text + "\n", "copyright: the licence text is not whole")
    changelog = gzip.decompress((prefix / DOC / "changelog.gz").read_bytes()).decode()
    check(changelog.startswith(f"ballmouse ({version.stdout.split()[1]}) "),
          f"changelog.gz does not start at this version: {changelog[:80]!r}")
    check.finish()


if __name__ == "__main__":
    main()
