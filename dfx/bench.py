"""``python -m dfx.bench``: the command is :mod:`dfx.cli.bench` (the package root keeps each command's name)."""

from dfx.cli.bench import main

if __name__ == "__main__":
    main()
