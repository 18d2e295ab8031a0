"""OS file locks on the paths dfx writes (a dataset root, a run directory).

Two processes on one path would corrupt it (one deleting the other's half-written dataset, two
trainings interleaving one checkpoint and log). ``path_lock`` takes an exclusive ``flock`` on a
lock file: a second process either waits for the first (dataset generation: it then reuses the
finished dataset) or fails at once with a message naming the path and the holder's PID (training).
The OS releases the lock when its process dies, so a killed run never leaves a stale lock behind.
"""

from __future__ import annotations

import fcntl
import logging
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from dfx.errors import BusyError

log = logging.getLogger(__name__)


def _holder(lock_file: Path) -> str:
    try:
        return lock_file.read_text().strip() or "unknown"
    except OSError:
        return "unknown"


@contextmanager
def path_lock(lock_file: str | Path, what: str, wait: bool) -> Iterator[None]:
    """Hold an exclusive lock on ``lock_file`` (created if missing) for the ``with`` block."""
    lock_file = Path(lock_file)
    lock_file.parent.mkdir(parents=True, exist_ok=True)
    with open(lock_file, "a+") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _holder(lock_file)
            if not wait:
                raise BusyError(
                    f"{what} is in use by another process (pid {holder}; lock {lock_file}): wait for it to "
                    "finish, or stop it, before starting this one again"
                ) from None
            log.info("waiting for pid %s, which holds %s", holder, what)
            fcntl.flock(handle, fcntl.LOCK_EX)
        handle.seek(0)
        handle.truncate()
        handle.write(f"{os.getpid()}\n")
        handle.flush()
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
