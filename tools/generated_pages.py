"""The docs/reference/ pages a generator makes (tools/reference_docs.py, tools/validation_index.py):
written, or with --check compared with the checked-in ones, so that a test fails when they drift."""
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGES = ROOT / "docs" / "reference"


def publish(pages: dict, check: bool, source: str, tool: str) -> int:
    """Writes `pages` (path: text), or with `check` lists those that differ from what `source`
    makes ("the program says", "tests/ say") and fails if any does."""
    if check:
        stale = [p for p, text in pages.items() if not p.exists() or p.read_text() != text]
        for p in stale:
            print(f"{p.relative_to(ROOT)} is not what {source}: run /usr/bin/python3 tools/{tool}", file=sys.stderr)
        return 1 if stale else 0
    PAGES.mkdir(parents=True, exist_ok=True)
    for p, text in pages.items():
        p.write_text(text)
        print(p.relative_to(ROOT))
    return 0
