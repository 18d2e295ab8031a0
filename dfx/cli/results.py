"""``python -m dfx.results`` (``make results``): RESULTS.md, written from the records under ``results/``.

Nothing on that page is typed by hand: each table is ``dfx.aggregate`` over a recorded sweep
(``python -m dfx.record``), the at-a-glance table collects every verdict against the paper, and
``results/coverage.md`` (``python -m dfx.coverage``) is the interval's measured coverage.
``tests/test_results_page.py`` regenerates the page and fails on any difference. Sweeps in
``sweeps/`` without records are listed at the end; their earlier hand-written figures are in git.
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from pathlib import Path

from dfx.atomic import write_text
from dfx.config import PROJECT_DIR
from dfx.errors import report_errors
from dfx.report.render import markdown_table
from dfx.report.standing import holm_status, survives_holm
from dfx.report.verdict import show_claim, verdict
from dfx.rundir import COMMIT, MULTIRUN, RESULTS, has_json, staged

ORDER = ("main", "ablation", "shared_layers", "alpha", "df_steps", "scaling", "peers", "peer_tuning", "latency")
HEADER = """# dfx — measured results

<!-- Written by `make results` (python -m dfx.results) from the records in results/. Do not edit:
tests/test_results_page.py regenerates this page and fails on any difference. -->

