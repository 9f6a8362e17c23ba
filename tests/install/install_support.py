"""What the install tests share: what `cmake --install` puts under a prefix, relative to it (the
same list for a temporary prefix and for the Debian package's /usr; the docs are whichever pages
docs/ holds), their command line, and how a failed run is described."""
import argparse
import pathlib

PROGRAMS = ["bin/ballmouse", "bin/ballmouse-sculpt"]
DOC = "share/doc/ballmouse"


def expected_files(source):
    files = PROGRAMS + [
        "share/man/man1/ballmouse.1.gz",
        "share/man/man1/ballmouse-sculpt.1.gz",
        "share/bash-completion/completions/ballmouse",
        "share/bash-completion/completions/ballmouse-sculpt",
        "lib/udev/rules.d/70-ballmouse.rules",
        "lib/udev/rules.d/71-ballmouse-serve.rules",
        "lib/systemd/system/ballmouse-serve@.service",
        "lib/sysusers.d/ballmouse.conf",
        "share/applications/ballmouse-sculpt.desktop",
        "share/icons/hicolor/scalable/apps/ballmouse-sculpt.svg",
        f"{DOC}/README.md",
        f"{DOC}/copyright",
        f"{DOC}/changelog.gz",
    ]
    docs = source / "docs"
    pages = [p for p in docs.rglob("*.md")] + list(docs.glob("images/*.png"))
    files += [f"{DOC}/docs/{p.relative_to(docs)}" for p in pages
              if p.relative_to(docs).parts[0] != "man"]
    return sorted(files)


def files_under(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if not p.is_dir())


def arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True, type=lambda text: pathlib.Path(text).resolve())
    parser.add_argument("--source", required=True, type=lambda text: pathlib.Path(text).resolve())
    return parser.parse_args()


def described(result):
    return (f"exit {result.returncode}, stdout {result.stdout[-600:]!r}, "
            f"stderr {result.stderr[-600:]!r}")
