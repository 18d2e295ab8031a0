"""``python -m dfx.coverage``: a shim; the command lives in :mod:`dfx.cli.coverage`."""

from dfx.cli.coverage import main

if __name__ == "__main__":
    main()
