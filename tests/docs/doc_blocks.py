#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Runs what the documentation says: the tests that take their files and commands from docs/.

Usage: doc_blocks.py WORK MARKER [--fresh] [--replace OLD NEW]... MARKDOWN...

With --fresh, empties WORK (a scratch folder) first. From the Markdown files, writes every fenced
code block whose first line (or second, after a `#!` line) is `# file: NAME` or `// file: NAME` to
WORK/NAME (a file given in two documents must be the same in both: the README's example is
docs/embedding.md's), then runs, in WORK and in order, every `sh` block whose first line is
`# MARKER: WHAT`, each with `sh -ex`, after replacing each OLD by its NEW (the docs' install
prefix by the test's, say; each OLD must occur in some block, so that a changed doc cannot
silently run with its own values). Fails on the first command that fails.
Used by package.docs_consumer (MARKER `consumer test`) and the cluster tests (docs/cluster.md).
"""
import os
import re
import shutil
import subprocess
import sys

FENCE = re.compile(r'^```(\w*)\s*$')
FILE_MARK = re.compile(r'^(?:#|//) file: (\S+)\s*$')


def blocks(path):
    """Yields (language, lines) of each fenced code block."""
    lang, body = None, []
    with open(path, encoding='utf-8') as f:
        for line in f:
            line = line.rstrip('\n')
            m = FENCE.match(line)
            if lang is None and m:
                lang, body = m.group(1), []
            elif lang is not None and line == '```':
                yield lang, body
                lang = None
            elif lang is not None:
                body.append(line + '\n')


def parse(argv):
    """Returns (work, marker, fresh, [(old, new)], docs), or None for a bad command line."""
    if len(argv) < 3:
        return None
    work, marker, rest, replacements, fresh = argv[0], argv[1], argv[2:], [], False
    while rest and rest[0] in ('--replace', '--fresh'):
        if rest[0] == '--fresh':
            fresh, rest = True, rest[1:]
            continue
        if len(rest) < 3:
            return None
        replacements.append((rest[1], rest[2]))
        rest = rest[3:]
    return (work, marker, fresh, replacements, rest) if rest else None


def collect(docs, marker):
    """Returns ({name: (doc, text)}, [(doc, what, script)]), or a string saying what is wrong."""
    run_mark = re.compile(r'^# ' + re.escape(marker) + r': (.+?)\s*$')
    files, steps = {}, []
    for doc in docs:
        for lang, body in blocks(doc):
            if not body:
                continue
            mark_line = body[1] if body[0].startswith('#!') and len(body) > 1 else body[0]
            file_mark, step_mark = FILE_MARK.match(mark_line), run_mark.match(body[0])
            if file_mark:
                name, text = file_mark.group(1), ''.join(body)
                if name in files and files[name][1] != text:
                    return f'{name} differs between {files[name][0]} and {doc}'
                files[name] = (doc, text)
            elif step_mark and lang == 'sh':
                steps.append((doc, step_mark.group(1), ''.join(body)))
    return files, steps


def main(argv):
    parsed = parse(argv)
    if parsed is None:
        sys.stderr.write('usage: doc_blocks.py WORK MARKER [--fresh] [--replace OLD NEW]... MARKDOWN...\n')
        return 2
    work, marker, fresh, replacements, docs = parsed
    found = collect(docs, marker)
    if isinstance(found, str):
        print(f'FAILED: {found}')
        return 1
    files, steps = found
    if not steps:
        print(f'FAILED: no `# {marker}:` blocks in {", ".join(docs)}')
        return 1
    for old, _ in replacements:
        if not any(old in script for _, _, script in steps):
            print(f'FAILED: no `# {marker}:` block contains {old!r} any more (update the test)')
            return 1
    if fresh:
        shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work, exist_ok=True)
    for name, (doc, text) in sorted(files.items()):
        path = os.path.join(work, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, 'w', encoding='utf-8') as f:
            f.write(text)
        print(f'wrote {name} (from {os.path.basename(doc)})')
    for doc, what, script in steps:
        for old, new in replacements:
            script = script.replace(old, new)
        print(f'--- {what} ({os.path.basename(doc)})', flush=True)
        if subprocess.run(['sh', '-ex', '-c', script], cwd=work).returncode != 0:
            print(f'FAILED: {what}')
            return 1
    print(f'{len(files)} files, {len(steps)} steps from the docs: all passed')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
