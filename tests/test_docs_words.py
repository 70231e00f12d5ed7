"""README.md and docs/ speak to a reader who has not followed the project's tracker.

They do not name the tracker's issues or its work sessions ("issue #14", "this round", "the
review", "the acceptance rule"), nor the machinery the project was built with ("the snapshot that
`fetch` brings here", "none was lent to this task"), and they do not claim more about the default
build's kernel than scripts/check_default_code.py compares ("the same machine code", "instruction
for instruction": it compares normalised instruction streams of the light tree functions the
unpatched kernel has out of line, the two entry points excepted; docs/default-path.md says so).
Every page under docs/ is listed in docs/README.md.
"""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))

# (pattern, why it is not for the reader)
BANNED = [
    (r"\bissues?\s*#?\s*\d+", "a tracker issue's number"),
    (r"\bthe issue\b|\bthe issue's\b", "the tracker's issue"),
    (r"\bthis round\b|\bearlier rounds?\b|\blast round\b", "a work session"),
    (r"\bthe review\b|\bthe second review\b", "the project's review"),
    (r"\bthe acceptance\b|\bacceptance rule\b", "the tracker's acceptance criteria"),
    (r"\bthe snapshot that\b|`fetch`", "the tooling that fetched sources"),
    (r"\bwas lent\b|\blent to this task\b", "the tooling that lends machines"),
    (r"\bthe same machine code\b", "more than check_default_code.py compares"),
    (r"\binstruction for instruction\b", "more than check_default_code.py compares"),
]


def _hits(text: str):
    # Words split over a line break still count.
    flat = re.sub(r"\s+", " ", text)
    for pattern, why in BANNED:
        for m in re.finditer(pattern, flat, flags=re.IGNORECASE):
            start = max(0, m.start() - 40)
            yield f"{why}: ...{flat[start:m.end() + 40]}..."


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_page_has_no_tracker_words(page):
    hits = list(_hits(page.read_text(encoding="utf-8")))
    assert not hits, f"{page.relative_to(ROOT)}:\n" + "\n".join(hits)


def test_the_check_finds_the_words():
    """Negative control: each banned phrase, as the pages used to say it, is found."""
    samples = [
        "what issue #14 found", "the issue's bound", "Before this round the build",
        "What else the review found", "The acceptance rule: efficiency",
        "the newest commit in the snapshot that `fetch` brings here",
        "It needs a GPU, and none was lent to this task.", "runs the same machine code",
        "the default traversal, instruction for\ninstruction",
    ]
    for sample in samples:
        assert list(_hits(sample)), sample
    assert not list(_hits("the light's inscribed ellipse, its review of the code"))


def test_docs_index_lists_every_page():
    index = (ROOT / "docs" / "README.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"\]\(([a-z0-9_-]+\.md)\)", index))
    pages = {p.name for p in (ROOT / "docs").glob("*.md")} - {"README.md"}
    assert pages - listed == set(), f"not in docs/README.md: {sorted(pages - listed)}"
    assert listed - pages == set(), f"docs/README.md links missing pages: {sorted(listed - pages)}"


def _anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces to '-'."""
    heads = re.findall(r"^#+ (.*)$", page.read_text(encoding="utf-8"), flags=re.MULTILINE)
    return {re.sub(r"[^\w\- ]", "", h.strip().lower()).replace(" ", "-") for h in heads}


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_links_between_pages_resolve(page):
    """Pages were split and removed: every relative link names a file that exists, and an
    anchor in a Markdown page names one of its headings."""
    broken = []
    for target in re.findall(r"\]\(([^)\s]+)\)", page.read_text(encoding="utf-8")):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        linked = (page.parent / path) if path else page
        if not linked.exists():
            broken.append(f"{target}: no such file")
        elif anchor and linked.suffix == ".md" and anchor not in _anchors(linked):
            broken.append(f"{target}: no such heading")
    assert not broken, f"{page.relative_to(ROOT)}: " + "; ".join(broken)


def test_the_link_check_finds_a_broken_link(tmp_path):
    """Negative control: a heading the page lacks is not among its anchors."""
    page = tmp_path / "p.md"
    page.write_text("# Cost at the defaults\n## Same pixels (2026-12-22)\n")
    assert _anchors(page) == {"cost-at-the-defaults", "same-pixels-2026-12-22"}
    assert "what-else-the-review-found" not in _anchors(page)
