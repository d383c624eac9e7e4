#!/usr/bin/python3
"""Fails on a reference in the docs or the sources that leads nowhere: a relative link in
README.md or docs/ (any depth) whose file does not exist, a named section of a page
(`docs/MODEL.md, "the initial wall"`, in docs, code comments, configs or descriptions) whose
text that page no longer holds, or a number VALIDATION.md quotes in a table's "result" column
that the page its row names ("where") does not hold. The pages move and split as the docs grow,
and their numbers are measured again; a reference left behind should not pass.

usage: /usr/bin/python3 tools/check_doc_links.py
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
LINK = re.compile(r"\]\(([^)\s]+)\)")
# PAGE.md, "Section" / PAGE.md ("Section") / PAGE.md "Section", quotes possibly JSON-escaped.
SECTION = re.compile(r"\b([A-Z][A-Z0-9_]*\.md)\)?,?\s*\(?\\?[\"“]([A-Za-z0-9][^\"”\\]{2,99})\\?[\"”]")
SOURCES = (".md", ".cpp", ".hpp", ".py", ".sh", ".json", ".txt")


def normal(text: str) -> str:
    return " ".join(re.sub(r"[*`_]", "", text).lower().split())


def broken_links(page: pathlib.Path):
    for n, line in enumerate(page.read_text().splitlines(), 1):
        for target in LINK.findall(line):
            if re.match(r"[a-z]+:", target) or target.startswith("#"):
                continue
            if not (page.parent / target.split("#", 1)[0]).exists():
                yield f"{page.relative_to(ROOT)}:{n}: {target}"


def broken_sections(pages: dict):
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    for f in files:
        if (not f.endswith(SOURCES) or f.startswith(("docs/reference/", "tests/data/")) or f == "tools/check_doc_links.py"
                or not (ROOT / f).exists()):
            continue
        text = (ROOT / f).read_text(errors="replace")
        # A comment's lines joined, so that a section name broken across them reads whole.
        joined = re.sub(r"\s*\n\s*(?://+|#+|\*)?\s*", " ", text)
        for page, section in SECTION.findall(joined):
            if page not in pages:
                yield f"{f}: {page} (no such page) \"{section}\""
            elif normal(section).rstrip(".:;,") not in pages[page]:
                yield f"{f}: {page} has no \"{section}\""


def unsourced_numbers(pages: dict):
    """Numbers in VALIDATION.md's "result" cells that the row's page (its first docs/X.md) lacks
    anywhere: a measured value that changed is caught, a small count that happens to occur
    elsewhere on the page is not."""
    raw = {name: (ROOT / "docs" / name).read_text() for name in pages if (ROOT / "docs" / name).exists()}
    header = None
    for n, line in enumerate((ROOT / "docs" / "VALIDATION.md").read_text().splitlines(), 1):
        if not line.startswith("|"):  # between tables
            header = None
            continue
        if set(line) <= set("|- "):  # a header's rule
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if header is None:
            header = cells
            continue
        result = next((h for h in header if h.startswith("result")), None)
        if result is None or "where" not in header:
            continue
        row = dict(zip(header, cells))
        page = re.search(r"docs/([A-Z_]+\.md)", row.get("where", ""))
        if not page or page.group(1) not in raw:
            continue
        for number in re.findall(r"(?<![\w.])\d+(?:\.\d+)?(?:e[-+]?\d+)?", row.get(result, "")):
            if not re.search(r"(?<![\d.])" + re.escape(number) + r"(?![\d])", raw[page.group(1)]):
                yield f"docs/VALIDATION.md:{n}: {number} is not in docs/{page.group(1)}"


def main():
    docs = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]
    pages = {p.name: normal(p.read_text()) for p in docs if p.stem.upper() == p.stem}
    bad = [b for p in docs for b in broken_links(p)] + list(broken_sections(pages)) + list(unsourced_numbers(pages))
    for b in bad:
        print(b)
    print(f"{len(docs)} pages, {len(bad)} broken links, section references or quoted numbers")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
