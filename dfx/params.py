"""``python -m dfx.params``: the command is :mod:`dfx.cli.params` (the package root keeps each command's name)."""

from dfx.cli.params import main

if __name__ == "__main__":
    main()
