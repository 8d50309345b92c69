"""Typed, validated descriptions read from YAML.

Descriptions (area files, task files, hand files, parameter sets, experiment configs) are
pydantic models: plain, immutable data with typed fields. :func:`load_yaml_model` reads a file
into one and turns any problem into a :class:`~cortexmodel.errors.ValidationError` that names
the file, the object and the field (with the allowed values where the field takes a fixed set).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, TypeVar

import pydantic
import yaml

from cortexmodel.errors import ValidationError

M = TypeVar("M", bound=pydantic.BaseModel)


class Description(pydantic.BaseModel):
    """Base of every description: immutable, and unknown keys are errors (typos are caught)."""

    model_config = pydantic.ConfigDict(frozen=True, extra="forbid", strict=False)


def read_yaml(path: str | os.PathLike) -> Any:
    """Parse a YAML file, raising :class:`ValidationError` (naming the file) on syntax errors."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ValidationError("file not found", file=str(path)) from None
    except (OSError, UnicodeDecodeError) as err:
        raise ValidationError(f"cannot read file ({err})", file=str(path)) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        raise ValidationError(f"not valid YAML{where}: {problem}", file=str(path)) from None


def _field_path(loc: tuple[Any, ...]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def from_pydantic_error(
    err: pydantic.ValidationError, *, file: str | None = None, obj: str | None = None
) -> ValidationError:
    """Convert the first problem of a pydantic error into our :class:`ValidationError`."""
    first = err.errors(include_url=False)[0]
    loc = tuple(p for p in first["loc"] if not (isinstance(p, str) and p.startswith("function-")))
    field = _field_path(loc) or None
    message = first["msg"]
    allowed = None
    ctx = first.get("ctx") or {}
    if first["type"] == "literal_error" and "expected" in ctx:
        allowed = [
            a.strip().strip("'\"") for a in str(ctx["expected"]).replace(" or ", ",").split(",")
        ]
        allowed = [a for a in allowed if a]
        message = f"got {first.get('input')!r}"
    elif first["type"] == "enum" and "expected" in ctx:
        allowed = [
            a.strip().strip("'\"") for a in str(ctx["expected"]).replace(" or ", ",").split(",")
        ]
        allowed = [a for a in allowed if a]
        message = f"got {first.get('input')!r}"
    elif first["type"] == "missing":
        message = "required field is missing"
    elif first["type"] == "extra_forbidden":
        message = "unknown field"
    n_more = len(err.errors()) - 1
    if n_more:
        message += f" (and {n_more} more problem{'s' if n_more > 1 else ''})"
    return ValidationError(message, file=file, obj=obj, field=field, allowed=allowed)


def validate_model(
    model: type[M], data: Any, *, file: str | os.PathLike | None = None, obj: str | None = None
) -> M:
    """Validate plain data against ``model``; errors name ``file``, ``obj`` and the field."""
    file_s = None if file is None else str(file)
    if not isinstance(data, dict):
        raise ValidationError(
            f"expected a mapping at the top level, got {type(data).__name__}", file=file_s, obj=obj
        )
    try:
        return model.model_validate(data)
    except pydantic.ValidationError as err:
        raise from_pydantic_error(err, file=file_s, obj=obj) from None


def load_yaml_model(model: type[M], path: str | os.PathLike, *, obj: str | None = None) -> M:
    """Read ``path`` (YAML) and validate it as ``model``."""
    return validate_model(model, read_yaml(path), file=path, obj=obj)
