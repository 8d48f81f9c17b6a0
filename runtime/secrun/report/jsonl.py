"""A JSON Lines file that is valid after a kill: every record is one whole line, written to the OS at once.

Nothing waits in a buffer, so a process killed at any moment leaves the lines it had written, each whole.
A write that fails (a full disk, an I/O error) takes back what it wrote of its line, so the file still
ends on a whole line, and raises the error the owner names (a trace's, a batch's).
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from secrun.exceptions import SecrunError

__all__ = ("JsonLines",)


class JsonLines:
    """An open JSONL file (truncated on opening), one whole line per :meth:`write`.

    Use as a context manager, or call :meth:`close`.
    """

    def __init__(self, path: str | Path, error: Callable[[OSError], SecrunError]) -> None:
        """Opens ``path``.

        Args:
            path: the file; its folder must exist.
            error: the error to raise for an OSError in opening or writing (its message names the file).

        Raises:
            SecrunError: ``error`` of the OSError, when the file cannot be opened.
        """
        self.path = Path(path)
        self._error = error
        try:
            # Unbuffered: each line is one write to the OS, so a kill never leaves half of it in a buffer.
            self._file: IO[bytes] = self.path.open("wb", buffering=0)
        except OSError as err:
            raise error(err) from err
        self._size = 0
        self.lines = 0

    def write(self, record: dict[str, Any]) -> None:
        """Writes ``record`` (JSON-ready) as one whole line.

        Raises:
            SecrunError: the write failed; the file is cut back to its last whole line.
        """
        line = (json.dumps(record, separators=(",", ":")) + "\n").encode("utf-8")
        written = 0
        try:
            while written < len(line):
                count = self._file.write(line[written:])
                if not count:  # a file that takes nothing more would loop here forever
                    raise OSError(errno.EIO, os.strerror(errno.EIO))
                written += count
        except OSError as err:
            with contextlib.suppress(OSError):  # a device or a pipe cannot be cut back; a file can
                self._file.truncate(self._size)
            raise self._error(err) from err
        self._size += len(line)
        self.lines += 1

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()

    def __enter__(self) -> JsonLines:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
