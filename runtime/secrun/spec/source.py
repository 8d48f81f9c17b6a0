"""Safe YAML loading that remembers where every key and value came from.

PyYAML composes the document into nodes; we build the plain Python tree from those nodes ourselves, so
that (a) only the standard scalar, sequence and mapping tags are accepted and nothing is ever constructed
from a ``!!python/...`` tag, (b) aliases cannot expand without bound ("billion laughs"), (c) duplicate
keys are errors, and (d) every node's line and column is kept for located error messages.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from secrun.exceptions import SpecError

#: A path into the document: mapping keys and sequence indices, as pydantic reports them.
KeyPath = tuple[str | int, ...]

#: More nodes than any action, scene or task file needs by orders of magnitude; an alias bomb
#: reaches it after a few thousand steps and is stopped there, long before it could expand.
MAX_NODES = 20_000
MAX_BYTES = 2_000_000
#: Deepest nesting of lists and mappings; action files need about 6. PyYAML composes recursively, so
#: without a bound `[[[[...` thousands deep would exhaust Python's stack instead of failing cleanly.
MAX_DEPTH = 50

_STR, _INT, _FLOAT, _BOOL, _NULL, _MAP, _SEQ = (
    f"tag:yaml.org,2002:{name}" for name in ("str", "int", "float", "bool", "null", "map", "seq")
)
#: The tags each kind of node may carry: a scalar is never a list, a list never a mapping.
_TAGS_OF: dict[type[Node], tuple[str, ...]] = {
    ScalarNode: (_STR, _INT, _FLOAT, _BOOL, _NULL),
    SequenceNode: (_SEQ,),
    MappingNode: (_MAP,),
}
_STANDARD_TAGS = {tag for tags in _TAGS_OF.values() for tag in tags}
#: What a value of each tag is, in messages.
_TAG_WORDS = {
    _STR: "a string",
    _INT: "an integer",
    _FLOAT: "a number",
    _BOOL: "true or false (yes, no, on, off)",
    _NULL: "null (~, or nothing)",
    _MAP: "a mapping",
    _SEQ: "a list",
}
_NULL_TEXTS = ("", "~", "null", "Null", "NULL")
#: Python reads and prints integers of at most this many decimal digits (its default
#: ``sys.get_int_max_str_digits()``); no quantity needs more, and a longer one could not even be shown.
MAX_DIGITS = 4300
#: Integers below 2**_MAX_BITS have at most MAX_DIGITS decimal digits (hex, octal or binary ones included).
_MAX_BITS = int(MAX_DIGITS * math.log2(10))
#: Characters YAML reads as line breaks although editors draw them inside a line (NEL, LS, PS): positions
#: would no longer match what the user sees, and a key after one would silently start a new line.
_UNICODE_BREAKS = {"\x85": "next line", "\u2028": "line separator", "\u2029": "paragraph separator"}


#: YAML 1.1 turns an unquoted 2026-12-14 into a date; no action field is a date, so say so plainly.
_TIMESTAMP = "tag:yaml.org,2002:timestamp"
#: ``1e-3``, ``5E2``, ``.5e3``: numbers to anyone (and to YAML 1.2), but text to YAML 1.1, which wants a dot
#: and a signed exponent (``1.0e-3``).
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9][0-9_]*)[eE][-+]?[0-9]+$")


@dataclass(frozen=True)
class Mark:
    """A 1-based position in a source file."""

    line: int
    col: int


@dataclass
class Document:
    """A loaded YAML file: its data and the position of every node in it.

    Attributes:
        path: where the text came from (used in every message).
        data: the plain tree (dict / list / str / int / float / bool / None).
        values: position of each value, by key path.
        keys: position of each mapping key, by the key path of its value.
        scalars: the source of each scalar value as written, quotes included (``yes`` for the boolean it
            became, ``'0.1'`` for a quoted string), by key path.
    """

    path: str
    data: Any
    values: dict[KeyPath, Mark] = field(default_factory=dict)
    keys: dict[KeyPath, Mark] = field(default_factory=dict)
    scalars: dict[KeyPath, str] = field(default_factory=dict)

    def locate(self, path: KeyPath, *, key: bool = False) -> Mark:
        """Position of the deepest node on ``path`` that exists (the key itself when ``key``)."""
        for end in range(len(path), -1, -1):
            prefix = tuple(path[:end])
            if key and prefix in self.keys:
                return self.keys[prefix]
            if prefix in self.values:
                return self.values[prefix]
        return Mark(1, 1)

    def error(self, path: KeyPath, code: str, message: str, *, key: bool = False) -> SpecError:
        """A SpecError located at ``path``."""
        mark = self.locate(path, key=key)
        return SpecError(self.path, mark.line, mark.col, code, message)


def dotted(path: KeyPath) -> str:
    """``('states', 'S1', 2, 'move')`` -> ``states.S1[2].move`` (the key path users see)."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<top>"


