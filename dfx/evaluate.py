"""``python -m dfx.evaluate``: the command is :mod:`dfx.cli.evaluate` (the package root keeps each command's name)."""

from dfx.cli.evaluate import main

if __name__ == "__main__":
    main()
