"""Config helpers shared by every entry point: Hydra resolvers and validation with clear messages."""

from __future__ import annotations

import hashlib
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from dfx.atomic import check_creatable
from dfx.envs.adapter import adapter, single_task_help, single_task_suites
from dfx.errors import ConfigError, is_int, require
from dfx.eval.latency import DEFAULT_MODE, check_mode, parse
from dfx.methods import method
from dfx.models.vlm_config import check_vlm_config
from dfx.policies.configuration import MODEL_DEFAULTS, TABLE_KNOBS, model_defaults, policy_config

PROJECT_DIR = str(Path(__file__).resolve().parent.parent)
CONF_DIR = str(Path(PROJECT_DIR) / "conf")


__all__ = ["ConfigError", "CONF_DIR", "PROJECT_DIR", "checked_nfes", "validate_train_config"]


def run_name(override_dirname: str) -> str:
    """Directory name for a run's overrides: never empty (an empty name would make the sweep
    subdir absolute), never nested (values with '/' are flattened), never too long for a filesystem."""
    name = override_dirname.replace("/", "_") or "default"
    if len(name) > 200:
        name = name[:180] + "-" + hashlib.sha1(name.encode()).hexdigest()[:12]
    return name


PATH_KEYS = ("ckpt", "baseline", "baseline_ckpt", "out", "root", "data.root", "run", "sweep")


def quote_paths(argv: list[str]) -> list[str]:
    """Quote path values for Hydra's override parser: sweep run directories contain '=' and ','
    (``outputs/sweeps/main/model=df_small,task=mt10/seed=0``), which would otherwise not parse."""
    quoted = []
    for arg in argv:
        key, sep, value = arg.partition("=")
        if sep and key in PATH_KEYS and value and value[0] not in "'\"" and any(c in value for c in "=,"):
            arg = f"{key}='{value}'"
        quoted.append(arg)
    return quoted


def compose_config(config_name: str, overrides: list[str], config_dir: str = CONF_DIR) -> DictConfig:
    """``<config_dir>/<config_name>.yaml`` (``conf/`` by default) composed with ``overrides`` (path
    values quoted for Hydra)."""
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=config_dir, version_base="1.3"):
        return compose(config_name=config_name, overrides=quote_paths(list(overrides)))


def compose_sweep(sweep_name: str, overrides: list[str]) -> DictConfig:
    """One run's config of ``sweeps/<sweep_name>.yaml`` (what ``dfx.train --config-dir sweeps
    --config-name <sweep_name> <overrides>`` would train), composed without running it."""
    searchpath = f"hydra.searchpath=[file://{CONF_DIR}]"  # the sweep's `- train` and groups live in conf/
    return compose_config(sweep_name, [searchpath, *overrides], config_dir=f"{PROJECT_DIR}/sweeps")


def config_groups() -> str:
    """``group: option, ...`` for ``--help``: the choosable options only (``_*`` files are shared parts)."""
    lines = []
    for group in sorted(p for p in Path(CONF_DIR).iterdir() if p.is_dir()):
        options = sorted(f.stem for f in group.glob("*.yaml") if not f.stem.startswith("_"))
        if group.name == "task":
            options += single_task_help()
        lines.append(f"{group.name}: {', '.join(options)}")
    return "\n".join(lines)


def register_resolvers() -> None:
    if not OmegaConf.has_resolver("dfx_config_groups"):
        OmegaConf.register_new_resolver("dfx_config_groups", config_groups)
    if not OmegaConf.has_resolver("dfx_run_name"):
        OmegaConf.register_new_resolver("dfx_run_name", run_name)
    if not OmegaConf.has_resolver("dfx_project_dir"):
        OmegaConf.register_new_resolver("dfx_project_dir", lambda: PROJECT_DIR)


def register_model_defaults(classes: dict[str, type] | None = None) -> None:
    """``conf/model/_df_defaults`` and ``_fm_defaults``: the policy configs' defaults, the base of every preset."""
    from hydra.core.config_store import ConfigStore

    for name, cls in (classes or MODEL_DEFAULTS).items():
        ConfigStore.instance().store(group="model", name=name, node=model_defaults(cls))


def register_single_tasks() -> None:
    """``task=<any task a simulator offers alone>`` (e.g. ``task=reach-wall-v3``): a one-task suite per name."""
    from hydra.core.config_store import ConfigStore

    cs = ConfigStore.instance()
    for name, node in single_task_suites().items():
        cs.store(group="task", name=name, node=node)


register_resolvers()
register_single_tasks()
register_model_defaults()


