"""Layers point down: the import graph of dfx/ (every import, also those inside functions)."""

import ast
from pathlib import Path

from dfx.config import PROJECT_DIR

DFX = Path(PROJECT_DIR) / "dfx"
FIXTURES = Path(__file__).parent / "fixtures" / "layers"
# The commands: dfx/cli/<name>.py each, run as ``python -m dfx.<name>`` through a shim dfx/<name>.py
COMMANDS = {p.stem for p in (DFX / "cli").glob("*.py")} - {"__init__", "compose"}


def is_entry_point(module: str) -> bool:
    """The command-line layer: dfx.cli's modules and the root shims that forward to them."""
    return module == "dfx.cli" or module.startswith("dfx.cli.") or module.removeprefix("dfx.") in COMMANDS


def imports_of(path: Path) -> set[str]:
    return imports_of_tree(ast.parse(path.read_text()))


def imports_of_tree(tree: ast.AST) -> set[str]:
    """Every dfx module a module imports, at its top or inside functions (and each imported name as a
    possible submodule, ``from dfx.eval import paired`` → ``dfx.eval.paired``)."""
    found = set()
    for node in ast.walk(tree):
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


# Packages by floor: a package imports only packages of lower floors (and the top-level modules of dfx/).
FLOORS = {"dfx.models": 1, "dfx.envs": 1, "dfx.data": 2, "dfx.policies": 2, "dfx.eval": 3, "dfx.report": 4,
          "dfx.timing": 4, "dfx.training": 5}
# Imports of dfx inside a function body, each with why it cannot sit at the module's top. A command (dfx.cli)
# may defer by rule what pulls in a heavy package at import time (HEAVY: torch, Lightning, ...), so that
# --help and a bad argument answer before torch is imported; everything else sits at its top.
DEFERRED = {
    ("dfx.errors", "dfx.methods"): "dfx.methods imports dfx.errors: report_errors loads the plugins when called",
    ("dfx.eval.checkpoint_eval", "dfx.eval.chunk_paths"): "matplotlib: only the chunk-paths figure draws",
    ("dfx.eval.diagnostics", "dfx.data.datamodule"): "Lightning: only the chunk figures read the validation split",
}


HEAVY = {"torch", "lightning", "lerobot", "matplotlib", "mujoco", "metaworld", "gymnasium", "transformers",
         "torchdata", "datasets", "pandas", "scipy"}


