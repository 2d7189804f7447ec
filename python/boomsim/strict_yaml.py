"""Strict reading of the workbench's YAML files (sweeps, fits), with located errors.

The files are read as PyYAML node trees, so every value keeps its line and column. A reader asks
for the keys it knows; an unknown key, a missing required key, a duplicate key, a value of the
wrong type or out of range is a SpecError whose message reads like the scenario loader's:

    sweep.yaml:7:5: sweep.axes.K_x: found -3, expected a number > 0

Numbers must be YAML numbers (``"5"`` is a string, ``0x1`` is refused as it is by the scenario
loader); booleans are ``true``/``false`` only.
"""

from __future__ import annotations

import math
import re

import yaml

_INT = re.compile(r"[-+]?[0-9]+\Z")
_FLOAT = re.compile(r"[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?\Z")


class SpecError(ValueError):
    """A located error in a workbench file: file, line, key, what was found and expected."""

    def __init__(self, file: str, line: int, column: int, key: str, found: str, expected: str):
        self.file = file
        self.line = line
        self.column = column
        self.key = key
        self.found = found
        self.expected = expected
        super().__init__(f"{file}:{line}:{column}: {key}: found {found}, expected {expected}")


def _describe(node: yaml.Node) -> str:
    if isinstance(node, yaml.ScalarNode):
        text = node.value if len(node.value) <= 60 else node.value[:57] + "..."
        return repr(text) if node.tag == "tag:yaml.org,2002:str" and node.style else text
    if isinstance(node, yaml.MappingNode):
        return "a map"
    return "a list"


