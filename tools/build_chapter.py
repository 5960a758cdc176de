"""Build one chapter alone, with the book's own configuration, and fail on any warning.

Usage: python tools/build_chapter.py [--strict] [--out DIR] book/<chapter>.md [more chapters...]

Makes a throw-away book in ``_build/_chapter/<first chapter>/`` (or ``--out DIR``) whose table of
contents holds only the given chapters, in one numbered part as in the book (so figures and
equations read "Fig. 1.2", "(1.3)"), plus the bibliography page, so a chapter can be checked in
seconds instead of rebuilding the whole book.  Chapters may live outside ``book/`` (a scratch
copy); they are copied in.

Every Sphinx warning fails the build, with one exception: a cross-reference whose target lives in
another page of the real book (a ``{numref}``, ``{ref}``, ``{eq}`` or ``{doc}`` to another
chapter, a ``{py:func}`` to the API pages) cannot resolve in a lone build and is reported as
*allowed*.  A reference to a label that exists nowhere in ``book/``, or to a Python object that
does not exist, still fails.  ``--strict`` allows nothing (plain ``-W``).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from build_book import BLAS_THREADS  # noqa: E402  (the one list, as in the whole-book build)

ROOT = Path(__file__).resolve().parents[1]

# warnings a lone build cannot avoid when the target is in another chapter
_XREF = [
    re.compile(r"'myst' cross-reference target not found: '(?P<label>[^']+)'"),
    re.compile(r"undefined label: '(?P<label>[^']+)'"),
    re.compile(r"equation not found: (?P<label>\S+)"),
    re.compile(r"unknown document: '(?P<doc>[^']+)'"),
    # the API pages are not in a lone build: a {py:func} link is allowed when its target exists
    re.compile(r"py:\w+ reference target not found: (?P<py>slidercrank\.[\w.]+)"),
]
_WARNING = re.compile(r"(WARNING|ERROR|CRITICAL):")
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def book_labels(exclude: set[str]) -> tuple[set[str], set[str]]:
    """Labels and document names defined in the real book's pages, except the ``exclude`` stems."""
    labels: set[str] = set()
    docs: set[str] = set()
    for page in (ROOT / "book").rglob("*.md"):
        if "_build" in page.parts:
            continue
        rel = page.relative_to(ROOT / "book").with_suffix("").as_posix()
        if page.stem in exclude:
            continue
        docs.update({rel, page.stem, f"/book/{rel}", f"book/{rel}"})
        t = page.read_text()
        labels.update(re.findall(r"^\(([^)\s]+)\)=\s*$", t, flags=re.M))                # (label)=
        labels.update(re.findall(r"^:(?:name|label):\s*(\S+)\s*$", t, flags=re.M))        # :name: / :label:
        labels.update(re.findall(r"^\$\$\s*\(([^)\s]+)\)\s*$", t, flags=re.M))             # $$ (label)
        labels.update(re.findall(r"^\s*name:\s*(\S+)\s*$", t, flags=re.M))                # mystnb figure name
    return labels, docs


def _python_object_exists(dotted: str) -> bool:
    """True when ``dotted`` names a module, or an attribute of one, of the installed package."""
    import importlib

    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return False
        return True
    return False


def classify(log: str, chapters: set[str]) -> tuple[list[str], list[str]]:
    """Split the build log's warnings into (allowed cross-chapter references, real problems)."""
    labels, docs = book_labels(chapters)
    allowed, bad = [], []
    for line in _ANSI.sub("", log).splitlines():
        if not _WARNING.search(line):
            continue
        ok = False
        for pat in _XREF:
            m = pat.search(line)
            if m:
                g = m.groupdict()
                if "py" in g:
                    ok = _python_object_exists(g["py"])
                elif "label" in g:
                    ok = g["label"] in labels
                else:
                    ok = g["doc"] in docs
                break
        (allowed if ok else bad).append(line.strip())
    return allowed, bad


def make_book(chapters: list[Path], work: Path) -> None:
    if work.exists():
        shutil.rmtree(work)
    (work / "book").mkdir(parents=True)
    for item in ("_static", "references.bib", "references.md"):
        src = ROOT / "book" / item
        if src.is_dir():
            shutil.copytree(src, work / "book" / item)
        elif src.exists():
            shutil.copy(src, work / "book" / item)
    names = []
    for p in chapters:
        shutil.copy(p, work / "book" / p.name)
        names.append(p.stem)
    shutil.copy(ROOT / "_config.yml", work / "_config.yml")
    # the root page is not numbered in the book either; chapters sit in one numbered part
    toc = ["format: jb-book", f"root: book/{names[0]}", "parts:"]
    if names[1:]:
        toc += ["  - caption: Chapters", "    numbered: true", "    chapters:"]
        toc += [f"      - file: book/{n}" for n in names[1:]]
    if (work / "book" / "references.md").exists():
        toc += ["  - caption: Appendices", "    chapters:", "      - file: book/references"]
    if toc[-1] == "parts:":
        toc[-1] = "chapters: []"
    (work / "_toc.yml").write_text("\n".join(toc) + "\n")


def main(argv: list[str]) -> int:
    strict = "--strict" in argv
    argv = [a for a in argv if a != "--strict"]
    out = None
    if "--out" in argv:
        i = argv.index("--out")
        out = Path(argv[i + 1]).resolve()
        del argv[i:i + 2]
    if not argv:
        print(__doc__)
        return 2
    paths = []
    for ch in argv:
        p = (ROOT / ch).resolve()
        if not p.exists() or p.suffix != ".md":
            print(f"no such chapter (a .md file): {ch}")
            return 2
        paths.append(p)
    # a lone chapter is built as the root page of a book that has a numbered part: put a title
    # page first so that the chapter itself is numbered ("Fig. 1.2"), as in the book
    work = out or ROOT / "_build" / "_chapter" / paths[0].stem
    tmp = work.parent / f"{work.name}.title"
    tmp.mkdir(parents=True, exist_ok=True)
    title = tmp / "chapter_build.md"
    title.write_text("# Chapter build\n\nA throw-away book holding one chapter.\n")
    make_book([title] + paths, work)
    shutil.rmtree(tmp)
    cmd = [str(Path(sys.executable).parent / "jupyter-book"), "build", str(work), "--all", "-n", "--keep-going"]
    if strict:
        cmd.insert(-2, "-W")
    print(" ".join(cmd), flush=True)
    # one BLAS thread per kernel, as in the whole-book build (tools/build_book.py): the same
    # arithmetic, so a chapter built alone shows the numbers of the book
    env = dict(os.environ)
    for var in BLAS_THREADS:
        env.setdefault(var, "1")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    lines = []
    for line in proc.stdout:
        sys.stdout.write(line)
        lines.append(line)
    rc = proc.wait()
    log = "".join(lines)
    (work / "build.log").write_text(_ANSI.sub("", log))
    allowed, bad = classify(log, {p.stem for p in paths})
    for w in allowed:
        print(f"allowed (target in another chapter): {w}")
    for w in bad:
        print(f"PROBLEM: {w}")
    ok = rc == 0 and not bad
    print(f"chapter build {'OK' if ok else 'FAILED'}: {work / '_build' / 'html'}"
          f" ({len(allowed)} cross-chapter references allowed, {len(bad)} problems)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
