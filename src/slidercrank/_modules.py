"""Import every module of the package: for processes that fork workers which will need them
(the book build's kernel zygote, Sphinx before it forks its readers), so that the imports are
paid once."""
from __future__ import annotations

import importlib
import pkgutil

__all__: list[str] = []


def import_all(skip=()) -> None:
    """Import every ``slidercrank`` module except those named in ``skip``."""
    import slidercrank

    for mod in pkgutil.walk_packages(slidercrank.__path__, "slidercrank."):
        if mod.name not in skip:
            importlib.import_module(mod.name)
