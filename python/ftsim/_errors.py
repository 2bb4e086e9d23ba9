"""Errors in Python's terms: the engine's messages name the CLI's options (`--speed-kn must be
>= 0`); the package's functions take keywords (`speed_kn`), so their messages say those. An output
folder's temporary name (`.out.part-123-0`, record/output_folder.cpp) is replaced by the folder the
user named."""
from __future__ import annotations

import functools
import re
from typing import Any, Callable, TypeVar

from . import _native

F = TypeVar("F", bound=Callable[..., Any])

_FLAG = re.compile(r"(?<![\w-])--([A-Za-z][A-Za-z0-9]*(?:-[A-Za-z0-9]+)*)")
_PART = re.compile(r"(^|[/\s'\"])\.([^/\s'\"]+)\.part-\d+-\d+")


def python_terms(message: str) -> str:
    """The message with each CLI option as the keyword argument ("--speed-kn" -> "speed_kn")
    and each temporary output folder as the folder it becomes."""
    message = _FLAG.sub(lambda m: m.group(1).replace("-", "_"), message)
    return _PART.sub(r"\1\2", message)


def in_python_terms(f: F) -> F:
    """Decorator: InputError / OutputError raised inside `f` carry python_terms(message)."""

    @functools.wraps(f)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return f(*args, **kwargs)
        except (_native.InputError, _native.OutputError) as e:
            text = python_terms(str(e))
            if text == str(e):
                raise
            raise type(e)(text) from None

    return wrapper  # type: ignore[return-value]
