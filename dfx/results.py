"""``python -m dfx.results``: the command is :mod:`dfx.cli.results` (the package root keeps each command's name)."""

from dfx.cli.results import main

if __name__ == "__main__":
    main()
