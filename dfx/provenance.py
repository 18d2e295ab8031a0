"""``python -m dfx.provenance``: the command is :mod:`dfx.cli.provenance` (the package root keeps each command's name)."""

from dfx.cli.provenance import main

if __name__ == "__main__":
    main()