def to_plain(value):
    """An OmegaConf node (e.g. an ``eval.latency`` mapping) as plain Python values; others unchanged."""
    return OmegaConf.to_container(value, resolve=True) if OmegaConf.is_config(value) else value


def _choice(cfg, group: str) -> str:
    """The option the user chose for ``group`` (Hydra's runtime choices), else the node's own name."""
    choice = OmegaConf.select(cfg, f"hydra.runtime.choices.{group}", default=None)
    if choice is None:
        try:
            from hydra.core.hydra_config import HydraConfig

            choice = HydraConfig.get().runtime.choices[group]
        except Exception:  # noqa: BLE001 - outside a Hydra run (compose API): fall back
            choice = cfg[group].get("name", "?")
    return choice


def checked_nfes(nfe, method_name: str, key: str = "eval.nfe", cfg: DictConfig | None = None) -> list[int] | None:
    """The NFE settings ``nfe`` asks for (None = the method's default), or a ConfigError naming ``key``.

    What an NFE may be is the method's (``dfx.methods``): the baseline any number of Euler steps, DF any
    number for its d2c order (DF@k: k − 1 Euler steps of the continuous branch after the discrete pass).
    With the run's ``cfg``, the method's ``nfe_rule`` refuses what that configuration cannot run or never
    trained for (DF's d2d and c2c: 1 or 2 passes; a shortcut model: step sizes off its trained grid)."""
    if nfe is None:
        return None
    values = [nfe] if is_int(nfe) else list(nfe) if not isinstance(nfe, (str, float, bool)) else None
    entry = method(method_name)
    allowed = entry.nfe_text
    one_of = entry.fixed_nfes if entry else None
    require(
        values is not None and all(is_int(v) for v in values),
        f"{key}={nfe!r} must be a number or a list of numbers: {allowed}",
    )
    require(len(values) > 0, f"{key}=[] is empty: give at least one NFE setting, {allowed}")
    bad = [v for v in values if (v not in one_of if one_of else v < 1)]
    require(not bad, f"{key}={list(values)} has {bad}: method {method_name} allows {allowed}")
    problem = entry.nfe_problem(cfg, [int(v) for v in values]) if cfg is not None else None
    require(problem is None, f"{key}={list(values)} has {problem}")
    return [int(v) for v in values]


def validate_train_config(cfg: DictConfig) -> None:
    """Fail before any data or model work, naming the key, the value and the allowed range."""
    m = cfg.model
    entry = method(m.method) if "method" in m else None
    require(
        entry is not None and "name" in m and not str(m.name).startswith("_")
        and (not entry.dit or all(k in m for k in ("depth", "dim"))),
        f"model={_choice(cfg, 'model')} is not a model preset (files starting with '_' are shared parts of "
        "presets): choose one of the model options `python -m dfx.train --help` lists, e.g. model=df_small",
    )
    if not entry.dit and not entry.peer:  # a registered method with its own config: it checks its own keys
        validate_run_settings(cfg)
        return
    if entry.peer:
        require(m.task_signal in ("onehot", "none"), f"model.task_signal={m.task_signal!r} must be onehot or none")
        require(
            cfg.task.get("agent_state_dim") is not None and 0 < cfg.task.agent_state_dim < cfg.task.state_dim,
            f"task={cfg.task.name} needs task.agent_state_dim in 1..{cfg.task.state_dim - 1}: LeRobot peers split "
            "the state into observation.state (the robot) and observation.environment_state (the rest)",
        )
        validate_run_settings(cfg)
        return

    if entry.df_knobs:
        checked_number(cfg, "alpha")  # a number; its range [0, 1] is checked with the policy config
        if not is_int(cfg.get("shared_layers")):  # its range (0..depth) is checked with the policy config
            checked_number(cfg, "shared_layers", integer=True, low=0)
    policy_config(cfg)  # every DF / baseline setting, checked where it is defined
    validate_run_settings(cfg)
    if m.encoder.get("type") == "vlm":
        check_vlm_config(m.encoder)


def checked_number(cfg: DictConfig, key: str, integer: bool = False, low=None, high=None, low_open=False):
    """The value at ``key`` if it is a number (an integer with ``integer``) within [low, high] (low
    excluded with ``low_open``), else a ConfigError naming the key, the value and the range."""
    value = OmegaConf.select(cfg, key, default=None)
    kind = "an integer" if integer else "a number"
    bounds = []
    if low is not None:
        bounds.append(f"{'>' if low_open else '>='} {low}")
    if high is not None:
        bounds.append(f"<= {high}")
    wanted = f"{kind}{' ' + ' and '.join(bounds) if bounds else ''}"
    ok = is_int(value) if integer else (isinstance(value, (int, float)) and not isinstance(value, bool))
    if ok and low is not None:
        ok = value > low if low_open else value >= low
    if ok and high is not None:
        ok = value <= high
    require(ok, f"{key}={value!r} must be {wanted}")
    return value


