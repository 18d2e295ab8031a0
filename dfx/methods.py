"""Every method dfx trains, in one table: what reads ``model.method`` reads it here.

A method is one entry, one module that builds it (``builder``) and one preset
(``conf/model/<name>.yaml`` with ``method: <name>``). The entry says how its NFE is counted, which
settings it reads, how tables and plots name it, which latencies the paper reports for it, and how many
execution paths a memory estimate counts. Nothing else dispatches on the method's name.

dfx's own methods are listed below. A new one registers itself (README, "Add a method"): a module
``dfx/policies/<name>.py`` that calls :func:`register` is found by its name; a module outside dfx is
named in the ``DFX_PLUGINS`` environment variable (comma-separated modules, imported on first lookup).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
from dataclasses import dataclass, field

from dfx.errors import ConfigError


@dataclass(frozen=True)
class Method:
    name: str                       # model.method
    label: str                      # tables, plots
    builder: str                    # "module:function" building the policy from a composed config
    nfe_text: str                   # what an NFE is for this method (error messages, --help)
    fixed_nfes: tuple[int, ...] | None = None  # the NFE values it allows; None: any integer >= 1
    own_nfes: tuple[int, ...] | None = None  # of those, the ones a sweep-wide baseline list ([10, 4, 2]) applies
    #                                         to (others keep their own); None: fixed_nfes
    nfe_rule: str | None = None     # "module:function(cfg, nfes) -> problem or None": NFE a configuration cannot run
    df_knobs: bool = False          # reads DF's table knobs (alpha, shared_layers, comm, order, source, ...)
    peer: bool = False              # a LeRobot policy (one network, counts its own parameters)
    paths: int = 1                  # execution paths whose activations a training step keeps (memory estimate)
    baseline: bool = False          # the flow-matching baseline DF is compared against (plots, twins)
    config: str | None = None       # "module:Class" of its policy config (a DiT expert of dfx's presets)
    short: str = ""                 # the bench's column (DF, FM); label if empty
    paper_ms: dict = field(default_factory=dict)  # {"action" | "e2e": {nfe: ms}}: the paper's Table 5 latency

    @property
    def dit(self) -> bool:
        """Built on dfx's DiT blocks from a preset with depth and dim (memory estimate, parameter table)."""
        return self.config is not None

    def nfe_problem(self, cfg, nfes: list[int]) -> str | None:
        """Why ``cfg`` (a run of this method) cannot be evaluated at ``nfes``, or None."""
        return _resolve(self.nfe_rule)(cfg, nfes) if self.nfe_rule else None

    def build(self, cfg):
        return _resolve(self.builder)(cfg)

    def config_class(self):
        if self.config is None:
            raise ConfigError(f"model.method={self.name!r} has no dfx policy config (it carries its own)")
        return _resolve(self.config)


def _resolve(path: str):
    module, _, name = path.partition(":")
    return getattr(importlib.import_module(module), name)


METHODS: dict[str, Method] = {
    m.name: m
    for m in (
        Method("df", "Discrete Forcing", "dfx.policies.factory:build_discrete_forcing",
               "integers >= 1 (DF: 2 = discrete pass + one continuous step, 1 = the discrete pass alone, "
               "k = discrete pass + k - 1 Euler steps of the continuous branch; d2d and c2c: 1 or 2)",
               own_nfes=(1, 2), nfe_rule="dfx.policies.discrete_forcing:unreachable_nfes",
               df_knobs=True, paths=2, config="dfx.policies.configuration:DiscreteForcingConfig", short="DF",
               paper_ms={"action": {2: 24.91}, "e2e": {2: 78.95}}),
        Method("fm", "flow matching", "dfx.policies.factory:build_flow_matching",
               "integers >= 1 (Euler steps of the flow-matching baseline)", baseline=True,
               config="dfx.policies.configuration:FlowMatchingConfig", short="FM",
               paper_ms={"action": {10: 145.46, 4: 58.05, 2: 29.20}, "e2e": {10: 200.43, 4: 119.86, 2: 93.29}}),
        Method("diffusion", "Diffusion Policy (LeRobot)", "dfx.policies.factory:build_peer",
               "integers >= 1 (DDIM denoising steps of Diffusion Policy)", peer=True),
        Method("act", "ACT (LeRobot)", "dfx.policies.factory:build_peer",
               "1 (ACT predicts a chunk in one pass)", fixed_nfes=(1,), peer=True),
    )
}
PEERS = tuple(name for name, m in METHODS.items() if m.peer)


def register(entry: Method) -> Method:
    """Add a method (called by its own module at import); registering one name twice is refused."""
    if entry.name in METHODS and METHODS[entry.name] != entry:
        raise ConfigError(f"model.method={entry.name!r} is registered twice (dfx/methods.py and a plugin)")
    METHODS[entry.name] = entry
    return entry


def load_plugins() -> None:
    """Import the modules named in ``DFX_PLUGINS`` (each registers its methods or simulators): every CLI does
    at start (``dfx.errors.report_errors``), so a plugin that fails, or registers a name dfx has, is one
    ``error:`` line naming it before any work, not a warning when a name is first looked up."""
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


def method(name: str) -> Method:
    """The registry entry of ``model.method``, or a ConfigError listing the methods there are."""
    if name not in METHODS:
        discover(str(name), "dfx.policies")
    if name not in METHODS:
        discover_all("dfx.policies")  # so that the message lists the methods registered by their own modules
        raise ConfigError(f"model.method={name!r} must be one of {', '.join(repr(n) for n in METHODS)} "
                          "(add one: a module that calls dfx.methods.register, in dfx/policies/ or named in "
                          "DFX_PLUGINS, and a preset conf/model/<name>.yaml; README, 'Add a method')")
    return METHODS[name]


def discover_all(package: str) -> None:
    """Import every module of ``package`` (each registers what it defines); one that cannot be imported on
    this machine (an optional dependency missing) registers nothing and is skipped."""
    import pkgutil

    spec = importlib.util.find_spec(package)
    for info in pkgutil.iter_modules(spec.submodule_search_locations or []):
        try:
            importlib.import_module(f"{package}.{info.name}")
        except ImportError:
            continue


def proposed() -> Method:
    """Discrete Forcing: the method the tables compare against its baseline."""
    return METHODS["df"]


def baseline() -> Method:
    return next(m for m in METHODS.values() if m.baseline)


def short_label(name: str) -> str:
    entry = method(name)
    return entry.short or entry.label


def paper_latency(kind: str) -> dict[str, dict[int, float]]:
    """The paper's Table 5 latency (``action`` or ``e2e``, P50 ms) as ``{method: {nfe: ms}}``."""
    return {name: m.paper_ms[kind] for name, m in METHODS.items() if kind in m.paper_ms}
