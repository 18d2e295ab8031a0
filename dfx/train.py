"""``python -m dfx.train``: a shim; the command lives in :mod:`dfx.cli.train`."""

from dfx.cli.train import main

if __name__ == "__main__":
    main()