def validate_run_settings(cfg: DictConfig) -> None:
    """Data, trainer, optimizer and evaluation keys every model shares."""
    m = cfg.model
    checked_number(cfg, "seed", integer=True, low=0, high=2**32 - 1)
    checked_number(cfg, "data.horizon", integer=True, low=1)
    checked_number(cfg, "data.batch_size", integer=True, low=1)
    checked_number(cfg, "data.val_fraction", low=0.0)
    require(cfg.data.val_fraction < 1.0, f"data.val_fraction={cfg.data.val_fraction!r} must be in [0, 1)")
    checked_number(cfg, "trainer.max_steps", integer=True, low=1)
    for key in ("model.lr", "optim.optimizer.lr"):
        checked_number(cfg, key, low=0, low_open=True)
    checked_number(cfg, "optim.min_lr", low=0)
    checked_number(cfg, "optim.warmup_steps", integer=True, low=0)
    checked_number(cfg, "optim.optimizer.weight_decay", low=0)

    for key in ("paths.data_dir", "paths.output_dir"):
        if OmegaConf.select(cfg, key, default=None):
            check_creatable(OmegaConf.select(cfg, key), key)
    fused = cfg.optim.get("fused", "auto")
    require(fused is True or fused is False or fused == "auto", f"optim.fused={fused!r} must be true, false or auto")
    ev = cfg.eval
    require(
        is_int(ev.episodes_per_task) and ev.episodes_per_task >= 0,
        f"eval.episodes_per_task={ev.episodes_per_task!r} must be an integer >= 0 (0 = train without evaluating)",
    )
    env = cfg.task.get("env")
    if env not in (None, "synthetic") and ev.episodes_per_task > 0:  # a simulator with fewer initial states says so now
        adapter(env).episode_seed(cfg.task.tasks[0], "eval", ev.episodes_per_task - 1)
    require(
        is_int(ev.batch_size) and ev.batch_size >= 1, f"eval.batch_size={ev.batch_size!r} must be an integer >= 1"
    )
    nfes = checked_nfes(ev.nfe, m.method, cfg=cfg) or []

    check_mode(ev.get("latency_mode", DEFAULT_MODE), ev.get("control_hz"))
    for n in nfes:  # eval.latency must be chargeable at every NFE evaluated
        parse(to_plain(ev.get("latency")), m.method, n)


# DF's table knobs: the top-level keys they are read from (order, source, comm: groups) and the named variants
DF_ONLY = tuple(path.split(".")[0] for path in TABLE_KNOBS.values()) + ("variant",)


def override_key(override: str) -> str:
    return override.split("=", 1)[0].lstrip("~+")


def check_overrides(cfg: DictConfig, overrides: list[str]) -> None:
    """Every setting on the command line is read by something: a ``+key`` adds a key no part of dfx
    reads, and DF's own knobs mean nothing to a baseline or a LeRobot peer (they would only rename its
    run directory)."""
    import difflib

    leaves: dict[str, str] = {}
    for path in flat_keys(OmegaConf.to_container(cfg, resolve=False)):
        leaves.setdefault(path.rsplit(".", 1)[-1], path)
    for override in overrides:
        key = override_key(override)
        if override.startswith("+") and not override.startswith("++"):
            name = key.rsplit(".", 1)[-1]
            close = difflib.get_close_matches(name, [k for k in leaves if leaves[k] != key], n=2, cutoff=0.6)
            hint = f" (did you mean {' or '.join(leaves[c] for c in close)}?)" if close else ""
            raise ConfigError(
                f"{override}: no part of dfx reads {key!r}{hint}; `python -m dfx.train --help` lists every key"
            )
        top = key.split(".", 1)[0]
        require(
            method(cfg.model.method).df_knobs or top not in DF_ONLY,
            f"{override} is a Discrete Forcing setting, but model={cfg.model.name} ({cfg.model.method}) does "
            f"not read it: drop it, or train a DF preset (model=df_small)",
        )


def flat_keys(node, prefix: str = "") -> list[str]:
    if isinstance(node, dict):
        return [k for key, value in node.items() if key != "hydra" for k in flat_keys(value, f"{prefix}{key}.")]
    return [prefix.rstrip(".")]
