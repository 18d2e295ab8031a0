"""``python -m dfx.evaluate``: a shim; the command lives in :mod:`dfx.cli.evaluate`."""

from dfx.cli.evaluate import main

if __name__ == "__main__":
    main()
