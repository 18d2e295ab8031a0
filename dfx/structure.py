"""``python -m dfx.structure``: the command is :mod:`dfx.cli.structure` (the package root keeps each command's name)."""

from dfx.cli.structure import main

if __name__ == "__main__":
    main()
