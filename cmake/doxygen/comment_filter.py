#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Doxygen INPUT_FILTER: swarmbot's headers write their contracts as plain `//` comments.

Prints the header given as the only argument with
  - the comment block at the top of the file (after `#pragma once`) as the file's description
    (`/// \\file`),
  - every other whole-line `//` comment as a `///` doc comment (it documents what follows),
    except section rulers (`// ---- sensors ----`), which stay plain comments,
  - a `//` comment after a member declaration (`int x;  // ...`) as `///<` (documents that member),
and, outside `code spans`, the characters Doxygen would read as commands or HTML escaped, since
the comments are plain text. Line numbers are kept, so Doxygen's warnings point at the header.
"""
import re
import sys

SPECIAL = re.compile(r'([\\@<>&#%$])')
WHOLE_LINE = re.compile(r'^(\s*)//(?![/!])\s?(.*)$')
TRAILING = re.compile(r'^(.*?;)(\s*)//(?![/!<])\s?(.*)$')


def escape(text):
    """Escapes Doxygen's special characters outside backtick code spans."""
    parts = text.split('`')
    for i in range(0, len(parts), 2):  # even parts lie outside code spans
        parts[i] = SPECIAL.sub(r'\\\1', parts[i])
    if len(parts) % 2 == 0:  # an unpaired backtick: escape the rest as well
        parts[-1] = SPECIAL.sub(r'\\\1', parts[-1])
    return '`'.join(parts)


def is_comment(line):
    return WHOLE_LINE.match(line) is not None and not line.strip().startswith('// SPDX')


def convert(lines):
    out = []
    for i, line in enumerate(lines):
        # `#pragma once` directly above the file's comment block: Doxygen needs no pragma, so the
        # line becomes the block's `\file` command (the line count stays the same).
        if line.strip() == '#pragma once' and i + 1 < len(lines) and is_comment(lines[i + 1]):
            out.append('/// \\file\n')
            continue
        whole = WHOLE_LINE.match(line)
        # Section rulers (`// ---- sensors ----`) head a group of declarations, they document none.
        if whole and re.match(r'^(-{3,}|={3,})', whole.group(2)):
            out.append(line)
            continue
        if whole and not line.strip().startswith('// SPDX'):
            out.append(f'{whole.group(1)}/// {escape(whole.group(2))}\n')
            continue
        trailing = TRAILING.match(line)
        if trailing and '"' not in trailing.group(1):
            out.append(f'{trailing.group(1)}{trailing.group(2)}///< {escape(trailing.group(3))}\n')
            continue
        out.append(line)
    return out


def main():
    if len(sys.argv) != 2:
        sys.stderr.write('usage: comment_filter.py HEADER\n')
        return 2
    with open(sys.argv[1], encoding='utf-8') as f:
        sys.stdout.write(''.join(convert(f.readlines())))
    return 0


if __name__ == '__main__':
    sys.exit(main())