class _TooDeep(yaml.MarkedYAMLError):
    """Raised by the composer when nesting exceeds MAX_DEPTH."""


class _Loader(yaml.SafeLoader):
    """SafeLoader whose constructor we only use for scalars with standard tags, and whose composer
    refuses nesting deeper than MAX_DEPTH."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self.depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                raise _TooDeep(
                    problem=f"nesting deeper than {MAX_DEPTH} levels",
                    problem_mark=self.peek_event().start_mark,
                )
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


_Loader.add_implicit_resolver(_FLOAT, _EXPONENT_FLOAT, list("-+0123456789."))


def load_text(text: str | bytes, path: str | Path = "<string>") -> Document:
    """Parse YAML text into a :class:`Document`.

    Raises:
        SpecError: on anything but a single, well-formed YAML mapping of plain data.
    """
    path = str(path)
    if isinstance(text, bytes):
        if len(text) > MAX_BYTES:
            raise SpecError(path, 1, 1, "too-large", f"file is {len(text)} bytes; the limit is {MAX_BYTES}")
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as exc:
            line = text[: exc.start].count(b"\n") + 1
            raise SpecError(path, line, 1, "not-text", "file is not UTF-8 text (binary data?)") from None
    if "\x00" in text:
        line = text[: text.index("\x00")].count("\n") + 1
        raise SpecError(path, line, 1, "not-text", "file contains NUL bytes: not a YAML text file")
    if not text.strip() or all(not ln.strip() or ln.lstrip().startswith("#") for ln in text.splitlines()):
        raise SpecError(path, 1, 1, "empty-file", "file holds no YAML document (only blanks or comments)")
    control = yaml.reader.Reader.NON_PRINTABLE.search(text)
    if control:
        line, col = _position(text, control.start())
        raise SpecError(
            path,
            line,
            col,
            "not-text",
            f"control character {ord(control.group()):#06x} is not allowed in YAML text",
        )
    breaks = [i for i in map(text.find, _UNICODE_BREAKS) if i >= 0]
    if breaks:
        line, col = _position(text, min(breaks))
        char = text[min(breaks)]
        raise SpecError(
            path,
            line,
            col,
            "not-text",
            f"character U+{ord(char):04X} ({_UNICODE_BREAKS[char]}) is a line break to YAML but not to most "
            "editors; use a plain newline (or a space)",
        )
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
    except _TooDeep as exc:
        mark = exc.problem_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise SpecError(path, line, col, "too-deep", f"{exc.problem}; action files need a handful") from None
    except yaml.composer.ComposerError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        if "single document" in str(exc.context) or "single document" in str(exc.problem):
            raise SpecError(
                path,
                line,
                col,
                "multiple-documents",
                "file holds more than one YAML document ('---'); put one action per file",
            ) from None
        raise SpecError(path, line, col, "yaml-syntax", str(exc.problem)) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, col = (mark.line + 1, mark.column + 1) if mark else (1, 1)
        raise SpecError(path, line, col, "yaml-syntax", f"{exc.problem or exc.context}") from None
    except yaml.YAMLError as exc:
        raise SpecError(path, 1, 1, "yaml-syntax", str(exc)) from None
    finally:
        loader.dispose()
    if node is None:
        raise SpecError(path, 1, 1, "empty-file", "file holds no YAML document")
    doc = Document(path, None)
    builder = _Builder(doc, loader, text)
    doc.data = builder.build(node, ())
    if not isinstance(doc.data, dict):
        mark = _mark(node)
        kind = type(doc.data).__name__ if doc.data is not None else "null"
        raise SpecError(
            path,
            mark.line,
            mark.col,
            "not-a-mapping",
            f"the document must be a mapping of keys (name:, roles:, ...), not a {kind}",
        )
    return doc


def load_file(path: str | Path) -> Document:
    """Read and parse a YAML file.

    Raises:
        SpecError: unreadable file, or any problem :func:`load_text` reports.
    """
    p = Path(path)
    try:
        raw = p.read_bytes()
    except IsADirectoryError:
        raise SpecError(p, 1, 1, "unreadable", "is a directory, not a file") from None
    except OSError as exc:
        raise SpecError(p, 1, 1, "unreadable", exc.strerror or str(exc)) from None
    return load_text(raw, p)


def _mark(node: Node) -> Mark:
    return Mark(node.start_mark.line + 1, node.start_mark.column + 1)


def _tag_name(tag: str) -> str:
    """``tag:yaml.org,2002:int`` -> ``!!int``, as it is written."""
    return "!!" + tag.rsplit(":", 1)[1]


def _position(text: str, index: int) -> tuple[int, int]:
    """The 1-based line and column of ``text[index]``."""
    return text.count("\n", 0, index) + 1, index - (text.rfind("\n", 0, index) + 1) + 1


def _short_text(text: str) -> str:
    return repr(text) if len(text) <= 40 else repr(text[:37]) + "..."


class _Builder:
    """Turns composed nodes into plain data, recording positions and enforcing the safety rules."""

    def __init__(self, doc: Document, loader: _Loader, text: str) -> None:
        self.doc = doc
        self.loader = loader
        self.text = text
        self.count = 0
        # The collections being built right now: meeting one again means an alias loops back into itself.
        self.open: set[int] = set()

    def _fail(self, node: Node, code: str, message: str) -> SpecError:
        mark = _mark(node)
        return SpecError(self.doc.path, mark.line, mark.col, code, message)

    def build(self, node: Node, path: KeyPath) -> Any:
        self.count += 1
        if len(path) > MAX_DEPTH:
            # Aliases can nest already-nested nodes, so the expanded tree can be deeper than the text.
            raise self._fail(node, "too-deep", f"aliases expand to nesting deeper than {MAX_DEPTH} levels")
        if self.count > MAX_NODES:
            raise self._fail(
                node,
                "too-large",
                f"document expands to more than {MAX_NODES} nodes (an alias bomb?); refusing it",
            )
        self.doc.values.setdefault(path, _mark(node))
        if node.tag == _TIMESTAMP:
            raise self._fail(
                node, "bad-type", f"{node.value!r} reads as a date or time; quote it if it is text"
            )
        if node.tag not in _STANDARD_TAGS:
            raise self._fail(
                node,
                "unsafe-tag",
                f"tag {node.tag!r} is not allowed; only plain strings, numbers, booleans, null, "
                "lists and mappings are (nothing in an action file is ever executed)",
            )
        if node.tag not in _TAGS_OF[type(node)]:
            kind = {ScalarNode: "a scalar", SequenceNode: "a list", MappingNode: "a mapping"}[type(node)]
            raise self._fail(
                node,
                "bad-tag",
                f"tag {_tag_name(node.tag)} asks for {_TAG_WORDS[node.tag]}, but the value is {kind}",
            )
        if isinstance(node, ScalarNode):
            self.doc.scalars[path] = self.text[node.start_mark.index : node.end_mark.index]
            return self._scalar(node)
        if id(node) in self.open:
            raise self._fail(
                node,
                "recursive-alias",
                "an alias refers to a node that contains it: the value would be infinite",
            )
        self.open.add(id(node))
        try:
            if isinstance(node, SequenceNode):
                return [self.build(item, (*path, i)) for i, item in enumerate(node.value)]
            assert isinstance(node, MappingNode)
            return self._mapping(node, path)
        finally:
            self.open.discard(id(node))

    def _scalar(self, node: ScalarNode) -> Any:
        """The value of a scalar; a located error when its text is not of its tag's kind (``!!int x``,
        ``0b_``) or is an integer longer than any quantity."""
        if node.tag == _INT and sum(c.isdigit() for c in node.value) > MAX_DIGITS:
            raise self._too_long(node)
        try:
            value = self._construct(node)
        except (ValueError, IndexError, KeyError, TypeError, yaml.YAMLError):
            text = _short_text(node.value) if node.value else "empty"
            if self._explicit(node):
                raise self._fail(
                    node,
                    "bad-tag",
                    f"tag {_tag_name(node.tag)} asks for {_TAG_WORDS[node.tag]}, but the value is {text}; "
                    "fix the value or drop the tag",
                ) from None
            raise self._fail(
                node, "bad-number", f"{text} reads as a number but is none; quote it if it is text"
            ) from None
        if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > _MAX_BITS:
            raise self._too_long(node)
        return value

    def _construct(self, node: ScalarNode) -> Any:
        if node.tag == _NULL and node.value not in _NULL_TEXTS:
            # PyYAML's constructor takes any text for !!null; the others fail in their own ways.
            raise ValueError(node.value)
        return self.loader.construct_object(node, deep=False)

    def _too_long(self, node: ScalarNode) -> SpecError:
        return self._fail(
            node,
            "bad-number",
            f"integer {_short_text(node.value)} has more than {MAX_DIGITS} digits: longer than any quantity "
            "(and than Python reads)",
        )

    def _explicit(self, node: ScalarNode) -> bool:
        """The scalar's tag was written (``!!int x``), not read from its text (``0b_``)."""
        return node.tag != self.loader.resolve(ScalarNode, node.value, (node.style is None, False))

    def _mapping(self, node: MappingNode, path: KeyPath) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode) or key_node.tag not in _STANDARD_TAGS:
                raise self._fail(key_node, "bad-key", "mapping keys must be plain scalars")
            # Keys are taken as written: `on:` stays "on" rather than becoming YAML 1.1's True.
            key = str(key_node.value)
            if key in out:
                first = self.doc.keys[(*path, key)]
                raise self._fail(
                    key_node,
                    "duplicate-key",
                    f"key '{dotted((*path, key))}' appears twice (first at line {first.line})",
                )
            self.doc.keys[(*path, key)] = _mark(key_node)
            out[key] = self.build(value_node, (*path, key))
        return out
