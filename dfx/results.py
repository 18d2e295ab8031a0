"""``python -m dfx.results``: a shim; the command lives in :mod:`dfx.cli.results`."""

from dfx.cli.results import main

if __name__ == "__main__":
    main()
