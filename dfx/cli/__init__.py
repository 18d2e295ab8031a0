"""The command-line entry points, one module per command (``python -m dfx.<name>`` runs ``dfx/<name>.py``,
a shim that calls ``dfx.cli.<name>.main``). Commands parse their arguments before they import the heavy library
(torch, Lightning), so ``--help`` and a bad argument answer at once; library code never imports a command.

``compose`` is their shared start: ``conf/<name>.yaml`` composed with the command line's overrides.
"""
