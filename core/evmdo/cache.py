"""The one bounded cache the core keeps: least recently used entries go first."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Hashable, Iterable
from typing import Any, Generic, TypeVar

Value = TypeVar("Value")


class BoundedCache(Generic[Value]):
    """A mapping of at most ``size`` entries that forgets the least recently used (``size`` 0: keeps nothing)."""

    def __init__(self, size: int):
        self.size = size
        self._entries: OrderedDict[Hashable, Value] = OrderedDict()

    def get(self, key: Hashable) -> Value | None:
        value = self._entries.get(key)
        if value is not None:
            self._entries.move_to_end(key)
        return value

    def put(self, key: Hashable, value: Value) -> None:
        if self.size <= 0:
            return
        self._entries[key] = value
        self._entries.move_to_end(key)
        while len(self._entries) > self.size:
            self._entries.popitem(last=False)

    def __len__(self) -> int:
        return len(self._entries)


def typed_items_key(items: Iterable[tuple[str, Any]]) -> tuple:
    """A cache key of (name, value) items that keeps 1, 1.0 and True apart (equal, but not the same input)."""
    return tuple([(name, type(value), value) for name, value in items])
