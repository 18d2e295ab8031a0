"""``python -m dfx.structure``: a shim; the command lives in :mod:`dfx.cli.structure`."""

from dfx.cli.structure import main

if __name__ == "__main__":
    main()