class Node:
    """A YAML node with its file and key path, and typed accessors that raise SpecError."""

    def __init__(self, file: str, node: yaml.Node, path: str):
        self.file = file
        self.node = node
        self.path = path

    # Errors --------------------------------------------------------------------------------
    def error(self, found: str, expected: str, key: str | None = None) -> SpecError:
        mark = self.node.start_mark
        return SpecError(self.file, mark.line + 1, mark.column + 1, key or self.path, found,
                         expected)

    def _child_path(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    # Scalars -------------------------------------------------------------------------------
    def _scalar(self, expected: str) -> str:
        if not isinstance(self.node, yaml.ScalarNode):
            raise self.error(_describe(self.node), expected)
        return self.node.value

    def is_scalar(self) -> bool:
        return isinstance(self.node, yaml.ScalarNode)

    def number(self, lo: float | None = None, hi: float | None = None, *, lo_open=False,
               hi_open=False) -> float:
        expected = "a number" + _range_text(lo, hi, lo_open, hi_open)
        text = self._scalar(expected)
        if self.node.style or not _FLOAT.match(text):
            raise self.error(_describe(self.node), expected)
        value = float(text)
        if not math.isfinite(value) or not _in_range(value, lo, hi, lo_open, hi_open):
            raise self.error(text, expected)
        return value

    def integer(self, lo: int | None = None, hi: int | None = None) -> int:
        expected = "a whole number" + _range_text(lo, hi, False, False)
        text = self._scalar(expected)
        if self.node.style or not _INT.match(text):
            raise self.error(_describe(self.node), expected)
        value = int(text)
        if not _in_range(value, lo, hi, False, False):
            raise self.error(text, expected)
        return value

    def string(self, expected: str = "a text") -> str:
        text = self._scalar(expected)
        if text == "":
            raise self.error("an empty value", expected)
        return text

    def boolean(self) -> bool:
        text = self._scalar("true or false")
        if self.node.style or text not in ("true", "false"):
            raise self.error(_describe(self.node), "true or false")
        return text == "true"

    def choice(self, options: list[str]) -> str:
        expected = "one of " + ", ".join(options)
        text = self._scalar(expected)
        if text not in options:
            raise self.error(_describe(self.node), expected)
        return text

    def scalar_text(self) -> str:
        """A scalar as written (for scenario values passed on as `--set key=value`)."""
        return self._scalar("a number, a text or true/false")

    # Lists ---------------------------------------------------------------------------------
    def items(self, expected: str = "a list") -> list["Node"]:
        if not isinstance(self.node, yaml.SequenceNode):
            raise self.error(_describe(self.node), expected)
        return [Node(self.file, n, f"{self.path}[{i}]") for i, n in enumerate(self.node.value)]

    def numbers(self, count: int | None = None, **range_args) -> list[float]:
        expected = f"a list of {count} numbers" if count is not None else "a list of numbers"
        items = self.items(expected)
        if count is not None and len(items) != count:
            raise self.error(f"a list of {len(items)}", expected)
        if count is None and not items:
            raise self.error("an empty list", "a list of one number or more")
        return [i.number(**range_args) for i in items]

    # Maps ----------------------------------------------------------------------------------
    def is_map(self) -> bool:
        return isinstance(self.node, yaml.MappingNode)

    def map(self, expected: str = "a map") -> "Map":
        if not isinstance(self.node, yaml.MappingNode):
            raise self.error(_describe(self.node), expected)
        return Map(self)


class Map:
    """A YAML mapping read key by key; finish() refuses the keys nobody asked for."""

    def __init__(self, owner: Node):
        self.owner = owner
        self.entries: dict[str, tuple[yaml.Node, yaml.Node]] = {}
        for k, v in owner.node.value:
            key_node = Node(owner.file, k, owner.path)
            if not isinstance(k, yaml.ScalarNode) or k.value == "":
                raise key_node.error(_describe(k), "a key that is a plain text")
            if k.value in self.entries:
                raise Node(owner.file, k, owner._child_path(k.value)).error(
                    "a second entry for this key", "each key once")
            self.entries[k.value] = (k, v)
        self.asked: set[str] = set()

    def keys(self) -> list[str]:
        return list(self.entries)

    def has(self, key: str) -> bool:
        return key in self.entries

    def get(self, key: str) -> Node | None:
        self.asked.add(key)
        if key not in self.entries:
            return None
        return Node(self.owner.file, self.entries[key][1], self.owner._child_path(key))

    def key_node(self, key: str) -> Node:
        return Node(self.owner.file, self.entries[key][0], self.owner._child_path(key))

    def required(self, key: str, expected: str) -> Node:
        n = self.get(key)
        if n is None:
            raise self.owner.error("no such key", f"a required key '{key}' ({expected})",
                                   key=self.owner._child_path(key))
        return n

    def finish(self, known: list[str] | None = None) -> None:
        known = list(self.asked if known is None else known)
        for key in self.entries:
            if key not in self.asked and key not in known:
                raise self.key_node(key).error(f"unknown key '{key}'",
                                               "one of the known keys: " + " ".join(known))


def load(path: str, top: str) -> Node:
    """The document of a workbench file whose single top-level key is `top`."""
    try:
        with open(path, "rb") as f:
            data = f.read(16 * 1024 * 1024 + 1)
    except OSError as e:
        raise SpecError(path, 0, 0, top, f"a file that cannot be read ({e.strerror})",
                        "a readable YAML file") from None
    if len(data) > 16 * 1024 * 1024:
        raise SpecError(path, 0, 0, top, "a file over 16 MiB", "a workbench file of a few KiB")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise SpecError(path, 0, 0, top, f"invalid UTF-8 at byte {e.start}", "UTF-8 text") \
            from None
    try:
        docs = list(yaml.compose_all(text, Loader=yaml.SafeLoader))
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (0, 0)
        raise SpecError(path, line, col, top, f"invalid YAML ({e.problem})", "a YAML map") \
            from None
    if len(docs) != 1 or docs[0] is None:
        raise SpecError(path, 1, 1, top, f"{len(docs)} YAML documents", "exactly one")
    root = Node(path, docs[0], "")
    m = root.map(f"a map with the key '{top}'")
    body = m.required(top, "the file's one section")
    m.finish([top])
    return body


def _range_text(lo, hi, lo_open, hi_open) -> str:
    if lo is not None and hi is not None:
        return f" in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
    if lo is not None:
        return f" {'>' if lo_open else '>='} {lo:g}"
    if hi is not None:
        return f" {'<' if hi_open else '<='} {hi:g}"
    return ""


def _in_range(v, lo, hi, lo_open, hi_open) -> bool:
    if lo is not None and (v < lo or (lo_open and v == lo)):
        return False
    if hi is not None and (v > hi or (hi_open and v == hi)):
        return False
    return True
