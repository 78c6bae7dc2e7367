"""The configuration reference of the documentation, rendered from the config schema.

Used as a MkDocs hook (``hooks:`` in mkdocs.yml): every page that contains the marker
``<!-- config-reference -->`` gets the marker replaced by one table per top-level section of
``workflow/schemas/config.schema.yaml``, one row per key with its type, default, allowed values
and description. The page is built from the schema on every ``mkdocs build``, so it cannot
drift from what the workflow and the CLI validate. Run as a script, it prints the same Markdown.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import yaml

MARKER = "<!-- config-reference -->"
SCHEMA = Path(__file__).resolve().parents[1] / "workflow" / "schemas" / "config.schema.yaml"
LONG_DEFAULT = 60  # characters; longer defaults are listed as YAML below their section's table


def load_schema(path: Path = SCHEMA) -> dict[str, Any]:
    """Read the config schema (YAML) from ``path``."""
    with open(path, encoding="utf-8") as handle:
        schema = yaml.safe_load(handle)
    if not isinstance(schema, dict) or "properties" not in schema:
        raise ValueError(f"{path}: not a config schema (no top-level 'properties')")
    return schema


def _resolve(node: dict[str, Any], root: dict[str, Any]) -> dict[str, Any]:
    """Merge a ``$ref`` into its node (the node's own keys win, as JSON Schema reads them)."""
    ref = node.get("$ref")
    if ref is None:
        return node
    target: Any = root
    for part in ref.removeprefix("#/").split("/"):
        target = target[part]
    merged = dict(_resolve(target, root))
    merged.update({k: v for k, v in node.items() if k != "$ref"})
    return merged


def _type_of(node: dict[str, Any]) -> str:
    if "const" in node:
        return json.dumps(node["const"])
    if "enum" in node:
        return "one of " + ", ".join(f"`{json.dumps(v).strip(chr(34))}`" for v in node["enum"])
    if "oneOf" in node:
        return " or ".join(_type_of(branch) for branch in node["oneOf"])
    kind = node.get("type")
    if kind is None:
        return "any"
    kinds = kind if isinstance(kind, list) else [kind]
    items = node.get("items")
    if "array" in kinds and isinstance(items, dict) and "type" in items:
        kinds = [f"array of {items['type']}" if k == "array" else k for k in kinds]
    return " or ".join(kinds)


def _bounds(node: dict[str, Any], name: str = "value") -> list[str]:
    parts = []
    low = [f"> {node['exclusiveMinimum']}"] if "exclusiveMinimum" in node else []
    low += [f">= {node['minimum']}"] if "minimum" in node else []
    high = [f"< {node['exclusiveMaximum']}"] if "exclusiveMaximum" in node else []
    high += [f"<= {node['maximum']}"] if "maximum" in node else []
    if low or high:
        parts.append(f"{name} " + ", ".join(low + high))
    if "minItems" in node or "maxItems" in node:
        lo, hi = node.get("minItems"), node.get("maxItems")
        if lo is not None and lo == hi:
            parts.append(f"exactly {lo} items")
        else:
            parts += [f"at least {lo} item{'s' * (lo != 1)}"] if lo is not None else []
            parts += [f"at most {hi} item{'s' * (hi != 1)}"] if hi is not None else []
    if node.get("uniqueItems"):
        parts.append("no repeats")
    if "pattern" in node:
        parts.append(f"matches `{node['pattern']}`")
    return parts


def _allowed(node: dict[str, Any], root: dict[str, Any]) -> str:
    parts = _bounds(node)
    items = node.get("items")
    if isinstance(items, dict):
        items = _resolve(items, root)
        if "enum" in items:
            parts.append("items one of " + ", ".join(f"`{v}`" for v in items["enum"]))
        parts += _bounds(items, "each item")
    extra = node.get("additionalProperties")
    if isinstance(extra, dict) and "properties" not in _resolve(extra, root):
        parts += _bounds(_resolve(extra, root), "each value")
    return "; ".join(parts)


def _cell(text: str) -> str:
    return " ".join(str(text).split()).replace("|", "\\|")


def _rows(node: dict[str, Any], key: str, root: dict[str, Any], rows: list[dict[str, str]],
          long_defaults: list[tuple[str, Any]]) -> None:
    """Append one row for ``node`` at dotted ``key`` and recurse into its sub-keys."""
    node = _resolve(node, root)
    if "default" in node:
        text = json.dumps(node["default"])
        if len(text) > LONG_DEFAULT:
            long_defaults.append((key, node["default"]))
            default = "see below"
        else:
            default = f"`{text}`"
    else:
        default = "required" if node.get("_required") else "—"
    rows.append({"key": f"`{key}`", "type": _type_of(node), "default": default,
                 "allowed": _allowed(node, root), "description": node.get("description", "—")})
    for branch in node.get("oneOf", []):
        if "properties" in _resolve(branch, root):
            _children(_resolve(branch, root), key, root, rows, long_defaults)
    _children(node, key, root, rows, long_defaults)


def _children(node: dict[str, Any], key: str, root: dict[str, Any], rows: list[dict[str, str]],
              long_defaults: list[tuple[str, Any]]) -> None:
    required = set(node.get("required", []))
    for name, child in node.get("properties", {}).items():
        child = dict(child, _required=name in required)
        _rows(child, f"{key}.{name}", root, rows, long_defaults)
    extra = node.get("additionalProperties")
    if isinstance(extra, dict) and "properties" in _resolve(extra, root):
        _children(_resolve(extra, root), f"{key}.<field>", root, rows, long_defaults)
    items = node.get("items")
    if isinstance(items, dict) and "properties" in _resolve(items, root):
        _children(_resolve(items, root), f"{key}[]", root, rows, long_defaults)


def render(schema: dict[str, Any]) -> str:
    """The reference as Markdown: one section per top-level key, one table row per key."""
    out: list[str] = []
    for section, node in schema["properties"].items():
        rows: list[dict[str, str]] = []
        long_defaults: list[tuple[str, Any]] = []
        head = _resolve(node, schema)
        if "properties" in head:  # a section: its keys, its description above the table
            _children(head, section, schema, rows, long_defaults)
        else:
            _rows(node, section, schema, rows, long_defaults)
        out.append(f"## `{section}`\n")
        out.append(_cell(head.get("description", "")) + "\n")
        out.append("| key | type | default | allowed | description |")
        out.append("|---|---|---|---|---|")
        for row in rows:
            out.append("| " + " | ".join(_cell(row[c]) for c in
                                          ("key", "type", "default", "allowed", "description"))
                       + " |")
        out.append("")
        for key, value in long_defaults:
            dumped = yaml.safe_dump(value, sort_keys=False, default_flow_style=None, width=92)
            out.append(f"Default of `{key}`:\n\n```yaml\n{dumped.rstrip()}\n```\n")
    return "\n".join(out)


def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    """MkDocs hook: replace the marker with the reference rendered from the schema."""
    if MARKER not in markdown:
        return markdown
    return markdown.replace(MARKER, render(load_schema()))


if __name__ == "__main__":
    sys.stdout.write(render(load_schema()) + "\n")
