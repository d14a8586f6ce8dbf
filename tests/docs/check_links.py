#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""CTest docs.links: every relative link in the Markdown files resolves.

Usage: check_links.py SOURCE_DIR            checks README.md, CONTRIBUTING.md, CHANGELOG.md, docs/**/*.md
       check_links.py --files FILE...       checks the given files
       check_links.py --index SOURCE_DIR    checks that docs/index.md links every page of docs/
A link [text](target) or ![alt](target) whose target is not a URL must name an existing file or
folder relative to the linking file; a #fragment must be a heading of the target Markdown file
(GitHub's anchors: lower case, punctuation dropped, spaces as hyphens). Links inside code blocks
and code spans are not links. Prints each broken link as FILE:LINE: TARGET: reason; exits 1 if any.
"""
import os
import re
import sys

LINK = re.compile(r'!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)')
HEADING = re.compile(r'^(#{1,6})\s+(.*?)\s*#*\s*$')
URL = re.compile(r'^[a-zA-Z][a-zA-Z0-9+.-]*:')


def strip_code(line, in_fence):
    """Returns (line without code spans, in_fence after this line)."""
    if re.match(r'^\s*(```|~~~)', line):
        return '', not in_fence
    if in_fence:
        return '', True
    return re.sub(r'(`+)(?:(?!\1).)+?\1', '', line), False


def anchor(heading):
    text = re.sub(r'<[^>]+>', '', heading)            # inline HTML
    text = re.sub(r'\[([^\]]*)\]\([^)]*\)', r'\1', text)  # links keep their text
    text = text.replace('`', '').strip().lower()
    text = re.sub(r'[^\w\- ]', '', text)
    return text.replace(' ', '-')


def anchors_of(path, cache={}):
    if path not in cache:
        found, seen, in_fence = set(), {}, False
        with open(path, encoding='utf-8') as f:
            for line in f:
                if re.match(r'^\s*(```|~~~)', line):
                    in_fence = not in_fence
                    continue
                m = None if in_fence else HEADING.match(line)
                if m:
                    a = anchor(m.group(2))
                    n = seen.get(a, 0)
                    seen[a] = n + 1
                    found.add(a if n == 0 else f'{a}-{n}')
        cache[path] = found
    return cache[path]


def check(path):
    """Returns the broken links of one Markdown file (link text may wrap over lines)."""
    lines, in_fence = [], False
    with open(path, encoding='utf-8') as f:
        for raw in f:
            line, in_fence = strip_code(raw.rstrip('\n'), in_fence)
            lines.append(line)
    text = '\n'.join(lines)
    errors = []
    for m in LINK.finditer(text):
        target = m.group(1)
        if URL.match(target):
            continue
        number = text.count('\n', 0, m.start(1)) + 1
        file_part, _, fragment = target.partition('#')
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
        if not os.path.exists(resolved):
            errors.append(f'{path}:{number}: {target}: no such file')
        elif fragment and resolved.endswith('.md') and fragment not in anchors_of(resolved):
            errors.append(f'{path}:{number}: {target}: no heading #{fragment} in {file_part or "this file"}')
    return errors


def markdown_files(source):
    files = [os.path.join(source, n) for n in ('README.md', 'CONTRIBUTING.md', 'CHANGELOG.md')]
    for root, _, names in os.walk(os.path.join(source, 'docs')):
        files += [os.path.join(root, n) for n in sorted(names) if n.endswith('.md')]
    return [f for f in files if os.path.isfile(f)]


def unlisted(source):
    """Returns the Markdown pages of docs/ that docs/index.md does not link to."""
    index = os.path.join(source, 'docs', 'index.md')
    with open(index, encoding='utf-8') as f:
        text = f.read()
    linked = {os.path.normpath(os.path.join(os.path.dirname(index), m.group(1).partition('#')[0]))
              for m in LINK.finditer(text)}
    pages = [f for f in markdown_files(source) if os.sep + 'docs' + os.sep in f and f != index]
    return [p for p in pages if os.path.normpath(p) not in linked]


def main(argv):
    if len(argv) == 2 and argv[0] == '--index':
        missing = unlisted(argv[1])
        for page in missing:
            print(f'{page}: not listed in docs/index.md')
        print(f'{len(missing)} pages missing from docs/index.md')
        return 1 if missing else 0
    if len(argv) >= 2 and argv[0] == '--files':
        files = argv[1:]
    elif len(argv) == 1:
        files = markdown_files(argv[0])
    else:
        sys.stderr.write('usage: check_links.py SOURCE_DIR | --files FILE...\n')
        return 2
    errors = []
    for f in files:
        errors += check(f)
    for e in errors:
        print(e)
    print(f'{len(files)} files checked, {len(errors)} broken links')
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
