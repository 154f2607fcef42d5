#!/usr/bin/env python3
"""The documentation test: README.md stays a newcomer's page (at most 300 lines, the two set-up commands
first), and every relative link in README.md and docs/*.md reaches a file of the repository and, with
an anchor into a Markdown page, one of its headings (GitHub's anchors: lower case, punctuation dropped,
spaces to hyphens), so that the pages work on a plain GitHub view.

    python3 tests/check_docs.py [REPO_ROOT]
"""
import pathlib
import re
import sys

MAX_README_LINES = 300
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^```")


def anchors(md_path):
    """GitHub's heading anchors of a Markdown page (outside code fences)."""
    out, in_code = set(), False
    for line in md_path.read_text().splitlines():
        if FENCE.match(line):
            in_code = not in_code
            continue
        m = re.match(r"^(#{1,6})\s+(.*)$", line)
        if m and not in_code:
            text = m.group(2).strip().lower()
            text = re.sub(r"[^\w\- ]", "", text)
            out.add(text.replace(" ", "-"))
    return out


def links(md_path):
    in_code = False
    for number, line in enumerate(md_path.read_text().splitlines(), 1):
        if FENCE.match(line):
            in_code = not in_code
            continue
        if in_code:
            continue
        for m in LINK.finditer(line):
            yield number, m.group(1)


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = []
    readme = root / "README.md"
    lines = readme.read_text().splitlines()
    if len(lines) > MAX_README_LINES:
        problems.append(f"README.md: {len(lines)} lines, at most {MAX_README_LINES}: move reference text to docs/")
    commands = [l for l in lines[:12] if l.startswith("bash scripts/install-deps.sh")]
    if len(commands) != 2 or "ctest" not in commands[1]:
        problems.append("README.md: the two set-up commands (run, then ctest) must come first")
    pages = [readme] + sorted((root / "docs").glob("*.md"))
    if len(pages) < 2:
        problems.append("docs/ holds no pages")
    checked = 0
    for page in pages:
        for number, target in links(page):
            if re.match(r"^[a-z]+:", target):
                continue  # an address outside the repository
            path_part, _, anchor = target.partition("#")
            dest = (page.parent / path_part).resolve() if path_part else page
            checked += 1
            where = f"{page.relative_to(root)}:{number}"
            if not dest.exists():
                problems.append(f"{where}: link to {target}: no such file")
            elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                problems.append(f"{where}: link to {target}: {dest.name} has no heading with that anchor")
    for p in problems:
        print(p)
    print(f"check_docs: {len(pages)} pages, {checked} links, {len(problems)} problems")
    return 1 if problems or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
