#!/usr/bin/env python3
"""The session-log reference of docs/sculpting.md §8 against the program: every event the parser
knows (host/sculpt/session_event.cpp) and every command it runs (the command table, as
`ballmouse-sculpt --list-session-commands` prints it) has a row in the reference's tables and
appears in one of its examples; the command tables of §8.3 (each "#### 8.3.N" heading and the
table under it) are byte for byte what `ballmouse-sculpt --list-session-commands --format
markdown` prints (`--write` puts that output into the file); each command's row names exactly
the arguments of its spec and only choices the spec lists; and every example (each fenced
```jsonl block) replays with `ballmouse-sculpt --headless --replay` exit 0 and nothing refused.
A new command or argument without its documentation fails here."""
import argparse
import difflib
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


def table_rows(text):
    """Each table row as (the `names` of its first column, the `words` of its second)."""
    rows = []
    for line in text.splitlines():
        if line.startswith("| "):
            cells = line.split("|")
            rows.append((set(re.findall(r"`([a-z-]+)`", cells[1])),
                         set(re.findall(r"`([a-z-]+)`", cells[2]))))
    return rows


# A heading of §8.3.N, the paragraph under it if any, and its table.
COMMAND_TABLES = re.compile(r"^#### 8\.3\.\d+ .*\n\n(?:(?:[^|\n#].*\n)+\n)?(?:\|.*\n)+", re.M)


def command_tables(doc):
    """The sections of §8.3 that have a table, up to its end, a blank line apart."""
    return "\n".join(match.group(0) for match in COMMAND_TABLES.finditer(doc))


def with_command_tables(doc, generated):
    """The document with its command tables replaced by the generated ones, section by section."""
    sections = [match.group(0) for match in COMMAND_TABLES.finditer(generated)]
    old = list(COMMAND_TABLES.finditer(doc))
    if len(old) != len(sections):
        raise SystemExit(f"docs/sculpting.md has {len(old)} command tables, the program "
                         f"{len(sections)}: add or remove the sections by hand first")
    for match, section in reversed(list(zip(old, sections))):
        doc = doc[:match.start()] + section + doc[match.end():]
    return doc


def run_program(program, env, *arguments):
    result = subprocess.run([program, *arguments], capture_output=True, text=True, env=env,
                            timeout=60)
    if result.returncode != 0:
        raise SystemExit(f"{' '.join(arguments)}: exit {result.returncode}, {result.stderr}")
    return result.stdout


def command_table(program, env):
    """{command: [argument, ...]} from the program's own listing."""
    listing = json.loads(run_program(program, env, "--list-session-commands"))
    return {command["name"]: command["arguments"] for command in listing}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True, help="ballmouse-sculpt")
    parser.add_argument("--root", required=True, help="the repository's top folder")
    parser.add_argument("--write", action="store_true",
                        help="put the program's command tables into docs/sculpting.md and stop")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    check = Checks()
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-session-reference-"))
    env = {"PATH": "/usr/bin:/bin", "HOME": str(work / "home"),
           "XDG_CONFIG_HOME": str(work / "config"), "XDG_STATE_HOME": str(work / "state")}
    doc_path = root / "docs/sculpting.md"
    generated = run_program(args.program, env, "--list-session-commands", "--format", "markdown")
    if args.write:
        doc_path.write_text(with_command_tables(doc_path.read_text(), generated))
        print(f"{doc_path}: command tables written")
        return
    documented_tables = command_tables(doc_path.read_text())
    check(documented_tables == generated,
          "the command tables of docs/sculpting.md §8.3 are not what `ballmouse-sculpt "
          "--list-session-commands --format markdown` prints; regenerate them with "
          f"`{sys.argv[0]} --program {args.program} --root {args.root} --write`:\n" +
          "".join(difflib.unified_diff(documented_tables.splitlines(True),
                                       generated.splitlines(True), "docs/sculpting.md",
                                       "--format markdown")))
    events = names_in_source(root / "host/sculpt/session_event.cpp", "kind")
    table = command_table(args.program, env)
    commands = sorted(table)
    check(len(events) >= 9, f"the parser's events: only {events} found")
    check(len(commands) >= 30, f"the parser's commands: only {commands} found")

    reference = reference_section(doc_path.read_text())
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
    rows = table_rows(reference)
    documented = set().union(*(names for names, _ in rows))
    for kind, names, used in [("event", events, example_events),
                              ("command", commands, example_commands)]:
        for name in names:
            check(name in documented, f"{kind} {name}: no table row of §8 names it")
            check(name in used, f"{kind} {name}: no example uses it")
    for name in sorted((example_events - set(events)) | (example_commands - set(commands))):
        check(False, f"the examples use {name!r}, which the parser does not know")

    # The arguments column of a command's row against the command's spec: every argument is
    # named, and every other word is a choice of one (or a command of the row, "`element` as
    # above" aside, the names in the first column may recur).
    for names, words in rows:
        for name in sorted(names & set(commands)):
            arguments = {argument["name"] for argument in table[name]}
            choices = {choice for argument in table[name] for choice in argument.get("choices", [])}
            check(arguments <= words, f"command {name}: its row does not name "
                  f"{sorted(arguments - words)}")
            check(words <= arguments | choices | names, f"command {name}: its row names "
                  f"{sorted(words - arguments - choices - names)}, which its spec does not list")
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
