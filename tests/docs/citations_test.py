#!/usr/bin/env python3
"""Every Markdown file a tracked file names exists in the repository, and every section it cites
(the file's path, a space, § and the number, such as §3.2) is a numbered heading of that file. A name is looked up as links are written:
relative to the citing file's folder, then to the repository root. All offenders are listed in
one run, each as FILE:LINE: what is wrong."""
import argparse
import pathlib
import re
import subprocess
import sys

# A Markdown file's name as prose and code write it: path characters ending in ".md".
MARKDOWN_NAME = re.compile(r"(?<![\w./-])([\w./-]*[\w-]\.md)\b")
# A citation: the file, then one or more sections, "§3.2", "§3.2, §4" or "§3.2 and §4".
CITATION = re.compile(r"([\w./-]+\.md) (§\d+(?:\.\d+)*(?:(?:, | and | to )§\d+(?:\.\d+)*)*)")
SECTION = re.compile(r"§(\d+(?:\.\d+)*)")
# "## 3 Spaceball", "### 3.2 The motion packet": the number, a space, the title.
HEADING = re.compile(r"^#+ (\d+(?:\.\d+)*) \S")


def tracked_files(root):
    result = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], capture_output=True)
    if result.returncode != 0:
        raise RuntimeError(f"git ls-files failed in {root}: {result.stderr.decode().strip()}")
    return [name for name in result.stdout.decode().split("\0") if name]


def text_of(path):
    """The file's text, or None for a binary file (a NUL byte, or not UTF-8)."""
    data = path.read_bytes()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def resolve(name, citing, files):
    """The repository path the name refers to, or None. A leading / is the repository root, as
    in a GitHub link or a path built from the source directory (${PROJECT_SOURCE_DIR}/README.md)."""
    name = name.lstrip("/")
    for base in (pathlib.PurePosixPath(citing).parent, pathlib.PurePosixPath()):
        parts = []
        for part in (base / name).parts:
            if part == "..":
                if not parts:
                    break
                parts.pop()
            elif part != ".":
                parts.append(part)
        else:
            candidate = "/".join(parts)
            if candidate in files:
                return candidate
    return None


def headings(text):
    return {match.group(1) for line in text.splitlines() if (match := HEADING.match(line))}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--root", required=True, help="the repository's top folder")
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    try:
        files = set(tracked_files(root))
    except (OSError, RuntimeError) as error:
        print(f"FAIL: {error}", file=sys.stderr)
        return 1
    offenders = []
    citations = 0
    section_cache = {}
    for name in sorted(files):
        path = root / name
        if not path.is_file():
            continue
        text = text_of(path)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), start=1):
            for match in MARKDOWN_NAME.finditer(line):
                citations += 1
                if resolve(match.group(1), name, files) is None:
                    offenders.append(f"{name}:{number}: {match.group(1)} is not a file of the "
                                     "repository")
            for match in CITATION.finditer(line):
                target = resolve(match.group(1), name, files)
                if target is None:
                    continue  # already reported above
                if target not in section_cache:
                    section_cache[target] = headings(text_of(root / target) or "")
                for section in SECTION.findall(match.group(2)):
                    if section not in section_cache[target]:
                        offenders.append(f"{name}:{number}: {target} has no section §{section}")
    for offender in offenders:
        print("FAIL:", offender, file=sys.stderr)
    print(f"{citations} Markdown references in {len(files)} files, {len(offenders)} offenders")
    return 1 if offenders else 0


if __name__ == "__main__":
    sys.exit(main())
