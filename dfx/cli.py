"""The shared start of the compose-API command-line tools (generate, evaluate, params, structure)."""

from __future__ import annotations

import sys

from omegaconf import DictConfig, OmegaConf

from dfx.config import CONF_DIR, quote_paths


def compose_cli(config_name: str, argv: list[str] | None = None) -> DictConfig:
    """``conf/<config_name>.yaml`` with the command line's overrides (path values quoted for Hydra).

    ``--cfg job`` prints the composed config and exits, as it does for ``dfx.train``.
    """
    from hydra import compose, initialize_config_dir

    args = list(sys.argv[1:] if argv is None else argv)
    show = "--cfg" in args
    if show:
        i = args.index("--cfg")
        del args[i : i + 2]
    with initialize_config_dir(config_dir=CONF_DIR, version_base="1.3"):
        cfg = compose(config_name=config_name, overrides=quote_paths(args))
    if show:
        print(OmegaConf.to_yaml(cfg), end="")
        raise SystemExit(0)
    return cfg
