"""``python -m dfx.record``: the command is :mod:`dfx.cli.record` (the package root keeps each command's name)."""

from dfx.cli.record import main

if __name__ == "__main__":
    main()
