"""Errors a user can fix, and how the command-line tools report them.

Every such error subclasses :class:`DfxError` and says what was wrong and how to fix it; the CLIs
print that message alone on stderr and exit with status 1 (``HYDRA_FULL_ERROR=1`` shows the
traceback too). Anything else is a bug and keeps its traceback.
"""

from __future__ import annotations

import functools
import os
import signal
import sys


class DfxError(Exception):
    """An error whose message names what was wrong and how to fix it."""


class ConfigError(DfxError, ValueError):
    """An invalid configuration value; the message names the key, the value and what is allowed."""


def require(ok: bool, message: str) -> None:
    """Raise ConfigError(message) unless ``ok``: config checks read as a list of requirements."""
    if not ok:
        raise ConfigError(message)


def is_int(value) -> bool:
    """An integer that is not a bool (YAML's true/false would pass ``isinstance(v, int)``)."""
    return isinstance(value, int) and not isinstance(value, bool)


class CheckpointError(DfxError, RuntimeError):
    """A checkpoint that is missing, unreadable, not dfx's, or does not fit its config."""


class BusyError(DfxError):
    """Another process holds the lock of a dataset root or a run directory."""


def full_errors() -> bool:
    return os.environ.get("HYDRA_FULL_ERROR") == "1"


def is_user_error(err: BaseException) -> bool:
    """dfx's own clear errors, and Hydra's composition errors (a bad override, an unknown option)."""
    from hydra.errors import HydraException

    return isinstance(err, (DfxError, HydraException))


def exiting() -> None:
    """The command process is about to exit with its status: a Ctrl-C now, during the interpreter's shutdown,
    would replace that status with "killed by SIGINT" (-2). Only in a command's own process (``python -m
    dfx.<name>``), never where a command runs inside another program (tests call ``main`` in process)."""
    main = sys.modules.get("__main__")
    if (getattr(getattr(main, "__spec__", None), "name", None) or "").startswith("dfx."):
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def report_errors(func):
    """Decorate a CLI entry point: a :class:`DfxError` becomes one line on stderr and exit status 1."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            from dfx.methods import load_plugins

            load_plugins()  # every module DFX_PLUGINS names, before the registry is read (README)
            return func(*args, **kwargs)
        except KeyboardInterrupt:
            # results files are written whole (dfx.atomic) and checkpoints by Lightning: nothing is half-written
            print("interrupted: nothing partial was written; run the same command again to start over "
                  "(training resumes from its last checkpoint)", file=sys.stderr, flush=True)
            exiting()
            raise SystemExit(130) from None
        except Exception as err:
            if full_errors() or not is_user_error(err):
                raise
            print(f"error: {err}", file=sys.stderr, flush=True)
            exiting()
            raise SystemExit(1) from None

    return wrapper