def top_level_imports(path: Path) -> set[str]:
    """What importing ``path`` imports (its module-level imports; ``from a import b``: a, and a.b)."""
    out = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out |= {node.module} | {f"{node.module}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
    return out


def heavy_at_import(module: str, modules: dict[str, Path]) -> bool:
    """Whether importing ``module`` imports a HEAVY package, through dfx's module-level imports."""
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen or name not in modules:
            continue
        seen.add(name)
        for target in top_level_imports(modules[name]):
            if target.split(".")[0] in HEAVY:
                return True
            todo.append(target)
    return False


def light_deferred_imports(path: Path, modules: dict[str, Path]) -> set[str]:
    """A command's function-body imports of dfx modules that import nothing heavy: they belong at its top."""
    light = set()
    for func in ast.walk(ast.parse(path.read_text())):
        if not isinstance(func, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        for node in ast.walk(func):
            if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "dfx":
                targets = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]  # a name may be a module
                if not any(heavy_at_import(t, modules) for t in targets):
                    light.add(node.module)
    return light


def package_of(module: str) -> str | None:
    return next((p for p in FLOORS if module == p or module.startswith(p + ".")), None)


def upward(module: str, targets: set[str]) -> set[str]:
    """The imports of ``module`` that reach a package on its own floor or above (other than its own)."""
    mine = package_of(module)
    if mine is None:
        return set()
    return {t for t in targets if (theirs := package_of(t)) and theirs != mine and FLOORS[theirs] >= FLOORS[mine]}


def deferred_imports(tree: ast.AST) -> set[str]:
    """The dfx modules imported inside function bodies (``from dfx import x`` names ``dfx.x``)."""
    found = set()
    for func in ast.walk(tree):
        if not isinstance(func, (ast.FunctionDef, ast.AsyncFunctionDef)):
            continue
        for node in ast.walk(func):
            if isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "dfx":
                found |= {f"dfx.{a.name}" for a in node.names} if node.module == "dfx" else {node.module}
            elif isinstance(node, ast.Import):
                found |= {a.name for a in node.names if a.name.split(".")[0] == "dfx"}
    return found


def layer_problems(module: str, source: str) -> list[str]:
    """What ``module`` (its source) breaks: an upward import anywhere (function bodies included), and an
    import inside a function that is neither an entry point's nor in DEFERRED."""
    tree = ast.parse(source)
    problems = [f"{module} imports {t} (a floor above or beside it)"
                for t in sorted(upward(module, imports_of_tree(tree)))]
    if not is_entry_point(module):
        problems += [f"{module} imports {t} inside a function: import it at the top, or add it to DEFERRED with why"
                     for t in sorted(deferred_imports(tree)) if (module, t) not in DEFERRED and t != module]
    return problems


def test_packages_import_only_lower_floors_and_library_imports_sit_at_the_top():
    problems = [p for path in DFX.rglob("*.py") for p in layer_problems(module_name(path), path.read_text())]
    assert not problems, "\n".join(problems)
    live = {(module_name(p), t) for p in DFX.rglob("*.py") for t in deferred_imports(ast.parse(p.read_text()))}
    assert set(DEFERRED) <= live, f"DEFERRED lists imports that are gone: {set(DEFERRED) - live}"


def test_a_command_defers_only_the_imports_that_bring_in_a_heavy_package(tmp_path):
    modules = {module_name(p).removesuffix(".__init__"): p for p in DFX.rglob("*.py")}
    assert heavy_at_import("dfx.training.run", modules) and not heavy_at_import("dfx.rundir", modules)
    command = tmp_path / "command.py"
    command.write_text("def main():\n    from dfx.rundir import RunDir\n    from dfx.training.run import train\n"
                       "    from dfx.timing import costs\n")
    assert light_deferred_imports(command, modules) == {"dfx.rundir"}  # timing.costs imports torch
    light = {f"{module_name(p)} imports {t} inside a function: it imports nothing heavy, move it to the top"
             for p in (DFX / "cli").glob("*.py") for t in light_deferred_imports(p, modules)}
    assert not light, "\n".join(sorted(light))


def test_the_layer_check_catches_an_upward_import_made_inside_a_function():
    """A fixture module on the models floor that imports the evaluator inside a function, as call-time
    imports used to hide: both rules name it."""
    source = (FIXTURES / "leaky_model.py").read_text()
    problems = layer_problems("dfx.models.leaky_model", source)
    assert any("imports dfx.eval.paired (a floor above" in p for p in problems), problems
    assert any("imports dfx.eval.paired inside a function" in p for p in problems), problems
    downward = layer_problems("dfx.eval.leaky_model", source.replace("dfx.eval.paired", "dfx.models.dit"))
    assert not any("a floor above" in p for p in downward), downward  # the evaluator may import a model


def test_library_code_never_imports_a_command_line_module():
    for module, targets in edges().items():
        if is_entry_point(module):
            continue
        assert not {t for t in targets if is_entry_point(t)}, (module, {t for t in targets if is_entry_point(t)})


def test_the_package_root_holds_library_modules_and_one_shim_per_command():
    """Every command lives in dfx/cli/ and keeps its ``python -m dfx.<name>``: the root's file of that name
    only forwards to it; no other root module is a command."""
    assert {"train", "evaluate", "generate", "aggregate", "results", "diagnose", "bench"} <= COMMANDS
    for path in DFX.glob("*.py"):
        tree = ast.parse(path.read_text())
        if path.stem in COMMANDS:
            imports = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
            names = [(n.module, [a.name for a in n.names]) for n in imports]
            assert names == [(f"dfx.cli.{path.stem}", ["main"])], path
            assert len(tree.body) == 3, f"{path}: a shim holds its docstring, the import and the __main__ call"
        else:
            command = '__name__ == "__main__"' in path.read_text()
            assert not command, f"{path} is a command: move it to dfx/cli/ and leave a shim"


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
    for path in DFX.rglob("*.py"):
        module, text = module_name(path), path.read_text()
        if module != "dfx.policies.checkpoint":
            assert "torch.load(" not in text, f"{module} reads a checkpoint itself: use dfx.policies.checkpoint"
        targets = imports_of(path)
        if not is_entry_point(module):
            assert "dfx.cli.compose" not in targets, f"{module} imports the CLI helper: compose with dfx.config"
        if not module.startswith("dfx.training") and module != "dfx.cli.train":
            assert not any(t.startswith("dfx.training.run") for t in targets), module
