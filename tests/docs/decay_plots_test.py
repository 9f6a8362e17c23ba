#!/usr/bin/env python3
"""The decay-function plots of docs/sculpting.md §3.4: docs/plots/decay_plots.py, run as a user
runs it against the built ballmouse-sculpt, draws the committed docs/images/decay-*.png pixel for
pixel, and the values the program computed equal the table of docs/sculpting.md §3.3 at its
sample points (r = 0, 0.25, 0.5, 0.75, 1)."""
import argparse
import importlib.util
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import zlib

# The tally the app tests keep: every check counts, failures are listed, then "N passed, N failed".
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "app"))
from checks import Checks  # noqa: E402


def pixels(path):
    """The image's header and its uncompressed rows, so that another zlib's bytes still match."""
    data = path.read_bytes()
    header, rows, at = b"", b"", 8
    while at < len(data):
        length = int.from_bytes(data[at:at + 4], "big")
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            rows += body
        at += 12 + length
    return header, zlib.decompress(rows)


def value_table(doc):
    """{name: {r: f}} from the table of section 3.3."""
    section = re.search(r"^### 3\.3 .*?(?=^#)", doc, re.M | re.S)
    if not section:
        return {}
    rows = [line.strip("|").split("|") for line in section.group(0).splitlines()
            if line.startswith("|")]
    header = [cell.strip().removeprefix("r = ") for cell in rows[0]]
    table = {}
    for row in rows[2:]:
        cells = [cell.strip() for cell in row]
        table[cells[0]] = {float(r): float(f) for r, f in zip(header[1:], cells[1:])}
    return table


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True, help="ballmouse-sculpt")
    parser.add_argument("--root", required=True, help="the repository's top folder")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    script = root / "docs/plots/decay_plots.py"
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-decay-plots-"))
    env = {"PATH": "/usr/bin:/bin", "HOME": str(work)}
    check = Checks()

    result = subprocess.run([sys.executable, str(script), "--program", args.program, "--out",
                             str(work / "images")], capture_output=True, text=True, env=env,
                            timeout=300)
    check(result.returncode == 0,
          f"decay_plots.py: exit {result.returncode}, stderr {result.stderr[:600]!r}")
    committed = sorted(p.name for p in (root / "docs/images").glob("decay-*.png"))
    drawn = sorted(p.name for p in (work / "images").glob("decay-*.png"))
    check(drawn == committed and len(drawn) == 14,
          f"one plot per function: drawn {drawn}, committed {committed}")
    for name in committed:
        fresh = work / "images" / name
        check(fresh.is_file() and pixels(fresh) == pixels(root / "docs/images" / name),
              f"{name} differs from what the program draws: regenerate it with "
              "docs/plots/decay_plots.py (docs/sculpting.md §3.4)")

    # The values behind the plots, at the sample points of the table.
    spec = importlib.util.spec_from_file_location("decay_plots", script)
    plots = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plots)
    table = value_table((root / "docs/sculpting.md").read_text())
    check(sorted(table) == sorted(plots.FALLOFFS), f"the value table's rows: {sorted(table)}")
    curves = plots.curves(args.program)
    for name, expected in table.items():
        for r, f in expected.items():
            found = [value for at, value in curves.get(name, []) if abs(at - r) < 1e-6]
            check(found and all(abs(value - f) < 1e-5 for value in found),
                  f"{name}({r}): the program gives {sorted(set(found))[:4]}, the table {f}")

    if not check.failures:
        shutil.rmtree(work)
    check.finish()


if __name__ == "__main__":
    main()
