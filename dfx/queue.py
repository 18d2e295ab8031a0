"""``python -m dfx.queue``: the command is :mod:`dfx.cli.queue` (the package root keeps each command's name)."""

from dfx.cli.queue import main

if __name__ == "__main__":
    main()
