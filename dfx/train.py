"""``python -m dfx.train``: the command is :mod:`dfx.cli.train` (the package root keeps each command's name)."""

from dfx.cli.train import main

if __name__ == "__main__":
    main()
