"""JSON Schemas (draft 2020-12) of the recorder's JSON channels, generated from the same type
hints as the codec in ``schema.py``, so a schema can never disagree with what is written."""

from __future__ import annotations

import dataclasses
import json
import typing
from enum import Enum
from typing import Any

from .schema import JSON_SCHEMA_DRAFT, JSON_TOPICS, NON_FINITE, MalformedRecord, field_hints, union_args

_REAL_SCHEMA = {"oneOf": [{"type": "number"}, {"enum": sorted(NON_FINITE)}]}


def json_schema(hint: Any) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of what :func:`to_json` writes for ``hint``."""
    args = union_args(hint)
    if args is not None:
        choices = [a for a in args if a is not type(None)]
        if len(choices) == 1:
            alternatives = [json_schema(choices[0])]
        else:
            alternatives = [_tagged_schema(c) for c in choices]
        if type(None) in args:
            alternatives.append({"type": "null"})
        return alternatives[0] if len(alternatives) == 1 else {"oneOf": alternatives}
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        fields = {f.name: f for f in dataclasses.fields(hint)}
        required = [n for n, f in fields.items()
                    if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
        return {"type": "object", "properties": {n: json_schema(h) for n, h in field_hints(hint)},
                "required": required}
    if typing.get_origin(hint) is tuple:
        items = typing.get_args(hint)
        if len(items) == 2 and items[1] is Ellipsis:
            return {"type": "array", "items": json_schema(items[0])}
        return {"type": "array", "prefixItems": [json_schema(h) for h in items],
                "minItems": len(items), "maxItems": len(items)}
    return _scalar_schema(hint)


def _tagged_schema(cls: type) -> dict[str, Any]:
    schema = json_schema(cls)
    schema["properties"] = {"type": {"const": cls.__name__}, **schema["properties"]}
    schema["required"] = ["type", *schema["required"]]
    return schema


def _scalar_schema(hint: Any) -> dict[str, Any]:
    if hint is float:
        return dict(_REAL_SCHEMA)
    if isinstance(hint, type) and issubclass(hint, Enum):
        return {"enum": [m.value for m in hint]}
    names = {int: "integer", bool: "boolean", str: "string"}
    if hint in names:
        return {"type": names[hint]}
    raise MalformedRecord(f"no JSON schema for {hint}")


def schema_document(title: str, hint: Any) -> bytes:
    """The bytes an MCAP ``jsonschema`` schema record carries for ``hint``, titled."""
    body = {"$schema": JSON_SCHEMA_DRAFT, "title": title, **json_schema(hint)}
    return json.dumps(body, sort_keys=True).encode()


def topic_schema(topic: str) -> bytes:
    cls = JSON_TOPICS[topic]
    return schema_document(f"slingdrone.{cls.__name__}", cls)
