#!/usr/bin/python3
"""Fails on a relative link in README.md or docs/ (any depth) whose target file does not exist:
the pages move as the docs grow, and a link left behind should not pass.

usage: /usr/bin/python3 tools/check_doc_links.py
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
LINK = re.compile(r"\]\(([^)\s]+)\)")


def broken(page: pathlib.Path):
    for n, line in enumerate(page.read_text().splitlines(), 1):
        for target in LINK.findall(line):
            if re.match(r"[a-z]+:", target) or target.startswith("#"):
                continue
            path = target.split("#", 1)[0]
            if not (page.parent / path).exists():
                yield f"{page.relative_to(ROOT)}:{n}: {target}"


def main():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
    bad = [b for p in pages for b in broken(p)]
    for b in bad:
        print(b)
    print(f"{len(pages)} pages, {len(bad)} broken links")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
