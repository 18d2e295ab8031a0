"""Layers point down: the import graph of dfx/ (every import, also those inside functions)."""

import ast
from pathlib import Path

from dfx.config import PROJECT_DIR

DFX = Path(PROJECT_DIR) / "dfx"
CLI = {"train", "evaluate", "generate", "params", "structure", "bench", "aggregate", "reevaluate", "record", "results",
       "coverage"}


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
