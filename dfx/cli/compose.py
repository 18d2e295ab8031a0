"""The shared start of the compose-API commands (generate, evaluate, params, structure, bench, reevaluate,
diagnose): one place composes ``conf/<name>.yaml`` with overrides (``dfx.train`` is ``@hydra.main``)."""

from __future__ import annotations

import sys

from omegaconf import DictConfig, OmegaConf

from dfx.config import CONF_DIR, compose_config, compose_sweep  # noqa: F401 - compose_sweep re-exported
from dfx.errors import ConfigError


def compose_cli(config_name: str, argv: list[str] | None = None) -> DictConfig:
    """``conf/<config_name>.yaml`` with the command line's overrides (path values quoted for Hydra).

    ``--cfg job`` prints the composed config and exits, as it does for ``dfx.train``.
    """
    args = list(sys.argv[1:] if argv is None else argv)
    if "--help" in args or "-h" in args:
        print(help_text(config_name))
        raise SystemExit(0)
    show = "--cfg" in args
    if show:
        i = args.index("--cfg")
        del args[i : i + 2]
    cfg = compose_config(config_name, args)
    refuse_added_keys(args, config_name)
    missing = sorted(OmegaConf.missing_keys(cfg))
    if missing:

        raise ConfigError(
            f"{', '.join(missing)} {'is' if len(missing) == 1 else 'are'} required: python -m dfx.{config_name} "
            + " ".join(f"{k}=..." for k in missing) + f" (python -m dfx.{config_name} --help lists every option)"
        )
    if show:
        print(OmegaConf.to_yaml(cfg), end="")
        raise SystemExit(0)
    return cfg


def help_text(config_name: str) -> str:
    """The CLI's own docstring, then its options: ``conf/<config_name>.yaml``, whose comments explain each."""
    from pathlib import Path

    # the command's module (``python -m dfx.<name>`` runs a shim whose own docstring only points there)
    command = sys.modules.get(f"dfx.cli.{config_name}") or sys.modules.get("__main__")
    doc = (getattr(command, "__doc__", None) or "").strip()
    options = (Path(CONF_DIR) / f"{config_name}.yaml").read_text().strip()
    return (f"{doc}\n\n== Options (key=value on the command line; conf/{config_name}.yaml) ==\n\n{options}\n\n"
            "--cfg job prints the composed configuration; HYDRA_FULL_ERROR=1 shows tracebacks")


def refuse_added_keys(args: list[str], config_name: str) -> None:
    """A ``+key=value`` whose top-level key ``conf/<config_name>.yaml`` does not have adds a setting nothing
    reads (``+nfee=1``): refused, naming the nearest keys. (Inside a mapping it has, e.g. ``+calls_nfe.x``, a
    new entry is read.)"""
    import difflib

    added = [a for a in args if a.startswith("+") and not a.startswith("++") and "=" in a]
    if not added:
        return
    base = compose_config(config_name, [a for a in args if a not in added])  # what the config itself has
    known = [k for k in base if k != "hydra"]
    for arg in added:
        top = arg[1:].split("=", 1)[0].split(".", 1)[0]
        if top not in known:
            close = difflib.get_close_matches(top, known, n=2, cutoff=0.6)
            hint = f" (did you mean {' or '.join(close)}?)" if close else ""
            raise ConfigError(f"{arg}: python -m dfx.{config_name} reads no {top!r}{hint}; "
                              f"`python -m dfx.{config_name} --help` lists every option")
