"""``python -m dfx.diagnose``: a shim; the command lives in :mod:`dfx.cli.diagnose`."""

from dfx.cli.diagnose import main

if __name__ == "__main__":
    main()
