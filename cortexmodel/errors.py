"""Exceptions shared by the whole package.

Every error a user can cause by bad input is a :class:`CortexmodelError`; the CLI turns it into
a one-line message and exit code 2, with no traceback.
"""

from __future__ import annotations

from collections.abc import Iterable


class CortexmodelError(Exception):
    """Base class of every error caused by user input (files, configs, parameters)."""


class ValidationError(CortexmodelError, ValueError):
    """A description (area file, config, hand file, parameter set) is invalid.

    Parameters
    ----------
    message
        What is wrong, in words.
    file
        The file the description came from, if any.
    obj
        The object inside the file (an area id, a task name, a parameter set).
    field
        The field (attribute) at fault, as a dotted path, e.g. ``connections[2].target``.
    allowed
        The allowed values, if the field takes one of a fixed set.
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        obj: str | None = None,
        field: str | None = None,
        allowed: Iterable[object] | None = None,
    ) -> None:
        self.message = message
        self.file = None if file is None else str(file)
        self.obj = obj
        self.field = field
        self.allowed = None if allowed is None else [str(a) for a in allowed]
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = []
        if self.file:
            where.append(self.file)
        if self.obj:
            where.append(self.obj)
        if self.field:
            where.append(self.field)
        text = ": ".join([" > ".join(where), self.message] if where else [self.message])
        if self.allowed:
            text += f" (allowed: {', '.join(self.allowed)})"
        return text


class DivergenceError(CortexmodelError, FloatingPointError):
    """A simulation diverged (NaN, inf or unbounded growth) for a named parameter set."""


class ConvergenceWarning(UserWarning):
    """A simulation stopped at its time limit without converging."""
