"""Layers point down: the import graph of dfx/ (every import, also those inside functions)."""

import ast
from pathlib import Path

from dfx.config import PROJECT_DIR

DFX = Path(PROJECT_DIR) / "dfx"
CLI = {"train", "evaluate", "generate", "params", "structure", "bench", "aggregate", "reevaluate", "record", "results",
       "diagnose", "coverage", "provenance", "queue"}


def imports_of(path: Path) -> set[str]:
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("dfx"):
            found.add(node.module)
            found |= {f"{node.module}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("dfx")}
    return found


def module_name(path: Path) -> str:
    return ".".join(path.relative_to(DFX.parent).with_suffix("").parts)


def edges() -> dict[str, set[str]]:
    return {module_name(p): imports_of(p) for p in DFX.rglob("*.py")}


def test_envs_never_import_data_and_models_never_import_envs():
    for module, targets in edges().items():
        if module.startswith("dfx.envs"):
            assert not any(t.startswith("dfx.data") for t in targets), module
        if module.startswith("dfx.models"):
            assert not any(t.startswith("dfx.envs") for t in targets), module


def test_library_code_never_imports_a_command_line_module():
    cli_modules = {f"dfx.{name}" for name in CLI}
    for module, targets in edges().items():
        if module in cli_modules:
            continue
        assert not (targets & cli_modules), (module, targets & cli_modules)


def test_only_the_environment_adapters_import_a_simulator():
    for path in DFX.rglob("*.py"):
        module = module_name(path)
        if module.startswith("dfx.envs"):
            continue
        tree = ast.parse(path.read_text())
        names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        assert not {n for n in names if n.split(".")[0] == "metaworld" or n.startswith("dfx.envs.metaworld")}, module


def _names_method(node) -> bool:
    if isinstance(node, ast.Constant):
        return False
    text = ast.unparse(node)
    return "method" in text.rsplit(".", 1)[-1] or text.endswith("['method']") or text.endswith('["method"]')


def test_no_method_is_dispatched_by_its_name_outside_the_registry():
    """``x.method == "df"`` (or ``in ("df", ...)``) belongs in dfx/methods.py's entries, nowhere else."""
    for path in DFX.rglob("*.py"):
        if module_name(path) == "dfx.methods":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.Compare):
                continue
            sides = [node.left, *node.comparators]
            literal = any(isinstance(s, ast.Constant) and isinstance(s.value, str) for s in sides) or any(
                isinstance(s, (ast.Tuple, ast.List, ast.Set))
                and any(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in s.elts) for s in sides)
            assert not (literal and any(_names_method(s) for s in sides)), (
                f"{path.relative_to(DFX.parent)}:{node.lineno}: {ast.unparse(node)}")


def top_level_edges() -> dict[str, set[str]]:
    """Module-level imports only (those that run when a module is imported), as module names of dfx/."""
    mods = {module_name(p).removesuffix(".__init__"): p for p in DFX.rglob("*.py")}
    graph = {}
    for name, path in mods.items():
        out = set()
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("dfx"):
                out |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
            elif isinstance(node, ast.Import):
                out |= {a.name for a in node.names}
        graph[name] = {t for t in out if t in mods and t != name}
    return graph


def test_no_module_imports_itself_back_at_import_time():
    graph, state = top_level_edges(), {}

    def visit(module, path):
        state[module] = "open"
        for target in graph[module]:
            assert state.get(target) != "open", " -> ".join([*path, module, target])
            if target not in state:
                visit(target, [*path, module])
        state[module] = "done"

    for module in graph:
        if module not in state:
            visit(module, [])


def test_one_checkpoint_reader_one_compose_helper_one_training_entry():
    cli_modules = {f"dfx.{name}" for name in CLI} | {"dfx.cli"}
    for path in DFX.rglob("*.py"):
        module, text = module_name(path), path.read_text()
        if module != "dfx.policies.checkpoint":
            assert "torch.load(" not in text, f"{module} reads a checkpoint itself: use dfx.policies.checkpoint"
        targets = imports_of(path)
        if module not in cli_modules:
            assert "dfx.cli" not in targets, f"{module} imports the CLI helper: compose with dfx.config"
        if not module.startswith("dfx.training") and module != "dfx.train":
            assert not any(t.startswith("dfx.training.run") for t in targets), module
