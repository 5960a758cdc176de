"""Share one computation between the pages of one build: a result cache keyed by the package's code.

Several pages show the same table (the scorecard is needed by the introduction, its appendix page
and the synthesis); each page runs in its own kernel, so each would compute it again. :func:`cached`
stores the result of a call in ``_build/.cache/`` under a key made of the function's name, its
arguments and a hash of every file of the installed ``slidercrank`` package: any change to the code
or its data gives a new key, and a clean build (``rm -rf _build``, as ``make book`` does) computes
everything once from scratch.  Nothing is cached across code versions, so a cached result is
always the one the current code computes.
"""
from __future__ import annotations

import fcntl
import hashlib
import os
import pickle
import re
import tempfile
from pathlib import Path

__all__ = ["cached", "code_hash", "CACHE_DIR"]

_PACKAGE = Path(__file__).resolve().parents[1]          # src/slidercrank
#: Where results are kept: ``_build/.cache`` of the work tree the package is installed from.
CACHE_DIR = _PACKAGE.parents[1] / "_build" / ".cache"
_KEY = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def code_hash() -> str:
    """SHA-256 over the path and content of every file of the ``slidercrank`` package."""
    h = hashlib.sha256()
    for path in sorted(_PACKAGE.rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            h.update(path.relative_to(_PACKAGE).as_posix().encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def cached(fn, *args, name: str | None = None, folder: str | Path | None = None, **kwargs):
    """Return ``fn(*args, **kwargs)``, computed once per version of the package's code.

    Parameters
    ----------
    fn : callable
        A function of the package (its result must be picklable: DataFrames, arrays, dataclasses).
    *args, **kwargs
        Its arguments; their ``repr`` is part of the key, so they must have a stable one
        (numbers, strings, lists, tuples of those).
    name : str, optional
        The key's readable part (default ``module.qualname`` of ``fn``).
    folder : str or Path, optional
        Cache folder (default :data:`CACHE_DIR`).
    """
    if not callable(fn):
        raise ValueError(f"fn must be callable, got {type(fn).__name__}")
    label = name if name is not None else f"{getattr(fn, '__module__', 'fn')}.{getattr(fn, '__qualname__', 'call')}"
    if not isinstance(label, str) or not _KEY.match(label):
        raise ValueError(f"name must be a plain key of letters, digits, '_', '.', '-', got {label!r}")
    for v in list(args) + list(kwargs.values()):
        if "object at 0x" in repr(v):
            raise ValueError(f"arguments must have a stable repr (numbers, strings, lists), got {v!r}")
    if folder is not None and not isinstance(folder, (str, Path)):
        raise ValueError(f"folder must be a path (str or Path), got {folder!r}")
    folder = Path(folder) if folder is not None else CACHE_DIR
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"folder must be a directory, got the file {folder}")
    key = hashlib.sha256(f"{code_hash()}|{label}|{args!r}|{sorted(kwargs.items())!r}".encode()).hexdigest()[:32]
    path = folder / f"{label}-{key}.pkl"
    if path.exists():
        return _load(path)
    # pages executed in parallel (tools/build_book.py): the first to ask computes, the others wait
    # for it on a lock file instead of computing the same result again
    try:
        folder.mkdir(parents=True, exist_ok=True)
        lock = open(folder / f"{label}-{key}.lock", "w")
    except OSError:
        return fn(*args, **kwargs)                         # a read-only tree: just do not cache
    with lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if path.exists():
            return _load(path)
        result = fn(*args, **kwargs)
        try:
            fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
            with os.fdopen(fd, "wb") as fh:
                pickle.dump(result, fh, protocol=pickle.HIGHEST_PROTOCOL)
            os.replace(tmp, path)                          # atomic: a reader never sees half a file
        except OSError:
            pass
        return result


def _load(path: Path):
    with open(path, "rb") as fh:
        return pickle.load(fh)
