"""``python -m dfx.params``: a shim; the command lives in :mod:`dfx.cli.params`."""

from dfx.cli.params import main

if __name__ == "__main__":
    main()
