#!/usr/bin/env python3
"""The session-log reference of docs/sculpting.md §8 against the program: every event the parser
knows (host/sculpt/session_event.cpp) and every command it runs (host/sculpt/session_commands.cpp)
has a row in the reference's tables and appears in one of its examples, and every example (each
fenced ```jsonl block) replays with `ballmouse-sculpt --headless --replay` exit 0 and nothing
refused. The names are read from the parser's own source, so a new command without its
documentation fails here."""
import argparse
import json
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

# The tally the app tests keep: every check counts, failures are listed, then "N passed, N failed".
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "app"))
from checks import Checks  # noqa: E402


def names_in_source(path, variable):
    """The strings the parser compares `variable` with: `variable == "name"`."""
    return sorted(set(re.findall(rf'\b{variable} == "([a-z-]+)"', path.read_text())))


def reference_section(doc):
    """The text of section 8 (the session log), up to the next top-level section."""
    match = re.search(r"^## 8 .*?(?=^## \d+ |\Z)", doc, re.M | re.S)
    return match.group(0) if match else ""


def table_names(text):
    """Every `name` in the first column of a table row."""
    names = set()
    for line in text.splitlines():
        if line.startswith("| "):
            names.update(re.findall(r"`([a-z-]+)`", line.split("|")[1]))
    return names


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True, help="ballmouse-sculpt")
    parser.add_argument("--root", required=True, help="the repository's top folder")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    check = Checks()
    events = names_in_source(root / "host/sculpt/session_event.cpp", "kind")
    commands = names_in_source(root / "host/sculpt/session_commands.cpp", "name")
    check(len(events) >= 9, f"the parser's events: only {events} found")
    check(len(commands) >= 30, f"the parser's commands: only {commands} found")

    reference = reference_section((root / "docs/sculpting.md").read_text())
    check(reference != "", "docs/sculpting.md has no '## 8 ' section")
    blocks = re.findall(r"^```jsonl\n(.*?)^```", reference, re.M | re.S)
    check(len(blocks) >= 5, f"only {len(blocks)} ```jsonl examples")
    lines = []
    for block in blocks:
        for line in block.splitlines():
            try:
                lines.append(json.loads(line))
            except json.JSONDecodeError as error:
                check(False, f"example line {line!r} is not JSON: {error}")
    example_events = {line.get("ev") for line in lines}
    example_commands = {line.get("name") for line in lines if line.get("ev") == "cmd"}
    documented = table_names(reference)
    for kind, names, used in [("event", events, example_events),
                              ("command", commands, example_commands)]:
        for name in names:
            check(name in documented, f"{kind} {name}: no table row of §8 names it")
            check(name in used, f"{kind} {name}: no example uses it")
    for name in sorted((example_events - set(events)) | (example_commands - set(commands))):
        check(False, f"the examples use {name!r}, which the parser does not know")

    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-session-reference-"))
    env = {"PATH": "/usr/bin:/bin", "HOME": str(work / "home"),
           "XDG_CONFIG_HOME": str(work / "config"), "XDG_STATE_HOME": str(work / "state")}
    mesh = work / "octahedron.obj"
    shutil.copy(root / "tests/sculpt/data/octahedron.obj", mesh)

    def replay(log):
        return subprocess.run([args.program, "--headless", "--replay", str(log), "--open",
                               str(mesh)], capture_output=True, text=True, env=env, timeout=120)

    for number, block in enumerate(blocks, start=1):
        log = work / f"example-{number}.jsonl"
        log.write_text(block)
        result = replay(log)
        check(result.returncode == 0 and "refused" not in result.stderr,
              f"example {number} ({block.splitlines()[0][:60]}): exit {result.returncode}, "
              f"stderr {result.stderr[:600]!r}")

    # The parser's names are all it knows: any other command stops a replay.
    log = work / "unknown.jsonl"
    log.write_text('{"ev":"cmd","name":"frobnicate"}\n')
    result = replay(log)
    check(result.returncode == 1 and 'unknown command "frobnicate"' in result.stderr,
          f"an unknown command: exit {result.returncode}, stderr {result.stderr[:300]!r}")

    print(f"{len(events)} events, {len(commands)} commands, {len(blocks)} examples")
    if not check.failures:
        shutil.rmtree(work)
    check.finish()


if __name__ == "__main__":
    main()
