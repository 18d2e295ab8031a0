"""Every method dfx trains, in one table: what reads ``model.method`` reads it here.

A method is one entry (this file), one module that builds it (``builder``) and one preset
(``conf/model/<name>.yaml`` with ``method: <name>``). The entry says how its NFE is counted, which
settings it reads, how tables and plots name it, and how many execution paths a memory estimate
counts. Nothing else dispatches on the method's name.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass

from dfx.errors import ConfigError


@dataclass(frozen=True)
class Method:
    name: str                       # model.method
    label: str                      # tables, plots, the bench
    builder: str                    # "module:function" building the policy from a composed config
    nfe_text: str                   # what an NFE is for this method (error messages, --help)
    fixed_nfes: tuple[int, ...] | None = None  # the NFE values it allows; None: any integer >= 1
    df_knobs: bool = False          # reads DF's table knobs (alpha, shared_layers, comm, order, source, ...)
    peer: bool = False              # a LeRobot policy (one network, counts its own parameters)
    paths: int = 1                  # execution paths whose activations a training step keeps (memory estimate)
    baseline: bool = False          # the flow-matching baseline DF is compared against (plots, twins)
    config: str | None = None       # "module:Class" of its policy config (dfx's own methods)

    def build(self, cfg):
        return _resolve(self.builder)(cfg)

    def config_class(self):
        if self.config is None:
            raise ConfigError(f"model.method={self.name!r} has no dfx policy config (a LeRobot peer carries its own)")
        return _resolve(self.config)


def _resolve(path: str):
    module, _, name = path.partition(":")
    return getattr(importlib.import_module(module), name)


METHODS = {
    m.name: m
    for m in (
        Method("df", "Discrete Forcing", "dfx.policies.factory:build_discrete_forcing",
               "1 or 2 (DF: 2 = discrete pass + refinement, 1 = the coarse pass alone)", fixed_nfes=(1, 2),
               df_knobs=True, paths=2, config="dfx.policies.configuration:DiscreteForcingConfig"),
        Method("fm", "flow matching", "dfx.policies.factory:build_flow_matching",
               "integers >= 1 (Euler steps of the flow-matching baseline)", baseline=True,
               config="dfx.policies.configuration:FlowMatchingConfig"),
        Method("diffusion", "Diffusion Policy (LeRobot)", "dfx.policies.factory:build_peer",
               "integers >= 1 (DDIM denoising steps of Diffusion Policy)", peer=True),
        Method("act", "ACT (LeRobot)", "dfx.policies.factory:build_peer",
               "1 (ACT predicts a chunk in one pass)", fixed_nfes=(1,), peer=True),
    )
}
PEERS = tuple(name for name, m in METHODS.items() if m.peer)


def method(name: str) -> Method:
    """The registry entry of ``model.method``, or a ConfigError listing the methods there are."""
    if name not in METHODS:
        raise ConfigError(f"model.method={name!r} must be one of {', '.join(repr(n) for n in METHODS)} "
                          "(dfx/methods.py lists every method)")
    return METHODS[name]
