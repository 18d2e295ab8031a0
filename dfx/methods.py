"""Every method dfx trains, in one registry: what reads ``model.method`` reads it here.

A method is one entry, registered by the module that builds it, and one preset
(``conf/model/<name>.yaml`` with ``method: <name>``). The entry says how its NFE is counted, which
settings it reads, how tables and plots name it, which latencies the paper reports for it, and how many
execution paths a memory estimate counts; its builder, config class and NFE rule are the module's own
callables. Nothing else dispatches on the method's name.

This module is the bottom floor (it imports nothing of dfx but its errors): each method's module calls
:func:`register` at import (README, "Add a method"). dfx's own are the modules of ``dfx/policies/``
(Discrete Forcing in ``discrete_forcing.py``, the baseline in ``flow_matching.py``, LeRobot's peers in
``lerobot_peer.py``, the few-step field one module each), imported on the first lookup; a module outside
dfx is named in the ``DFX_PLUGINS`` environment variable (comma-separated modules, imported at a CLI's start).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field

from dfx.errors import ConfigError

POLICIES = "dfx.policies"  # the package whose modules register dfx's own methods


@dataclass(frozen=True)
class Method:
    name: str                       # model.method
    label: str                      # tables, plots
    builder: Callable               # builder(cfg) -> the policy, from a composed config
    nfe_text: str                   # what an NFE is for this method (error messages, --help)
    fixed_nfes: tuple[int, ...] | None = None  # the NFE values it allows; None: any integer >= 1
    own_nfes: tuple[int, ...] | None = None  # of those, the ones a sweep-wide baseline list ([10, 4, 2]) applies
    #                                         to (others keep their own); None: fixed_nfes
    nfe_rule: Callable | None = None  # nfe_rule(cfg, nfes) -> problem or None: NFE a configuration cannot run
    df_knobs: bool = False          # reads DF's table knobs (alpha, shared_layers, comm, order, source, ...)
    peer: bool = False              # a LeRobot policy (one network, counts its own parameters)
    paths: int = 1                  # execution paths whose activations a training step keeps (memory estimate)
    baseline: bool = False          # the flow-matching baseline DF is compared against (plots, twins)
    config: type | None = None      # its policy config class (a DiT expert of dfx's presets)
    short: str = ""                 # the bench's column (DF, FM); label if empty
    paper_ms: dict = field(default_factory=dict)  # {"action" | "e2e": {nfe: ms}}: the paper's Table 5 latency

    @property
    def dit(self) -> bool:
        """Built on dfx's DiT blocks from a preset with depth and dim (memory estimate, parameter table)."""
        return self.config is not None

    def nfe_problem(self, cfg, nfes: list[int]) -> str | None:
        """Why ``cfg`` (a run of this method) cannot be evaluated at ``nfes``, or None."""
        return self.nfe_rule(cfg, nfes) if self.nfe_rule else None

    def build(self, cfg):
        return self.builder(cfg)

    def config_class(self) -> type:
        if self.config is None:
            raise ConfigError(f"model.method={self.name!r} has no dfx policy config (it carries its own)")
        return self.config

    def origin(self) -> tuple[str, str]:
        """Where its builder is defined (a module imported again registers the same method, not a second)."""
        return self.builder.__module__, self.builder.__qualname__


METHODS: dict[str, Method] = {}


def register(entry: Method) -> Method:
    """Add a method (called by its own module at import); registering one name twice is refused."""
    held = METHODS.get(entry.name)
    if held is not None and held.origin() != entry.origin():
        raise ConfigError(f"model.method={entry.name!r} is registered twice ({held.origin()[0]} and "
                          f"{entry.origin()[0]})")
    METHODS[entry.name] = entry
    return entry


def load_plugins() -> None:
    """Import the modules named in ``DFX_PLUGINS`` (each registers its methods or simulators): every CLI does
    at start (``dfx.errors.report_errors``), so a plugin that fails, or registers a name dfx has, is one
    ``error:`` line naming it before any work, not a warning when a name is first looked up. dfx's own
    methods are registered first, so a plugin that takes one of their names is refused."""
    if os.environ.get("DFX_PLUGINS", "").strip():
        discover_all(POLICIES)
    for name in filter(None, (s.strip() for s in os.environ.get("DFX_PLUGINS", "").split(","))):
        try:
            importlib.import_module(name)
        except ConfigError as err:  # e.g. a name registered twice
            raise ConfigError(f"DFX_PLUGINS names {name!r}: {err}") from err
        except ImportError as err:
            raise ConfigError(f"DFX_PLUGINS names {name!r}, which cannot be imported ({err})") from err
        except Exception as err:  # noqa: BLE001 - any fault of a plugin's own code, named
            raise ConfigError(f"DFX_PLUGINS names {name!r}, whose import raised {type(err).__name__}: {err}") from err


def discover(name: str, package: str) -> None:
    """Import ``<package>.<name>`` if it exists (an in-tree method registers itself there), then the plugins."""
    if name.isidentifier() and importlib.util.find_spec(f"{package}.{name}") is not None:
        importlib.import_module(f"{package}.{name}")
    load_plugins()


def registered() -> dict[str, Method]:
    """Every method: dfx's own (each module of ``dfx/policies/`` imported once) and the plugins'."""
    discover_all(POLICIES)
    load_plugins()
    return METHODS


def method(name: str) -> Method:
    """The registry entry of ``model.method``, or a ConfigError listing the methods there are."""
    if name not in METHODS:
        registered()
    if name not in METHODS:
        raise ConfigError(f"model.method={name!r} must be one of {', '.join(repr(n) for n in METHODS)} "
                          "(add one: a module that calls dfx.methods.register, in dfx/policies/ or named in "
                          "DFX_PLUGINS, and a preset conf/model/<name>.yaml; README, 'Add a method')")
    return METHODS[name]


def discover_all(package: str) -> None:
    """Import every module of ``package`` (each registers what it defines); one that cannot be imported on
    this machine (an optional dependency missing) registers nothing and is skipped."""
    if package in _DISCOVERED:
        return
    spec = importlib.util.find_spec(package)
    for info in pkgutil.iter_modules(spec.submodule_search_locations or []):
        try:
            importlib.import_module(f"{package}.{info.name}")
        except ImportError as err:
            if (err.name or "").split(".")[0] == "dfx":
                raise  # dfx's own code is broken: say so, not "unknown method"
    _DISCOVERED.add(package)


_DISCOVERED: set[str] = set()


def proposed() -> Method:
    """Discrete Forcing: the method the tables compare against its baseline."""
    return method("df")


def baseline() -> Method:
    return next(m for m in registered().values() if m.baseline)


def peers() -> tuple[str, ...]:
    """The LeRobot policies among the methods."""
    return tuple(name for name, m in registered().items() if m.peer)


def short_label(name: str) -> str:
    entry = method(name)
    return entry.short or entry.label


def paper_latency(kind: str) -> dict[str, dict[int, float]]:
    """The paper's Table 5 latency (``action`` or ``e2e``, P50 ms) as ``{method: {nfe: ms}}``."""
    return {name: m.paper_ms[kind] for name, m in registered().items() if kind in m.paper_ms}
