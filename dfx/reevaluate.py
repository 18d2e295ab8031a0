"""``python -m dfx.reevaluate``: the command is :mod:`dfx.cli.reevaluate` (the package root keeps each command's name)."""

from dfx.cli.reevaluate import main

if __name__ == "__main__":
    main()