Every figure on this page is computed from the compact run records committed under `results/`
(per-episode outcomes of every evaluation, metrics, resolved config, package environment and the
commit each run trained at; `python -m dfx.record outputs/sweeps/<sweep>` copies them in), by the
command shown with each table. Success rates are closed-loop rollouts in the suite's simulator
(Meta-World v3; LeRobot's ALOHA in `simulators`) on evaluation seeds disjoint from the demonstration
seeds, the same for every checkpoint, 50 per task, each chunk run whole before the next call (every
H = 8 actions unless the table varies H; the latency tables say what runs during a call). Evaluation
protocol 2: each episode draws its sampling noise from its own generator, so paired episodes share
noise whatever else runs beside them. Training ran on this project's CI machine (2 CPU cores, no
GPU), two single-thread runs side by side.
"""


# sweeps whose tables were computed before run records were committed (figures: RESULTS.md at commit e04e03d)
RUN_BEFORE_RECORDS = {"ablation", "alpha", "candidates", "peer_tuning", "peers", "scaling", "shared_layers"}


def recorded_sweeps(root: Path) -> list[Path]:
    found = [p.parent for p in root.glob(f"*/{MULTIRUN}")]
    rank = {name: i for i, name in enumerate(ORDER)}
    return sorted(found, key=lambda p: (rank.get(p.name, len(ORDER)), p.name))


def pct(x: float) -> str:
    return f"{100 * x:+.1f}"


def glance_rows(name: str, details: dict) -> list[list[str]]:
    """One line per (paper claim, suite) of a sweep: the paper's Δ, dfx's, its seeds and the verdict."""
    from dfx.report.cells import row_key

    holds = survives_holm(details["paired"])  # over the table's comparisons, as its Holm line
    rows = []
    for claim_name, claim in (details["spec"].get("paper") or {}).items():
        key = row_key(claim_name, details["frame"])
        for suite in details["suites"]:
            p = details["paired"].get((*key, suite)) if key else None
            if p is None or math.isnan(p.delta):
                continue
            lo, hi = p.ci
            holm = "—" if lo <= 0 <= hi else holm_status(p, holds.get((*key, suite), False))
            rows.append([name, claim_name, suite, show_claim(claim), f"{pct(p.delta)} [{pct(lo)}, {pct(hi)}]",
                         str(p.seeds), verdict(claim, p) + (" (provisional)" if p.seeds < 3 else ""), holm])
    return rows


def not_yet_recorded(sweep: Path) -> list[str]:
    """Runs ``sweeps/<name>.yaml`` asks for (its sweeper's grid) that have no finished record: one line per
    row and suite, naming the missing seeds."""
    import yaml

    from dfx.sweep import expand_overrides

    config = Path(PROJECT_DIR) / "sweeps" / f"{sweep.name}.yaml"
    if not config.is_file():
        return []
    grid = ((yaml.safe_load(config.read_text()) or {}).get("hydra") or {}).get("sweeper", {}).get("params") or {}
    keys = list(grid)
    recorded = set()
    for done in sweep.rglob("done"):
        if staged(done):
            continue
        overrides = yaml.safe_load((done.parent / ".hydra" / "overrides.yaml").read_text()) or []
        config = done.parent / "config.yaml"
        if "task" in keys and not any(o.startswith("task=") for o in overrides) and config.is_file():
            # trained on the sweep's default suite before its grid listed the suites: that suite's run
            overrides = [*overrides, f"task={(yaml.safe_load(config.read_text()) or {})['task']['name']}"]
        recorded.add(frozenset(o for o in overrides if o.split("=", 1)[0] in keys))
    missing: dict[tuple, list[str]] = {}
    for pairs in expand_overrides([f"{k}={v}" for k, v in grid.items()]):
        if frozenset(pairs) not in recorded:
            rest = tuple(p for p in pairs if not p.startswith("seed="))
            missing.setdefault(rest, []).append(next((p[5:] for p in pairs if p.startswith("seed=")), "-"))
    return [f"- {' '.join(rest)}: seed {', '.join(seeds)}" for rest, seeds in sorted(missing.items())]


def sweep_section(sweep: Path, tmp: Path) -> tuple[str, list[list[str]]]:
    from dfx.cli.aggregate import aggregate

    details: dict = {}
    md = aggregate(sweep, tmp / sweep.name, details=details)["md"].read_text()
    commits = sorted({path.read_text().split()[0][:10] for path in sweep.rglob(COMMIT)})
    runs = len([d for d in sweep.rglob("done") if not staged(d)])
    head = (f"## `{sweep.name}`: {details.get('spec', {}).get('title', sweep.name)}\n\n"
            f"Records: `{sweep.as_posix()}` ({runs} finished runs; trained at commit{'s' if len(commits) > 1 else ''} "
            f"{', '.join(commits) or 'unknown'}). Regenerate: `python -m dfx.aggregate {sweep.as_posix()}`; "
            f"rerun: `make table-{sweep.name}` then `make record SWEEP={sweep.name}`.\n\n")
    body = md.split("\n", 1)[1].lstrip("\n") if md.startswith("### ") else md  # the title is in the heading
    body += evaluations_sections(sweep, tmp, details.get("spec", {}))
    missing = not_yet_recorded(sweep)
    if missing:
        body += (f"\n**Not yet recorded** (asked for by `sweeps/{sweep.name}.yaml`; cells above are over the seeds "
                 "that are):\n" + "\n".join(missing) + "\n")
    return head + body, glance_rows(sweep.name, details) if details else []


def evaluations_sections(sweep: Path, tmp: Path, spec: dict) -> str:
    """The sweep's re-evaluations (``table.evaluations``: heading → results file, e.g. a latency setting),
    each as its table (Δ vs the sweep's reference row) and what it costs each row against the run's own
    evaluation (``results.json``: the training evaluation, which a re-evaluation without latency repeats
    episode by episode). Files not recorded yet are named."""
    from dfx.cli.aggregate import aggregate
    from dfx.report.runs import sweep_runs

    text, runs = "", sweep_runs(sweep, spec) if spec.get("evaluations") else []
    for heading, eval_file in (spec.get("evaluations") or {}).items():
        text += f"\n### {heading} (`{eval_file}`)\n\n"
        if not any(r.done and has_json(r.path / eval_file) for r in runs):
            text += f"Not recorded yet: no run of this table has `{eval_file}`.\n"
            continue
        costs = "What it costs each row (Δ against the same run's own evaluation, `results.json`):"
        for vs, lead in ((None, "Against the table's reference row:"), (RESULTS, costs)):
            md = aggregate(sweep, tmp / sweep.name, eval_file=eval_file, vs_eval_file=vs)["md"].read_text()
            text += f"{lead}\n\n" + (md.split("\n", 1)[1].lstrip("\n") if md.startswith("### ") else md) + "\n"
    return text


def numerics_section(path: Path) -> str | None:
    """The last structure step's check that numerics did not move (``scripts/numerics.py``), or None."""
    import json

    if not path.is_file():
        return None

    n = json.loads(path.read_text())
    rows = []
    for model, m in n["models"].items():
        episodes = sum(len(v) for v in m["head"]["episodes"].values())
        same = {k: "identical" if v else "DIFFER" for k, v in m["identical"].items()}
        rows.append([model, f"{len(m['head']['losses'])} steps, {same['losses']}",
                     f"{episodes} episodes, {same['episodes']}", f"{m['head']['losses'][-1]:.6f}"])
    return ("## Numerics across the structure steps\n\n"
            f"The registry and adapter steps must leave every number as it was: the same short runs "
            f"({n['steps']} training steps on {n['task']}, one thread, then {n['episodes_per_task']} evaluation "
            f"episodes per NFE) at commit {n['base_commit'][:10]} (before them) and {n['head_commit'][:10]}, "
            "loss by loss and episode by episode (`python scripts/numerics.py --against "
            f"{n['base_commit'][:10]}`).\n\n"
            + markdown_table(["model", "training losses", "evaluation episodes", "last loss"], rows) + "\n")


def render_page(root: Path) -> str:
    """The page for the records under ``root``; paths on it are relative to the project folder."""
    cwd = os.getcwd()
    os.chdir(PROJECT_DIR)
    try:
        return _render(Path(os.path.relpath(Path(cwd, root).resolve(), PROJECT_DIR)))
    finally:
        os.chdir(cwd)


def _render(root: Path) -> str:
    sections, glance = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for sweep in recorded_sweeps(root):
            text, rows = sweep_section(sweep, Path(tmp))
            sections.append(text)
            glance += rows
    parts = [HEADER]
    parts.append("## At a glance\n\nEach row of a table that the paper also reports, against the paper's Δ "
                 "(verdict rule under the table it comes from; seeds: training seeds paired; Holm: whether an "
                 "interval that excludes 0 stays separated under Holm over its table's comparisons, — where it "
                 "contains 0).\n\n"
                 + (markdown_table(["table", "row", "suite", "paper Δ", "dfx Δ [95% CI]", "seeds", "verdict",
                                    "Holm (its table)"], glance)
                    if glance else "No recorded table has a paper claim yet.") + "\n")
    coverage = root / "coverage.md"
    parts.append(
        "## Statistics\n\nA row's Δ is paired with its reference row by training seed and evaluation episode; "
        "its 95% interval is Student-t over the per-seed paired Δ (training seeds are what is replicated). "
        "Its coverage at a true Δ of 0, simulated by `python -m dfx.coverage` for 3 and 5 seeds and a "
        "seed × method effect from none to extreme, next to the two-stage bootstrap the tables used before; "
        "then, where the per-seed Δ are not symmetric (a row seed that trains worse now and then, a reference at "
        "the ceiling), its coverage of the expected Δ and what the tables' ‡ flag says about it:\n\n"
        + (coverage.read_text().strip() if coverage.is_file() else "(not recorded yet: `python -m dfx.coverage > "
           "results/coverage.md`)") + "\n")
    parts += sections
    numerics = numerics_section(root / "numerics" / "numerics.json")
    if numerics:
        parts.append(numerics)
    recorded = {s.name for s in recorded_sweeps(root)}
    waiting = sorted(p.stem for p in (Path(PROJECT_DIR) / "sweeps").glob("*.yaml") if p.stem not in recorded)
    if waiting:
        parts.append("## Tables without records yet\n\nThese sweeps have no committed records, so their tables are not "
                     "on this page until they are run (`make table-<sweep>`, then `make record SWEEP=<sweep>`). "
                     "Those run before records were kept lost theirs with the machines that ran them (their "
                     "hand-written figures are in git history: RESULTS.md at commit e04e03d); the others have not "
                     "been run yet:\n\n"
                     + "".join(f"- `{name}` (`sweeps/{name}.yaml`)"
                               f"{' (run before records were kept)' if name in RUN_BEFORE_RECORDS else ''}\n"
                               for name in waiting))
    return "\n".join(p.rstrip("\n") + "\n" for p in parts)


@report_errors
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", type=Path, default=Path("results"), help="records folder (default results/)")
    parser.add_argument("--out", type=Path, default=Path("RESULTS.md"))
    args = parser.parse_args(argv)

    write_text(args.out, render_page(args.results))
    print(f"wrote {args.out} from {args.results}/")

