"""``python -m dfx.queue``: a shim; the command lives in :mod:`dfx.cli.queue`."""

from dfx.cli.queue import main

if __name__ == "__main__":
    main()
