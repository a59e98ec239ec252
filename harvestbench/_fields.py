"""Strict reading of YAML mappings: every error names the file, the field and what was expected."""

from __future__ import annotations

import re
import reprlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ._errors import HarvestBenchError
from ._limits import MAX_FILE_BYTES, MAX_NESTING, MAX_TEXT_CHARS, MAX_YAML_NODES, number_problem

_MISSING = object()


class _Refused(yaml.YAMLError):
    """A file that is valid YAML but not acceptable input (a repeated key, too deep, too large)."""


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """libyaml's parser where PyYAML was built with it (fast, and it refuses runaway nesting itself),
    reading numbers as YAML 1.2 does: `5e-3` and `1e6` are floats, not text (YAML 1.1 wants a dot)."""


_Loader.add_implicit_resolver("tag:yaml.org,2002:float",
                              re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
                              list("-+0123456789."))


def parse_value(text: str):
    """One YAML value from a command-line flag (`--option range=1e-1`), read like the files are."""
    return yaml.load(text, Loader=_Loader)


def _check_nodes(root: yaml.Node) -> None:
    """Walk the composed YAML (without recursion): nesting at most `MAX_NESTING` deep, at most
    `MAX_YAML_NODES` nodes once aliases are followed, no key given twice in one mapping."""
    expanded: dict[int, int] = {}
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, children_done = stack.pop()
        key = id(node)
        if children_done:
            kids = (node.value if isinstance(node, yaml.SequenceNode)
                    else [n for pair in node.value for n in pair] if isinstance(node, yaml.MappingNode) else [])
            expanded[key] = min(MAX_YAML_NODES + 1, 1 + sum(expanded[id(k)] for k in kids))
            continue
        if key in expanded:
            continue
        if depth > MAX_NESTING:
            raise _Refused(f"lists and mappings are nested more than {MAX_NESTING} levels deep "
                           f"(line {node.start_mark.line + 1})")
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for k, _ in node.value:
                if isinstance(k, yaml.ScalarNode) and k.tag != "tag:yaml.org,2002:merge":
                    if (k.tag, k.value) in seen:
                        raise _Refused(f"field '{short(k.value)}' is given twice (line {k.start_mark.line + 1}); "
                                       "give each field once")
                    seen.add((k.tag, k.value))
            kids = [n for pair in node.value for n in pair]
        elif isinstance(node, yaml.SequenceNode):
            kids = node.value
        else:
            expanded[key] = 1
            continue
        stack.append((node, depth, True))
        stack.extend((k, depth + 1, False) for k in kids if id(k) not in expanded)
    if expanded[id(root)] > MAX_YAML_NODES:
        field, line = _largest_field(root, expanded)
        where = f"field '{field}' (line {line}): " if field else ""
        raise _Refused(f"{where}the file expands to more than {MAX_YAML_NODES:,} values through its aliases "
                       "(anchors and *references) or its size; write fewer values")


def _largest_field(root: yaml.Node, expanded: dict[int, int]) -> tuple[str, int]:
    """The dotted path and line of the field that holds most of an oversized document: from the top,
    into the largest value while it holds at least half of its parent's values."""
    path, node = "", root
    for _ in range(MAX_NESTING):
        if isinstance(node, yaml.MappingNode):
            kids = [(f"{path}.{k.value}" if path else str(k.value), v) for k, v in node.value]
        elif isinstance(node, yaml.SequenceNode):
            kids = [(f"{path}[{i}]", v) for i, v in enumerate(node.value)]
        else:
            break
        if not kids:
            break
        name, child = max(kids, key=lambda kv: expanded.get(id(kv[1]), 1))
        if path and 2 * expanded.get(id(child), 1) < expanded.get(id(node), 1):
            break
        path, node = name, child
    return short(path, 120), node.start_mark.line + 1


def is_regular_file(path: Path) -> bool:
    """True for an existing regular file (not a folder, device or pipe); False also when the path cannot
    even be looked at (a name longer than the file system allows)."""
    try:
        return Path(path).is_file()
    except OSError:
        return False


def read_text(path: Path, error: type[HarvestBenchError], what: str = "file") -> str:
    """The UTF-8 text of the regular file `path` (at most `MAX_FILE_BYTES`), or `error` naming the file
    and the problem. Devices and pipes are refused, and no more than the limit is ever read."""
    if not is_regular_file(path):
        raise error(f"{short(str(path), 300)}: not a {what} (no regular file of that name)")
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise error(f"{short(str(path), 300)}: cannot read the {what} ({exc.strerror or exc})") from None
    if len(raw) > MAX_FILE_BYTES:
        raise error(f"{path}: the {what} is larger than {MAX_FILE_BYTES // 2 ** 20} MB")
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise error(f"{path}: the {what} is not UTF-8 text (byte {exc.start}, line {line}: "
                    f"0x{raw[exc.start]:02x})") from None


