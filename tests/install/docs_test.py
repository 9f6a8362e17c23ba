#!/usr/bin/env python3
"""The man pages and the bash completion of `ballmouse` and `ballmouse-sculpt` against the
programs' own --help: every subcommand and option the help lists is in the man page and offered
by the completion, and every option the man page names is one the program has. The man pages
render without a groff warning and carry the program's version; the completion registers itself
and completes a subcommand, an option and the values of --model, --protocol and --stereo."""
import argparse
import pathlib
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "app"))
from checks import Checks  # noqa: E402

checks = Checks()


def check(name, condition, detail=""):
    checks(condition, f"{name}: {detail}")


OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


class Help:
    """What one --help text lists: options, subcommands, and each option's {choices}."""

    def __init__(self, text):
        self.options, self.subcommands, self.choices, self.settings = set(), [], {}, []
        section = None
        for line in text.splitlines():
            if re.match(r"^[A-Z][a-z]+:$", line):
                section = line[:-1]
                continue
            entry = re.match(r"^  (\S+)(.*)$", line)
            if not entry:
                continue
            names, rest = entry.groups()
            if section == "Options":
                self.options.update(OPTION.findall(names))
                values = re.search(r"\{([^}]*)\}", rest)
                if values:
                    for name in OPTION.findall(names):
                        self.choices[name] = [v.strip() for v in values.group(1).split(",")]
            elif section == "Subcommands":
                self.subcommands.append(names)
            elif section == "Settings":
                self.settings.append(names.rstrip(":"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ballmouse", required=True)
    parser.add_argument("--sculpt", required=True)
    parser.add_argument("--source", required=True, type=lambda text: pathlib.Path(text).resolve())
    args = parser.parse_args()
    work = pathlib.Path(tempfile.mkdtemp(prefix="ballmouse-docs-"))
    env = {"PATH": "/usr/bin:/bin", "HOME": str(work), "LC_ALL": "C.UTF-8"}

    def help_of(program, *words):
        result = subprocess.run([program, *words, "--help"], capture_output=True, text=True,
                                env=env, timeout=30)
        check(f"{' '.join(words)} --help", result.returncode == 0, result.stderr)
        return Help(result.stdout)

    def version_of(program):
        return subprocess.run([program, "--version"], capture_output=True, text=True, env=env,
                              timeout=30).stdout.split()[1]

    # Each program's commands: (words, help); ballmouse's subcommands and their verbs too.
    top = help_of(args.ballmouse)
    commands = {(): top}
    for sub in top.subcommands:
        commands[(sub,)] = help_of(args.ballmouse, sub)
        for verb in commands[(sub,)].subcommands:
            commands[(sub, verb)] = help_of(args.ballmouse, sub, verb)
    check("ballmouse lists its subcommands", len(top.subcommands) >= 7, top.subcommands)
    sculpt = help_of(args.sculpt)
    check("ballmouse-sculpt lists its options", len(sculpt.options) >= 25, sculpt.options)

    def man_text(name):
        return (args.source / "docs" / "man" / f"{name}.1").read_text().replace("\\-", "-")

    def check_man(name, program, helps):
        page = args.source / "docs" / "man" / f"{name}.1"
        text = man_text(name)
        rendered = subprocess.run(["man", "--warnings", "-E", "UTF-8", "-l", "-Tutf8", "-Z",
                                   str(page)], capture_output=True, text=True,
                                  env={**env, "MANROFFSEQ": "", "MANWIDTH": "80"}, timeout=30)
        check(f"{name}.1 renders without warnings",
              rendered.returncode == 0 and rendered.stderr == "", rendered.stderr)
        title = re.search(r'^\.TH \S+ 1 \S+ "(\S+) (\S+)"', text, re.M)
        check(f"{name}.1 .TH carries the version", title and title.group(2) == version_of(program),
              title.group(0) if title else "no .TH line")
        listed = set().union(*(h.options for h in helps)) - {"--help"}
        named = set(OPTION.findall(text)) - {"--help"}
        check(f"{name}.1 has every option of --help", listed <= named, sorted(listed - named))
        check(f"{name}.1 names only options the program has", named <= listed,
              sorted(named - listed))
        return text

    text = check_man("ballmouse", args.ballmouse, commands.values())
    headings = re.findall(r'^\.SS "?([a-z][a-z-]*)', text, re.M)
    check("ballmouse.1 has a section for every subcommand",
          sorted(headings) == sorted(top.subcommands), f"{headings} vs {top.subcommands}")
    for words in commands:
        if len(words) == 2:
            check(f"ballmouse.1 describes '{' '.join(words)}'",
                  re.search(rf"^\.(B|BI|BR) {words[1]}\b", text, re.M), "")
    settings = commands[("bridge", "set")].settings
    check("bridge set lists its settings", len(settings) >= 8, settings)
    for key in settings:
        check(f"ballmouse.1 describes the setting {key}", re.search(rf"^\.B {key}$", text, re.M))
    check_man("ballmouse-sculpt", args.sculpt, [sculpt])

    # The completion, in a bash with nothing but bash-completion and the file itself loaded.
    library = pathlib.Path("/usr/share/bash-completion/bash_completion")
    check("bash-completion is installed", library.exists(), str(library))
    if not library.exists():
        checks.finish()

    def complete(name, words):
        function = "_" + name.replace("-", "_")
        line = " ".join(words)
        script = (f"source {library}; source {args.source / 'host' / 'completion' / name}; "
                  "complete -p " + name + "; COMP_WORDS=(\"$@\"); COMP_CWORD=$(($# - 1)); "
                  "COMP_LINE=\"$*\"; COMP_POINT=${#COMP_LINE}; " + function +
                  "; printf '%s\\n' \"${COMPREPLY[@]}\"")
        result = subprocess.run(["bash", "--norc", "--noprofile", "-c", script, "bash", *words],
                                capture_output=True, text=True, env=env, timeout=30, cwd=work)
        check(f"completion of '{line}' runs", result.returncode == 0 and result.stderr == "",
              result.stderr)
        lines = result.stdout.splitlines()
        check(f"{name} completion registers", lines[:1] == [f"complete -F {function} {name}"],
              lines[:1])
        return set(lines[1:])

    check("completes a subcommand", complete("ballmouse", ["ballmouse", "mon"]) == {"monitor"})
    check("completes an option",
          complete("ballmouse", ["ballmouse", "emulate", "--mo"]) == {"--model"})
    check("completes a --model value",
          complete("ballmouse", ["ballmouse", "emulate", "--model", "40"]) == {"4000flx"})
    offered = complete("ballmouse", ["ballmouse", ""])
    check("offers every subcommand", set(top.subcommands) <= offered, offered)
    for words, help in commands.items():
        if not words:
            continue
        offered = complete("ballmouse", ["ballmouse", *words, "--"])
        check(f"offers every option of '{' '.join(words)}'", help.options <= offered,
              sorted(help.options - offered))
        if help.subcommands:
            offered = complete("ballmouse", ["ballmouse", *words, ""])
            check(f"offers the verbs of '{' '.join(words)}'",
                  set(help.subcommands) <= offered, offered)
        for option, values in help.choices.items():
            offered = complete("ballmouse", ["ballmouse", *words, option, ""])
            check(f"offers the values of {' '.join(words)} {option}", set(values) == offered,
                  f"{values} vs {offered}")
    offered = complete("ballmouse", ["ballmouse", "bridge", "set", ""])
    check("offers every bridge setting", set(settings) == offered, f"{settings} vs {offered}")
    check("found --model values", commands[("emulate",)].choices.get("--model"), "")
    offered = complete("ballmouse-sculpt", ["ballmouse-sculpt", "--"])
    check("offers every option of ballmouse-sculpt", sculpt.options <= offered,
          sorted(sculpt.options - offered))
    for option, values in sculpt.choices.items():
        offered = complete("ballmouse-sculpt", ["ballmouse-sculpt", option, ""])
        check(f"offers the values of ballmouse-sculpt {option}", set(values) == offered,
              f"{values} vs {offered}")
    check("found --stereo values", sculpt.choices.get("--stereo"), "")
    checks.finish()


if __name__ == "__main__":
    main()
