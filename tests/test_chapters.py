"""Static checks of the chapters: what every reader and rerunner is promised."""
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
TOC = yaml.safe_load((ROOT / "_toc.yml").read_text())
FILES = [TOC["root"]] + [c["file"] for p in TOC["parts"] for c in p["chapters"]]
NON_CHAPTERS = {"book/intro", "book/nomenclature", "book/api", "book/references"}
CHAPTERS = [f for f in FILES if f not in NON_CHAPTERS]


def text(f):
    return (ROOT / (f + ".md")).read_text()


def test_every_book_file_is_in_the_toc():
    on_disk = {f"book/{p.stem}" for p in (ROOT / "book").glob("*.md")}
    assert on_disk == set(FILES), f"not in _toc.yml: {on_disk - set(FILES)}; missing: {set(FILES) - on_disk}"


@pytest.mark.parametrize("f", CHAPTERS)
def test_chapter_opens_with_a_rerun_box(f):
    head = text(f)[:3000]
    assert "Rerun this chapter" in head, f


@pytest.mark.parametrize("f", CHAPTERS)
def test_chapter_ends_with_a_reproduction_section(f):
    assert re.search(r"^## Reproduction", text(f), flags=re.M), f


@pytest.mark.parametrize("f", CHAPTERS)
def test_every_figure_links_its_data(f):
    """The CSV link sits in the caption or in the paragraph right after the figure."""
    t = text(f)
    for m in re.finditer(r"```\{glue:figure\}(.*?)```", t, flags=re.S):
        beside = t[m.start():m.end() + 800]
        assert re.search(r"\{download\}`[^`]*\.csv", beside), f"{f}: figure without a CSV link:\n{m.group(1)[:200]}"


@pytest.mark.parametrize("f", FILES)
def test_one_title_and_no_matplotlib_use(f):
    t = text(f)
    body = re.sub(r"```.*?```", "", t, flags=re.S)
    assert len(re.findall(r"^# ", body, flags=re.M)) == 1, f
    assert "matplotlib.use(" not in t, f


@pytest.mark.parametrize("f", CHAPTERS)
def test_notebook_header(f):
    assert text(f).startswith("---\njupytext:"), f


def test_api_page_documents_every_module():
    import pkgutil

    import slidercrank
    api = text("book/api")
    mods = [m.name for m in pkgutil.iter_modules(slidercrank.__path__) if not m.name.startswith("_")
            and m.name not in ("checks",)]
    missing = [m for m in mods if f"automodule:: slidercrank.{m}\n" not in api]
    assert not missing, f"book/api.md lacks {missing}"
