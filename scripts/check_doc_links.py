#!/usr/bin/env python3
"""Every documentation reference in the repository resolves inside it.

Scans the tracked files (`git ls-files`; binary files and the change log are skipped) and fails,
listing file:line, when
  - a reference to a Markdown file (`docs/<file>.md`, `<file>.md`, `validation/fluid.md`,
    `../<file>.md`, links included) names a file that exists neither beside the citing file, nor
    in docs/, nor at the root;
  - a reference names a heading, `<file>.md, "Heading"` or `<file>.md "Heading"` (the quote may
    wrap over lines, also inside comments), and that file has no such heading. A heading matches
    as written, or without its leading number ("2. Fluid" is also "Fluid"), or without a closing
    parenthesis ("Higher-order surfaces (cubic splines, ...)" is also "Higher-order surfaces");
    a paragraph's bold run-in title (`**The first guess** ...`) counts as a heading;
  - a reference names a section by number, `<file>.md section 7`, `<file>.md sections 2 and 4`,
    `<file>.md sec. 8`, `<file>.md 8`, and that file has no heading numbered so ("## 7. ...");
  - a document is cited by its bare upper-case name and a section number, without its file name;
  - a line cites the project's issue tracker by number, or a path outside the repository (the
    shared folder beside it, the machine's work folders).

Only the standard library; run from anywhere: `python3 scripts/check_doc_links.py`. Exit status 0
when every reference resolves, 1 otherwise.
"""

import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Markdown files of other projects that the code writes or cites by name (the FMI Cross-Check
# layout's per-model ReadMe.md and its rules document), not files of this repository; and the
# change log, which may be absent.
FOREIGN = {"ReadMe.md", "FMI-CROSS-CHECK-RULES.md", "CHANGELOG.md"}

# A Markdown file name: a path of plain components ending in `.md`, not part of a URL or of a
# longer dotted name (Python's `self.md.guid`).
MD = re.compile(r"(?<![\w/.:-])((?:\.\./|[\w.-]+/)*[\w-]+\.md)(?![\w(]|\.\w)")
# What may follow the file name: a quoted heading, or a section number.
HEADING_AFTER = re.compile(r'\A(?=[, \t\n]),?[ \t]*(?:\n[ \t]*(?://[!/]?|#)?[ \t]*)?"([^"]{1,200})"')
SECTION_AFTER = re.compile(
    r"\A,?(?:[ \t]+(?:sections?[ \t]+|sec\.[ \t]*)?|[ \t]*\n[ \t]*(?://[!/]?|#)?[ \t]*(?:sections?[ \t]+|sec\.[ \t]*))"
    r"(\d+)(?:(?:[ \t]*(?:,|and|-)[ \t]*)(\d+))?(?![\w.]\d|\d)"
)
# A document cited by its bare upper-case name and a section number, without ".md".
BARE = re.compile(r"\b([A-Z][A-Z_]{3,})[ \t]+(?:sections?|sec\.)[ \t]*\d")
TRACKER = re.compile(r"\bissues?[ \t]*[#-]?[ \t]*[0-9]", re.IGNORECASE)
OUTSIDE = re.compile(r"\.\./shared|/work/[a-z]")
COMMENT_JOIN = re.compile(r"(-?)[ \t]*\n[ \t]*(?://[!/]?|#|\*)?[ \t]*")
PAREN = re.compile(r"[ \t]+\([^()]*(?:\([^()]*\)[^()]*)*\)\Z")
BOLD = re.compile(r"\A\*\*(.+?)\*\*(?!\w)")
NUMBER = re.compile(r"\A\d+(?:\.\d+)*\.?[ \t]+")


def tracked_files():
    out = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True
    ).stdout.decode()
    return [p for p in out.split("\0") if p]


def read_text(path):
    """The file's text, or None for a binary (or non-UTF-8) file."""
    try:
        with open(os.path.join(ROOT, path), "rb") as fh:
            data = fh.read()
    except OSError:
        return None
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


_headings = {}


def headings(path):
    """The headings of a Markdown file (outside code fences), each as written, without its leading
    number and without a closing parenthesis, with the paragraphs' bold run-in titles; and the set
    of leading section numbers."""
    if path in _headings:
        return _headings[path]
    names, numbers = set(), set()
    fenced = False
    text = read_text(path) or ""
    for line in text.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        bold = BOLD.match(line)
        if bold:
            names.add(bold.group(1).strip().rstrip(".:"))
        if not line.startswith("#"):
            continue
        title = line.lstrip("#").strip()
        if not title:
            continue
        m = NUMBER.match(title)
        forms = [title, title[m.end():]] if m else [title]
        if m:
            numbers.add(title.split(".")[0].split()[0])
        for f in forms:
            names.add(f)
            names.add(PAREN.sub("", f))
    _headings[path] = (names, numbers)
    return names, numbers


def resolve(citing, name):
    """The repository path a Markdown reference names, or None."""
    here = os.path.dirname(citing)
    candidates = [os.path.join(here, name), name, os.path.join("docs", name)]
    for c in candidates:
        c = os.path.normpath(c)
        if not c.startswith("..") and os.path.isfile(os.path.join(ROOT, c)):
            return c
    return None


def line_of(text, offset):
    return text.count("\n", 0, offset) + 1


def check_file(path, text, problems):
    for n, line in enumerate(text.splitlines(), 1):
        if TRACKER.search(line):
            problems.append(f"{path}:{n}: cites an issue tracker by number; say the reason instead")
        if OUTSIDE.search(line):
            problems.append(f"{path}:{n}: a path outside the repository")
        for m in BARE.finditer(line):
            if resolve(path, m.group(1) + ".md"):
                problems.append(f"{path}:{n}: '{m.group(0)}': name the file ({m.group(1)}.md)")
    for m in MD.finditer(text):
        name = m.group(1)
        if os.path.basename(name) in FOREIGN:
            continue
        if "/" not in name and not name[0].isupper():
            continue  # a lower-case bare name is an output file or a variable, not a reference
        n = line_of(text, m.start())
        target = resolve(path, name)
        if target is None:
            problems.append(f"{path}:{n}: {name}: no such file in the repository")
            continue
        rest = text[m.end():m.end() + 300]
        h = HEADING_AFTER.match(rest)
        if h:
            quoted = COMMENT_JOIN.sub(lambda j: "-" if j.group(1) else " ", h.group(1)).strip()
            names, _ = headings(target)
            if quoted not in names:
                problems.append(f'{path}:{n}: {name}, "{quoted}": no such heading in {target}')
            continue
        s = SECTION_AFTER.match(rest)
        if s:
            _, numbers = headings(target)
            for num in filter(None, s.groups()):
                if num not in numbers:
                    problems.append(f"{path}:{n}: {name} section {num}: {target} has no heading numbered {num}")


def main():
    problems = []
    for path in tracked_files():
        if os.path.basename(path) == "CHANGELOG.md":
            continue
        text = read_text(path)
        if text is None:
            continue
        check_file(path, text, problems)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} unresolved documentation reference(s)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