def load_yaml_mapping(path: Path, error: type[HarvestBenchError]) -> dict[str, Any]:
    """Read `path` as a YAML mapping, raising `error` (naming the file) when it is not one.

    Refused: files over `MAX_FILE_BYTES`, text that is not UTF-8, nesting deeper than `MAX_NESTING`,
    more than `MAX_YAML_NODES` values once aliases are followed (a 'billion laughs'), repeated keys.
    The document is composed and checked before any Python object is built from it.
    """
    text = read_text(path, error)
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise error(f"{path}: expected a mapping of fields at the top level, got an empty file")
        _check_nodes(node)
        data = loader.construct_document(node)
    except _Refused as exc:
        raise error(f"{path}: {exc}") from None
    except RecursionError:
        raise error(f"{path}: lists and mappings are nested too deeply") from None
    except (ValueError, OverflowError) as exc:  # e.g. an integer of more digits than Python converts
        raise error(f"{path}: a value cannot be read ({short(str(exc), 200)})") from None
    except yaml.YAMLError as exc:
        if "maximum nesting depth" in str(exc):  # libyaml's own limit, deeper than ours
            raise error(f"{path}: lists and mappings are nested more than {MAX_NESTING} levels deep") from None
        raise error(f"{path}: not valid YAML ({short(str(exc), 300)})") from None
    finally:
        loader.dispose()
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping of fields at the top level, got {describe(data)}")
    return data


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 60
_REPR.maxlist = _REPR.maxdict = _REPR.maxtuple = 4
_REPR.maxlevel = 2


def short(value: Any, limit: int = 80) -> str:
    """A bounded repr-like text of `value` for messages (never builds the repr of a huge value)."""
    text = value if isinstance(value, str) else _REPR.repr(value)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def describe(value: Any) -> str:
    """'type value' of a value for messages, bounded in length."""
    if value is None:
        return "nothing (null)"
    return f"{type(value).__name__} {short(value if not isinstance(value, str) else repr(value[:70]))}"


def real_array(value: Any, what: str, error: type[HarvestBenchError]) -> np.ndarray:
    """`value` (a number, nested lists or tuples of numbers, or an int or float array) as a float64
    array, or `error` naming `what`: strings (also numeric ones), booleans, complex numbers and other
    objects that numpy would convert are refused, not coerced. A float64 array is returned as it is."""
    def real_dtype(array: np.ndarray) -> None:
        if array.dtype.kind not in "iuf":
            raise error(f"{what} must be real numbers, got an array of {array.dtype}")

    if not isinstance(value, (list, tuple)) and hasattr(value, "__array__"):  # numpy, pandas, ... arrays
        value = np.asarray(value)
        real_dtype(value)
        return np.asarray(value, dtype=float)
    pending, seen = [value], 0
    while pending:
        item = pending.pop()
        seen += 1
        if seen > MAX_YAML_NODES:  # also a list that holds itself
            raise error(f"{what}: more than {MAX_YAML_NODES:,} values")
        if isinstance(item, (list, tuple)):
            pending.extend(reversed(item))  # popped in order: the first offending value is named
        elif isinstance(item, np.ndarray):
            real_dtype(item)
        elif isinstance(item, (bool, np.bool_)) or not isinstance(item, (int, float, np.integer, np.floating)):
            raise error(f"{what} must be real numbers, got {describe(item)}")
    try:
        return np.asarray(value, dtype=float)
    except OverflowError:
        raise error(f"{what}: a number too large for a float") from None
    except (TypeError, ValueError):  # ragged nesting
        raise error(f"{what} must be a regular array of numbers (rows of one length)") from None


