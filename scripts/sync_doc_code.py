#!/usr/bin/env python3
# SPDX-License-Identifier: LGPL-3.0-or-later
# Copyright (c) 2026 Shape_interpolation contributors
"""Keeps the code blocks of the Markdown documents equal to the sources they show.

A block is announced by a comment line right before its fence:

    <!-- code: examples/animation.cpp#path -->      the snippet `path` of the file
    <!-- code: examples/minimal.cpp -->             the whole file

A snippet is the text between two lines `//! [name]` of the file (the markers Doxygen's
\\snippet reads), without its common indentation and without the markers of other snippets
inside it. Paths are relative to the repository's root. Forges and Doxygen both hide the
comment and show the fenced block.

    scripts/sync_doc_code.py           rewrites the blocks of every document in place
    scripts/sync_doc_code.py --check   changes nothing; exits with 1 and names every block
                                       that differs from its source
    --root DIR                         the repository's root (default: this script's parent's)
"""

import argparse
import pathlib
import re
import sys
import textwrap

ROOT = pathlib.Path(__file__).resolve().parent.parent  # --root replaces it
DOCUMENTS = ["README.md", "doc/manual.md", "doc/tutorial.md", "doc/python.md"]
MARKER = re.compile(r"^<!-- code: (?P<path>[^#\s]+)(?:#(?P<snippet>[\w-]+))? -->$")
SNIPPET_MARKER = re.compile(r"^\s*//! \[[\w-]+\]\s*$")
LANGUAGES = {".cpp": "cpp", ".h": "cpp", ".py": "python", ".txt": "cmake", ".cmake": "cmake"}


class SyncError(Exception):
    pass


def source_text(path, snippet):
    """The text a marker names: the whole file, or its snippet."""
    file = ROOT / path
    if not file.is_file():
        raise SyncError(f"{path}: no such file")
    text = file.read_text(encoding="utf-8")
    if snippet is None:
        return text
    lines = text.splitlines(keepends=True)
    bounds = [i for i, line in enumerate(lines) if line.strip() == f"//! [{snippet}]"]
    if len(bounds) != 2:
        raise SyncError(f"{path}: snippet [{snippet}] needs exactly two marker lines, found {len(bounds)}")
    body = [line for line in lines[bounds[0] + 1 : bounds[1]] if not SNIPPET_MARKER.match(line)]
    return textwrap.dedent("".join(body))


def fence(path, text):
    language = LANGUAGES.get(pathlib.PurePath(path).suffix, "")
    return [f"```{language}\n", text if text.endswith("\n") else text + "\n", "```\n"]


def synced(document, lines):
    """The document's lines with every announced block replaced by its source, and the
    labels of the blocks that changed."""
    out, changed, i = [], [], 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        i += 1
        match = MARKER.match(line.rstrip("\n"))
        if not match:
            continue
        label = f"{document}:{i}: {match['path']}" + (f"#{match['snippet']}" if match["snippet"] else "")
        if i >= len(lines) or not lines[i].startswith("```"):
            raise SyncError(f"{label}: the marker is not followed by a fenced block")
        end = i + 1
        while end < len(lines) and lines[end].rstrip("\n") != "```":
            end += 1
        if end == len(lines):
            raise SyncError(f"{label}: the fenced block is not closed")
        block = fence(match["path"], source_text(match["path"], match["snippet"]))
        if "".join(lines[i : end + 1]) != "".join(block):
            changed.append(label)
        out.extend(block)
        i = end + 1
    return out, changed


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="change nothing; fail if a block differs")
    parser.add_argument("--root", type=pathlib.Path, help="the repository's root")
    args = parser.parse_args()
    global ROOT
    if args.root:
        ROOT = args.root.resolve()
    all_changed = []
    try:
        for document in DOCUMENTS:
            file = ROOT / document
            lines = file.read_text(encoding="utf-8").splitlines(keepends=True)
            out, changed = synced(document, lines)
            all_changed += changed
            if changed and not args.check:
                file.write_text("".join(out), encoding="utf-8")
    except SyncError as error:
        print(f"sync_doc_code: {error}", file=sys.stderr)
        return 2
    for label in all_changed:
        print(f"{'differs' if args.check else 'updated'}: {label}")
    if args.check and all_changed:
        print("run scripts/sync_doc_code.py to update the blocks", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
