"""Package exports loaded on first use (PEP 562), so ``import analysis`` or ``import
studies`` stays fast and pulls in pandas, statsmodels or PsychoPy only when a name that
needs them is used."""
from __future__ import annotations

from importlib import import_module


def lazy_exports(package: str, exports: dict):
    """``__getattr__`` and ``__dir__`` for a package whose names live in submodules:
    ``exports`` maps each exported name to the module (relative to ``package``) holding it."""

    def __getattr__(name):
        if name not in exports:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(import_module(exports[name], package), name)

    def __dir__():
        return sorted(exports)

    return __getattr__, __dir__
