"""``python -m dfx.generate``: the command is :mod:`dfx.cli.generate` (the package root keeps each command's name)."""

from dfx.cli.generate import main

if __name__ == "__main__":
    main()