class Fields:
    """One YAML mapping being read field by field.

    Every accessor removes the field it reads; `finish()` then rejects whatever is left, so a
    misspelt key is an error rather than a silent default.

    Parameters
    ----------
    data : the mapping as parsed.
    source : the file it came from (for messages).
    where : the dotted path of this mapping inside the file ('' at the top level).
    error : the exception type to raise.
    """

    def __init__(self, data: Any, source: Path | str, where: str, error: type[HarvestBenchError]):
        self.source = str(source)
        self.where = where
        self.error = error
        if not isinstance(data, dict):
            self.fail(where or "<top level>", f"expected a mapping, got {describe(data)}")
        self._data = dict(data)

    def path(self, key: str | int) -> str:
        if isinstance(key, int):
            return f"{self.where}[{key}]"
        return f"{self.where}.{key}" if self.where else key

    def fail(self, field: str, expected: str) -> None:
        raise self.error(f"{self.source}: field '{field}': {expected}")

    def keys(self) -> list[str]:
        """The fields not yet read."""
        return list(self._data)

    def has(self, key: str) -> bool:
        return key in self._data

    def peek(self, key: str, default: Any = None) -> Any:
        """The raw value of `key` without reading it (it is still to be read, checked and finished)."""
        return self._data.get(key, default)

    def raw(self, key: str, default: Any = _MISSING) -> Any:
        if key not in self._data:
            if default is _MISSING:
                self.fail(self.path(key), "missing (required)")
            return default
        return self._data.pop(key)

    def string(self, key: str, default: Any = _MISSING, choices: tuple[str, ...] | None = None,
               max_chars: int = MAX_TEXT_CHARS) -> str:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        if not isinstance(value, str):
            self.fail(self.path(key), f"expected a string, got {describe(value)}")
        if len(value) > max_chars:
            self.fail(self.path(key), f"expected at most {max_chars} characters, got {len(value):,}")
        if choices is not None and value not in choices:
            self.fail(self.path(key), f"expected one of {', '.join(choices)}; got {short(value)!r}")
        return value

    def number(self, key: str, default: Any = _MISSING, positive: bool = False, low: float | None = None,
               high: float | None = None, unit: str = "") -> float:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return self.check_number(value, self.path(key), positive, low, high, unit)

    def integer(self, key: str, default: Any = _MISSING, low: int | None = None, high: int | None = None) -> int:
        """An integer field (a float with a fractional part is refused, never truncated)."""
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return self.check_integer(value, self.path(key), low, high)

    def check_integer(self, value: Any, field: str, low: int | None = None, high: int | None = None) -> int:
        """An integer within [low, high] (a float with a fractional part is refused, never truncated)."""
        problem = number_problem(value, low, high, integer=True)
        if problem:
            self.fail(field, f"{problem}, got {describe(value)}")
        return int(value)

    def check_number(self, value: Any, field: str, positive: bool = False, low: float | None = None,
                     high: float | None = None, unit: str = "") -> float:
        """A finite number within [low, high] (and > 0 when `positive`), as a float."""
        problem = number_problem(value, low, high, positive=positive, unit=unit)
        if problem:
            self.fail(field, f"{problem}, got {describe(value)}")
        return float(value)

    def vector(self, key: str, length: int | None = None, default: Any = _MISSING, positive: bool = False,
               low: float | None = None, high: float | None = None, unit: str = "") -> np.ndarray:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return self.check_vector(value, self.path(key), length, positive, low, high, unit)

    def check_vector(self, value: Any, field: str, length: int | None = None, positive: bool = False,
                     low: float | None = None, high: float | None = None, unit: str = "") -> np.ndarray:
        if not isinstance(value, (list, tuple)):
            self.fail(field, f"expected a list of numbers, got {describe(value)}")
        if length is not None and len(value) != length:
            self.fail(field, f"expected {length} numbers, got {len(value)}")
        return np.array([self.check_number(v, f"{field}[{i}]", positive, low, high, unit) for i, v in enumerate(value)])

    def mapping(self, key: str, default: Any = _MISSING) -> "Fields | Any":
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return Fields(value, self.source, self.path(key), self.error)

    def texts(self, key: str) -> dict[str, str]:
        """An optional mapping of topic: text (e.g. `assumptions`); {} when absent."""
        value = self.raw(key, default={}) or {}
        if not isinstance(value, dict):
            self.fail(self.path(key), f"expected a mapping of topic: text, got {describe(value)}")
        if len(value) > 1000:
            self.fail(self.path(key), f"expected at most 1,000 topics, got {len(value):,}")
        out = {}
        for topic, text in value.items():
            if not isinstance(text, (str, int, float)) or len(str(text)) > MAX_TEXT_CHARS:
                self.fail(self.path(f"{key}.{short(topic, 60)}"),
                          f"expected a text of at most {MAX_TEXT_CHARS} characters, got {describe(text)}")
            out[str(topic)] = str(text)
        return out

    def items(self, key: str, default: Any = _MISSING, max_items: int | None = None) -> list[Any]:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        if not isinstance(value, list):
            self.fail(self.path(key), f"expected a list, got {describe(value)}")
        if max_items is not None and len(value) > max_items:
            self.fail(self.path(key), f"expected at most {max_items:,} entries, got {len(value):,}")
        return value

    def finish(self) -> None:
        """Reject every field that no accessor read."""
        if self._data:
            unknown = ", ".join(f"'{self.path(short(k, 60))}'" for k in list(self._data)[:10])
            self.fail(self.path(short(next(iter(self._data)), 60)),
                      f"unknown field(s) {unknown}; check the spelling")
