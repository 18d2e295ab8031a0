"""dfx: Discrete Forcing experiments (README.md)."""

import sys


def _interrupted_at_start_up(kind, value, traceback):
    """Ctrl-C before a command's own error handling runs (``dfx.errors.report_errors``), e.g. while torch or
    MuJoCo are first imported: one line and exit status 130, as later on, instead of an import traceback."""
    if issubclass(kind, KeyboardInterrupt):
        import os

        print("interrupted: nothing was written; run the same command again", file=sys.stderr, flush=True)
        os._exit(130)  # at start-up nothing is open that needs closing
    _previous_hook(kind, value, traceback)


_previous_hook = sys.excepthook
if sys.excepthook is sys.__excepthook__:  # leave an interactive or test runner's own hook alone
    sys.excepthook = _interrupted_at_start_up
