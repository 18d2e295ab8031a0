"""``python -m dfx.provenance``: a shim; the command lives in :mod:`dfx.cli.provenance`."""

from dfx.cli.provenance import main

if __name__ == "__main__":
    main()
