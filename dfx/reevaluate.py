"""``python -m dfx.reevaluate``: a shim; the command lives in :mod:`dfx.cli.reevaluate`."""

from dfx.cli.reevaluate import main

if __name__ == "__main__":
    main()
