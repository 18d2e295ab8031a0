"""``python -m dfx.generate``: a shim; the command lives in :mod:`dfx.cli.generate`."""

from dfx.cli.generate import main

if __name__ == "__main__":
    main()
