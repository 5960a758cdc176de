"""Scorecard rows, one submodule per chapter topic, each with ``rows() -> list[Row]``.

Discovered by :func:`slidercrank.scorecard.build`; keep each ``rows()`` fast (a few seconds):
it runs in the introduction of every book build.
"""
