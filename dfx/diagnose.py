"""``python -m dfx.diagnose``: the command is :mod:`dfx.cli.diagnose` (the package root keeps each command's name)."""

from dfx.cli.diagnose import main

if __name__ == "__main__":
    main()
