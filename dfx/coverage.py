"""``python -m dfx.coverage``: the command is :mod:`dfx.cli.coverage` (the package root keeps each command's name)."""

from dfx.cli.coverage import main

if __name__ == "__main__":
    main()
