"""``python -m dfx.bench``: a shim; the command lives in :mod:`dfx.cli.bench`."""

from dfx.cli.bench import main

if __name__ == "__main__":
    main()
