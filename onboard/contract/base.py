"""The common base of every contract model (:mod:`onboard.contract`)."""

from __future__ import annotations

import copy
from typing import Annotated, Any, TypeVar

from pydantic import BaseModel, ConfigDict, Field, SerializerFunctionWrapHandler, ValidationError, model_serializer

__all__ = ["Vec2or3", "Vec3", "Vec4", "WireModel", "validate_lenient"]

#: a point or vector, metres (or m/s); the frame is named by the field's docstring
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
#: a plane ``[A, B, C, D]`` or a quaternion ``[qx, qy, qz, qw]``
Vec4 = Annotated[list[float], Field(min_length=4, max_length=4)]
#: a navigator waypoint: (north, east) or (north, east, down), metres
Vec2or3 = Annotated[list[float], Field(min_length=2, max_length=3)]


M = TypeVar("M", bound="WireModel")


class WireModel(BaseModel):
    """A JSON object that crosses a boundary (link, REST, events).

    Finite numbers only (``NaN``/``inf`` are a validation error: Python's ``json`` reads them).
    Unknown keys are kept (docs/protocol.md §12: receivers ignore unknown keys, newer senders
    may add some), so a model never loses what an aircraft sent.
    """

    model_config = ConfigDict(extra="allow", allow_inf_nan=False, populate_by_name=True)

    @model_serializer(mode="wrap")
    def _without_nulls(self, handler: SerializerFunctionWrapHandler):  # type: ignore[no-untyped-def]
        """Absent and null are the same on the wire: null fields are left out (this serializer has
        no return annotation on purpose: the JSON Schema stays the model's own)."""
        data = handler(self)
        return {k: v for k, v in data.items() if v is not None} if isinstance(data, dict) else data

    def wire(self) -> dict[str, Any]:
        """The JSON object as it travels: declared fields in declaration order, null ones left out."""
        out: dict[str, Any] = self.model_dump(mode="json")
        return out


def _drop_path(data: dict[str, Any], loc: tuple[int | str, ...], missing: bool) -> bool:
    """Remove what ``loc`` (a pydantic error location) names from ``data``: the field itself, its
    parent when the field is required and missing, or the list holding a bad element. True when
    something was removed."""
    path: list[str] = []
    for part in loc:
        if isinstance(part, int):
            break
        path.append(str(part))
    if missing and len(path) == len(loc) and len(path) > 1:
        path = path[:-1]
    node: Any = data
    for key in path[:-1]:
        node = node.get(key) if isinstance(node, dict) else None
    if isinstance(node, dict) and path and path[-1] in node:
        del node[path[-1]]
        return True
    return False


def validate_lenient(cls: type[M], data: Any, max_rounds: int = 8) -> tuple[M, list[str]]:
    """``cls`` validated from ``data``, dropping what does not validate instead of failing.

    Returns the model and the dotted names of the dropped parts (empty when ``data`` was valid).
    A ``data`` that is not an object at all gives an empty model and ``["<root>"]``.
    """
    if not isinstance(data, dict):
        return cls.model_validate({}), ["<root>"]
    try:
        return cls.model_validate(data), []  # the common case: no copy
    except ValidationError as exc:
        first = exc
    work: dict[str, Any] = copy.deepcopy(data)
    dropped: list[str] = []
    for _ in range(max_rounds):
        removed = False
        for err in first.errors():
            loc = tuple(err["loc"])
            if _drop_path(work, loc, err["type"] == "missing"):
                name = ".".join(str(p) for p in loc)
                if name not in dropped:
                    dropped.append(name)
                removed = True
        if not removed:
            break
        try:
            return cls.model_validate(work), dropped
        except ValidationError as exc:
            first = exc
    return cls.model_validate({}), [*dropped, "<root>"]
