"""Files that are either wholly written or not there: write to a temporary name, then rename.

A record dfx writes (a results file, metrics.json, ``done``) is read by tables; a process killed
half-way (Ctrl-C, out of memory, a full disk) must never leave half a file under the real name.
``os.replace`` within one folder is atomic on POSIX.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

from dfx.errors import ConfigError


def write_text(path: str | Path, text: str) -> Path:
    return write_bytes(path, text.encode())


def write_bytes(path: str | Path, data: bytes) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def write_json(path: str | Path, data, **kwargs) -> Path:
    return write_text(path, json.dumps(data, **{"indent": 2, **kwargs}))


def check_writable(folder: str | Path, what: str) -> None:
    """Fail now, not after an hour of work, when ``folder`` (created if missing) cannot take a file."""
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".write-check.")
        os.close(fd)
        os.unlink(tmp)
    except OSError as err:
        raise ConfigError(
            f"{what} cannot be written ({folder}: {err.strerror or err}): make it writable, or choose another place"
        ) from None


def check_creatable(path: str | Path, what: str) -> None:
    """Fail before any work when ``path`` (a folder dfx will create or write into) cannot be: its nearest
    existing ancestor must be a writable folder."""
    probe = Path(path).absolute()
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir() or not os.access(probe, os.W_OK | os.X_OK):
        why = "is not a folder" if not probe.is_dir() else "is not writable"
        raise ConfigError(f"{what}={path} cannot be created: {probe} {why}; choose a writable folder")
