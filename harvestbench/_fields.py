"""Strict reading of YAML mappings: every error names the file, the field and what was expected."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ._errors import HarvestBenchError

_MISSING = object()


class _DuplicateKey(yaml.YAMLError):
    pass


class _StrictLoader(yaml.SafeLoader):
    """A safe loader that rejects a key given twice in one mapping (YAML would keep the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                line = key_node.start_mark.line + 1
                raise _DuplicateKey(f"field '{key}' is given twice (line {line}); give each field once")
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def load_yaml_mapping(path: Path, error: type[HarvestBenchError]) -> dict[str, Any]:
    """Read `path` as a YAML mapping, raising `error` (naming the file) when it is not one."""
    try:
        text = Path(path).read_text()
    except OSError as exc:
        raise error(f"{path}: cannot read file ({exc.strerror})") from None
    try:
        data = yaml.load(text, Loader=_StrictLoader)
    except _DuplicateKey as exc:
        raise error(f"{path}: {exc}") from None
    except yaml.YAMLError as exc:
        raise error(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping of fields at the top level, got {type(data).__name__}")
    return data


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
            self.fail(where or "<top level>", f"expected a mapping, got {_describe(data)}")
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

    def raw(self, key: str, default: Any = _MISSING) -> Any:
        if key not in self._data:
            if default is _MISSING:
                self.fail(self.path(key), "missing (required)")
            return default
        return self._data.pop(key)

    def string(self, key: str, default: Any = _MISSING, choices: tuple[str, ...] | None = None) -> str:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        if not isinstance(value, str):
            self.fail(self.path(key), f"expected a string, got {_describe(value)}")
        if choices is not None and value not in choices:
            self.fail(self.path(key), f"expected one of {', '.join(choices)}; got '{value}'")
        return value

    def number(self, key: str, default: Any = _MISSING, positive: bool = False) -> float:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return self.check_number(value, self.path(key), positive)

    def check_number(self, value: Any, field: str, positive: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(field, f"expected a number, got {_describe(value)}")
        if not np.isfinite(value):
            self.fail(field, f"expected a finite number, got {value}")
        if positive and value <= 0:
            self.fail(field, f"expected a positive number, got {value}")
        return float(value)

    def vector(self, key: str, length: int | None = None, default: Any = _MISSING,
               positive: bool = False) -> np.ndarray:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return self.check_vector(value, self.path(key), length, positive)

    def check_vector(self, value: Any, field: str, length: int | None = None,
                     positive: bool = False) -> np.ndarray:
        if not isinstance(value, (list, tuple)):
            self.fail(field, f"expected a list of numbers, got {_describe(value)}")
        if length is not None and len(value) != length:
            self.fail(field, f"expected {length} numbers, got {len(value)}")
        return np.array([self.check_number(v, f"{field}[{i}]", positive) for i, v in enumerate(value)])

    def mapping(self, key: str, default: Any = _MISSING) -> "Fields | Any":
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        return Fields(value, self.source, self.path(key), self.error)

    def items(self, key: str, default: Any = _MISSING) -> list[Any]:
        value = self.raw(key, default)
        if value is default and default is not _MISSING:
            return value
        if not isinstance(value, list):
            self.fail(self.path(key), f"expected a list, got {_describe(value)}")
        return value

    def finish(self) -> None:
        """Reject every field that no accessor read."""
        if self._data:
            unknown = ", ".join(f"'{self.path(k)}'" for k in self._data)
            self.fail(self.path(next(iter(self._data))),
                      f"unknown field(s) {unknown}; check the spelling")


def _describe(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    return f"{type(value).__name__} {value!r}"[:80]
