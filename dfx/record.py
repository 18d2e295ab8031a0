"""``python -m dfx.record``: a shim; the command lives in :mod:`dfx.cli.record`."""

from dfx.cli.record import main

if __name__ == "__main__":
    main()
