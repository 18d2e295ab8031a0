"""``python -m dfx.aggregate``: a shim; the command lives in :mod:`dfx.cli.aggregate`."""

from dfx.cli.aggregate import main

if __name__ == "__main__":
    main()
