"""Make swarmsim 1.2.0 importable on Python 3.11, where SwarmAtlas runs.

swarmsim 1.2.0 says it needs Python >= 3.11, but it uses four things of Python 3.12:
``typing.override`` (15 modules), ``dataclasses._ATOMIC_TYPES`` (``util/asdict.py``),
``itertools.batched`` (``util/geometry/svg_extraction.py``) and one PEP 695 ``type X = ...``
alias, under ``if TYPE_CHECKING:`` in ``world/RectangularWorld.py`` (a syntax error before 3.12,
although that line never runs). :func:`install` supplies the first three as 3.12 defines them
and compiles swarmsim's modules with the alias statement read as a plain assignment. Nothing of
swarmsim's behaviour changes; on Python 3.12 and later :func:`install` does nothing.

Only :mod:`swarmatlas.swarmsim_export.run` (the test and the benchmark) calls it; the exporter
itself never imports swarmsim.
"""

from __future__ import annotations

import contextlib
import dataclasses
import importlib.abc
import importlib.machinery
import itertools
import re
import sys
import types
import typing
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Any

#: ``type Name = ...`` at the start of a line (swarmsim's one PEP 695 alias).
_ALIAS = re.compile(rb"^([ \t]*)type[ \t]+(\w+)[ \t]*=", re.MULTILINE)
_PACKAGE = "swarmsim"


def _override(func: Callable[..., Any]) -> Callable[..., Any]:
    """Python 3.12's ``typing.override``: marks the function and returns it unchanged."""
    with contextlib.suppress(AttributeError, TypeError):
        func.__override__ = True  # type: ignore[attr-defined]
    return func


def _batched(iterable: Iterable[Any], n: int) -> Iterator[tuple[Any, ...]]:
    """Python 3.12's ``itertools.batched``: tuples of ``n`` items, the last one shorter."""
    it = iter(iterable)
    while chunk := tuple(itertools.islice(it, n)):
        yield chunk


#: Python 3.12's ``dataclasses._ATOMIC_TYPES`` (values ``asdict`` returns as they are).
_ATOMIC_TYPES = frozenset(
    {
        types.NoneType,
        bool,
        int,
        float,
        str,
        complex,
        bytes,
        types.EllipsisType,
        types.NotImplementedType,
        types.CodeType,
        types.BuiltinFunctionType,
        types.FunctionType,
        type,
        range,
        property,
    }
)


class _AliasLoader(importlib.machinery.SourceFileLoader):
    """Compiles a swarmsim module with ``type X = ...`` read as ``X = ...``."""

    def source_to_code(self, data, path, *, _optimize=-1):  # type: ignore[override]
        return super().source_to_code(_ALIAS.sub(rb"\1\2 =", bytes(data)), path)


class _SwarmsimFinder(importlib.abc.MetaPathFinder):
    """Finds swarmsim's modules as usual and gives their sources to :class:`_AliasLoader`."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: types.ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname != _PACKAGE and not fullname.startswith(_PACKAGE + "."):
            return None
        spec = importlib.machinery.PathFinder.find_spec(fullname, path)
        if spec is not None and isinstance(spec.loader, importlib.machinery.SourceFileLoader):
            spec.loader = _AliasLoader(spec.loader.name, spec.loader.path)
        return spec


def install() -> None:
    """Supply what swarmsim 1.2.0 takes from Python 3.12 (idempotent; nothing on 3.12+)."""
    if sys.version_info >= (3, 12):
        return
    if not hasattr(typing, "override"):
        typing.override = _override  # type: ignore[attr-defined]
    if not hasattr(dataclasses, "_ATOMIC_TYPES"):
        dataclasses._ATOMIC_TYPES = _ATOMIC_TYPES  # type: ignore[attr-defined]
    if not hasattr(itertools, "batched"):
        itertools.batched = _batched  # type: ignore[attr-defined]
    if not any(isinstance(f, _SwarmsimFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _SwarmsimFinder())
