"""Test-suite plumbing.

Bad-input coverage: every ``pytest.raises(ValueError, match=...)`` block records which public
``slidercrank`` function raised (the outermost package frame of the traceback).  With
``--bad-input-report=FILE`` the counts are written to FILE at the end of the session, for
``tools/bad_input_coverage.py`` to check that every public function has at least three
bad-input cases with their message checked.
"""
from __future__ import annotations

import json
from collections import Counter

import pytest

_COUNTS: Counter = Counter()
_orig_raises = pytest.raises


class _Recording:
    def __init__(self, ctx, recording):
        self._ctx = ctx
        self._recording = recording

    def __enter__(self):
        return self._ctx.__enter__()

    def __exit__(self, exc_type, exc, tb):
        if self._recording and exc_type is not None and issubclass(exc_type, ValueError):
            frame = tb
            while frame is not None:
                g = frame.tb_frame.f_globals.get("__name__", "")
                # dataclass-generated __init__ runs in the module's globals: skip to __post_init__
                if g.startswith("slidercrank") and "__create_fn__" not in frame.tb_frame.f_code.co_qualname:
                    _COUNTS[f"{g}.{frame.tb_frame.f_code.co_qualname}"] += 1
                    break
                frame = frame.tb_next
        return self._ctx.__exit__(exc_type, exc, tb)


def _raises(expected, *args, **kwargs):
    ctx = _orig_raises(expected, *args, **kwargs)
    if args:  # the call form pytest.raises(E, func, *args) is not a context manager
        return ctx
    recording = expected is ValueError and "match" in kwargs
    return _Recording(ctx, recording)


pytest.raises = _raises


def pytest_addoption(parser):
    parser.addoption("--bad-input-report", default=None,
                     help="write the bad-input counts per public function to this JSON file")


def pytest_sessionfinish(session, exitstatus):
    path = session.config.getoption("--bad-input-report")
    if path:
        with open(path, "w") as fh:
            json.dump(dict(sorted(_COUNTS.items())), fh, indent=1)
