"""Reading user files: YAML with ``--set dotted.key=value`` overrides and one-line errors."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from .errors import InputError

Model = TypeVar("Model", bound=BaseModel)


def load_yaml(path: str | Path, overrides: Iterable[str] = ()) -> dict[str, Any]:
    """Load a YAML mapping from ``path`` (``-`` for standard input) and apply ``--set`` overrides."""
    path = Path(path)
    if str(path) != "-" and not path.is_file():
        raise InputError("file not found", source=str(path))
    try:
        data = yaml.safe_load(sys.stdin.read() if str(path) == "-" else path.read_text())
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(error, "problem", None) or str(error).splitlines()[0]
        raise InputError(f"malformed YAML{where}: {problem}", source=str(path)) from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping at the top level, got {type(data).__name__}", source=str(path))
    apply_overrides(data, overrides, source=str(path))
    return data


def apply_overrides(data: dict[str, Any], overrides: Iterable[str], source: str = "--set") -> dict[str, Any]:
    """Set ``dotted.key=value`` pairs in ``data``; values are parsed as YAML scalars."""
    for override in overrides:
        key, sep, raw = override.partition("=")
        if not sep or not key:
            raise InputError(f"--set expects dotted.key=value, got {override!r}", source="--set")
        try:
            value = yaml.safe_load(raw)
        except yaml.YAMLError:
            value = raw
        node = data
        parts = key.split(".")
        for depth, part in enumerate(parts[:-1]):
            child = node.get(part)
            if child is None:
                child = node[part] = {}
            if not isinstance(child, dict):
                raise InputError(f"cannot set '{key}': '{'.'.join(parts[:depth + 1])}' is not a mapping",
                                 source=source, key=key, value=raw)
            node = child
        node[parts[-1]] = value
    return data


def validation_message(error: ValidationError, source: str | None = None, prefix: str = "") -> InputError:
    """Turn the first pydantic error into a one-line :class:`InputError` naming file, key and value."""
    errors = error.errors()
    # A misspelt key usually explains the other errors (a "missing" twin), so report it first.
    first = next((e for e in errors if e.get("type") == "extra_forbidden"), errors[0])
    location = ".".join(str(part) for part in first.get("loc", ()))
    key = ".".join(p for p in (prefix, location) if p)
    value = first.get("input")
    kind = first.get("type", "")
    if kind == "extra_forbidden":
        message = "unknown key"
    elif kind == "missing":
        message = "required key is missing"
    else:
        message = first.get("msg", "invalid value")
    shown = repr(value) if not isinstance(value, dict) else "{...}"
    detail = f"{message} (value {shown})" if kind not in ("missing",) else message
    return InputError(detail, source=source, key=key or None, value=value)


def parse_model(model: type[Model], data: Any, source: str | None = None, prefix: str = "") -> Model:
    """Validate ``data`` as ``model``, raising a one-line :class:`InputError` on failure."""
    try:
        return model.model_validate(data)
    except ValidationError as error:
        raise validation_message(error, source, prefix) from None
