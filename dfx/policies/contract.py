"""What a method must provide (README, "Add a method"), checked before any work.

A plugin whose preset lacks a key its builder reads, or whose policy cannot report its parameters, would
otherwise fail after its dataset was generated (a raw ``Missing key``) or after it trained (``no attribute
'model'``), leaving a run directory behind. Building the policy on the meta device (no memory, no data)
shows both at once.
"""

from __future__ import annotations

from omegaconf import DictConfig
from omegaconf.errors import OmegaConfBaseException

from dfx.errors import ConfigError
from dfx.methods import method
from dfx.policies.parameters import meta_policy

RECIPE = "README, 'Add a method', lists a method's contract"


def can_report_parameters(policy) -> bool:
    """``parameter_report()`` of its own (peers, plugins), or dfx's parts: ``.model.parameter_groups()`` and
    ``.encoder`` (what :func:`dfx.policies.parameters.parameter_report` reads)."""
    if callable(getattr(policy, "parameter_report", None)):
        return True
    return callable(getattr(getattr(policy, "model", None), "parameter_groups", None)) and hasattr(policy, "encoder")


def check_method_contract(cfg: DictConfig):
    """The policy of ``cfg`` built on the meta device, or a ConfigError naming the missing piece."""
    entry, preset = method(cfg.model.method), f"conf/model/{cfg.model.name}.yaml"
    try:
        policy = meta_policy(cfg)
    except OmegaConfBaseException as err:  # the builder read a key the composed config does not have
        key = getattr(err, "full_key", None) or str(err).splitlines()[0]
        raise ConfigError(f"model={cfg.model.name}: the builder of method {entry.name!r} reads {key}, which the "
                          f"composed config lacks: set it in {preset} (or on the command line; {RECIPE})") from None
    if not can_report_parameters(policy):
        raise ConfigError(f"model={cfg.model.name}: the policy of method {entry.name!r} ({type(policy).__name__}) "
                          "cannot report its parameters: give it parameter_report() returning at least "
                          "{'method', 'total'}, or a .model with parameter_groups() and an .encoder "
                          f"({RECIPE})")
    return policy
