"""Where a key of a scene stands in its TOML text, so that an error names the line.

``tomllib`` gives values without positions; :func:`line_of` finds a dotted key path such
as ``("ends", "segments", 2, "d")`` in the text: the table header (``[ends]``, or the
``n``-th ``[[outputs.figures]]``), the ``key =`` line in that table (dotted keys too),
and inside an inline value (arrays, inline tables) the item and key by a small scan that
skips strings and comments. Where a part cannot be found, the line of the deepest part
found is returned (None where not even the first is). Standard library only.
"""

from __future__ import annotations

import re

__all__ = ["line_of"]

_HEADER = re.compile(r"^\s*(\[\[?)\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"^\s*([A-Za-z0-9_\-.\"' ]+?)\s*=")


def _parts(dotted: str) -> list[str]:
    return [p.strip().strip("\"'") for p in dotted.split(".")]


def line_of(text: str, path: tuple[str | int, ...]) -> int | None:
    """The 1-based line of ``path`` (keys and array indices) in the TOML ``text``."""
    lines = text.splitlines()
    # the table the key lives in: the longest prefix of the path that is a header
    table: list[str | int] = []
    body_start, body_end, header_line = 0, len(lines), None
    counts: dict[tuple[str, ...], int] = {}
    best: tuple[int, int, int, int | None] | None = None  # (depth, start, end, line)
    for i, line in enumerate(lines):
        m = _HEADER.match(line)
        if not m:
            continue
        name = tuple(_parts(m.group(2)))
        header: list[str | int] = list(name)
        if m.group(1) == "[[":
            n = counts.get(name, 0)
            counts[name] = n + 1
            header.append(n)
        if tuple(header) == tuple(path[: len(header)]) and (best is None
                                                           or len(header) > best[0]):
            end = next((j for j in range(i + 1, len(lines)) if _HEADER.match(lines[j])),
                       len(lines))
            best = (len(header), i + 1, end, i + 1)
    if best is not None:
        depth, body_start, body_end, header_line = best
        table = list(path[:depth])
    else:
        body_end = next((j for j in range(len(lines)) if _HEADER.match(lines[j])), len(lines))
    rest = list(path[len(table):])
    if not rest:
        return header_line
    # the key line in the table's body (a dotted key may cover several parts)
    for i in range(body_start, body_end):
        m = _KEY.match(lines[i])
        if not m or lines[i].lstrip().startswith("#"):
            continue
        keys: list[str | int] = list(_parts(m.group(1)))
        if keys == rest[: len(keys)]:
            tail = rest[len(keys):]
            if not tail:
                return i + 1
            offset = sum(len(x) + 1 for x in lines[:i]) + m.end()
            found = _inline(text, offset, tail)
            return i + 1 if found is None else text.count("\n", 0, found) + 1
    return header_line


def _inline(text: str, pos: int, path: list[str | int]) -> int | None:
    """The offset of ``path`` inside the inline value starting at ``pos`` (None if not
    found): array items counted at the array's depth, keys of inline tables matched."""
    i = _skip(text, pos)
    for part in path:
        if i >= len(text):
            return None
        c = text[i]
        if isinstance(part, int):
            found = _item(text, i + 1, part) if c == "[" else None
        else:
            found = _member(text, i + 1, part) if c == "{" else None
        if found is None:
            return None
        i = _skip(text, found)
    return i


def _skip(text: str, i: int) -> int:
    """Past whitespace, newlines and comments."""
    while i < len(text):
        if text[i] in " \t\r\n":
            i += 1
        elif text[i] == "#":
            j = text.find("\n", i)
            i = len(text) if j < 0 else j + 1
        else:
            break
    return i


def _scan(text: str, i: int) -> int:
    """Past one value (a string, a nested array or table, a bare word)."""
    c = text[i]
    if c in "\"'":
        triple = text.startswith(c * 3, i)
        q = c * 3 if triple else c
        j = i + len(q)
        while j < len(text):
            if text[j] == "\\" and c == '"':
                j += 2
                continue
            if text.startswith(q, j):
                return j + len(q)
            j += 1
        return j
    if c in "[{":
        close = "]" if c == "[" else "}"
        j = _skip(text, i + 1)
        while j < len(text) and text[j] != close:
            if text[j] in ",=":
                j = _skip(text, j + 1)
                continue
            j = _skip(text, max(_scan(text, j), j + 1))
        return j + 1
    j = i
    while j < len(text) and text[j] not in ",]}\n#=":
        j += 1
    return max(j, i + 1)


def _item(text: str, i: int, n: int) -> int | None:
    """The offset of item ``n`` of the array whose ``[`` precedes ``i``."""
    k = 0
    i = _skip(text, i)
    while i < len(text) and text[i] != "]":
        if k == n:
            return i
        i = _skip(text, _scan(text, i))
        if i < len(text) and text[i] == ",":
            i = _skip(text, i + 1)
        k += 1
    return None


def _member(text: str, i: int, key: str) -> int | None:
    """The offset of the value of ``key`` in the inline table whose ``{`` precedes ``i``."""
    i = _skip(text, i)
    while i < len(text) and text[i] != "}":
        j = text.find("=", i)
        if j < 0:
            return None
        name = text[i:j].strip().strip("\"'")
        value = _skip(text, j + 1)
        if name == key:
            return value
        i = _skip(text, _scan(text, value))
        if i < len(text) and text[i] == ",":
            i = _skip(text, i + 1)
    return None
