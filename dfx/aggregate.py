"""``python -m dfx.aggregate``: the command is :mod:`dfx.cli.aggregate` (the package root keeps each command's name)."""

from dfx.cli.aggregate import main

if __name__ == "__main__":
    main()
