"""The README stays short and points into the documentation site: its quickstart is the two
commands, and every page or anchor it links to exists."""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
# [text](target) with a relative target (not http:, not an anchor on the README itself)
LINK = re.compile(r"\]\((?!https?:|#)([^)\s]+)\)")


def slug(heading: str) -> str:
    """A heading's anchor as the site and GitHub make it (Python-Markdown's ``toc`` slugify)."""
    text = unicodedata.normalize("NFKD", heading).encode("ascii", "ignore").decode()
    text = re.sub(r"[^\w\s-]", "", text).strip().lower()
    return re.sub(r"[-\s]+", "-", text)


def anchors(page: Path) -> set[str]:
    text = re.sub(r"```.*?```", "", page.read_text(encoding="utf-8"), flags=re.S)
    return {slug(m) for m in re.findall(r"^#+ (.+)$", text, flags=re.M)}


def test_the_readme_is_short_and_keeps_the_two_quickstart_commands() -> None:
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    assert "bash scripts/serve.sh     # the app on http://127.0.0.1:8000" in text
    assert "bash scripts/test.sh      # every test:" in text


def test_every_page_and_anchor_the_readme_links_to_exists() -> None:
    links = LINK.findall(README.read_text(encoding="utf-8"))
    assert len(links) > 20
    for link in links:
        path, _, anchor = link.partition("#")
        target = ROOT / path
        assert target.is_file(), link
        if anchor:
            assert anchor in anchors(target), link


def test_the_readme_links_every_guide_of_the_site() -> None:
    linked = {
        (ROOT / link.partition("#")[0]).resolve() for link in LINK.findall(README.read_text())
    }
    for folder in ("modes", "tasks", "reference"):
        for page in (ROOT / "docs" / folder).glob("*.md"):
            assert page.resolve() in linked, page
