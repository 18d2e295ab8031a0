"""``python -m dfx.aggregate outputs/sweeps/<sweep>``: run directories → paper-shaped tables.

Runs → cells → table text → files: the steps live in ``dfx.report`` (``runs``: discovery and missing
runs; ``cells``: means, intervals and paired Δ; ``tables``: the text; ``plots``: the figures).
Writes ``<tables>/<sweep>.{md,tex,csv}``, ``<sweep>-tasks.md`` (each row per task) and ``.png`` for
``plot: scaling``/``nfe``: ``outputs/tables`` for the project's own ``outputs/sweeps/<name>``, else a
``tables/`` folder inside the sweep folder.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from dfx.config import PROJECT_DIR
from dfx.errors import ConfigError, report_errors
from dfx.report.cells import (
    collect,
    paired_columns,
    paired_csv,
    pivot,
    reference_keys,
    row_key,
    same_row_columns,
    unmatched_references,
)
from dfx.report.diagnoses import diagnosis_lines
from dfx.report.plots import nfe_plot, scaling_plot
from dfx.report.qualify import qualify_lines, rule_text
from dfx.report.runs import (
    check_sweep_folder,
    checked_extra_eval,
    environment_notes,
    extra_eval_file,
    final_evaluation,
    missing_includes,
    problems_of,
    sweep_runs,
    sweep_table_spec,
)
from dfx.report.standing import ACROSS_TEXT, STANDING_TEXT, standing_lines
from dfx.report.tables import to_latex, to_markdown, to_task_markdown
from dfx.report.verdict import holm_line, verdict_lines
from dfx.rundir import has_json, read_json


def default_tables_dir(sweep_dir: Path) -> Path:
    """``outputs/tables`` for the project's own sweeps; any other folder keeps its tables inside it,
    so aggregating a copy never overwrites the project's tables."""
    own = Path(PROJECT_DIR) / "outputs" / "sweeps"
    if sweep_dir.resolve().parent == own.resolve():
        return Path(PROJECT_DIR) / "outputs" / "tables"
    return sweep_dir / "tables"


def add_bench_column(table, frame, bench: str, problems: list[str]) -> None:
    """``table.bench``: a ``calls.json`` of ``dfx.bench mode=calls`` (path from the project folder); each row
    gets its model's P50 at that NFE as ``batch1_ms``."""
    path = Path(PROJECT_DIR) / bench
    if not path.is_file():
        problems.append(f"no {bench}: run `python -m dfx.bench mode=calls out={path.parent}` for the latency column")
        return
    medians = json.loads(path.read_text())["p50_ms"]
    model = {row: m for row, m in zip(frame["row"], frame["model"])}
    table["batch1_ms"] = [float(medians.get(model[row], {}).get(str(nfe), "nan"))
                          for row, nfe in zip(table["row"], table["nfe"])]


def aggregate(
    sweep_dir: Path, out_dir: Path | None = None, eval_file: str | None = None, only: list[str] | None = None,
    vs_eval_file: str | None = None, details: dict | None = None,
) -> dict[str, Path]:
    """``eval_file``: read each run's evaluation from that file (a later ``dfx.evaluate out=``) instead
    of metrics.json; ``only``: keep runs whose overrides include each ``key=value``; ``vs_eval_file``:
    Δ of each row against the same row in that evaluation file (e.g. latency against none) instead of
    against the sweep's reference row. ``details``, if given, receives what the tables were made of
    (spec, frame, suites, paired; ``dfx.results`` builds its at-a-glance table from them)."""
    sweep_dir = Path(sweep_dir)
    check_sweep_folder(sweep_dir, "dfx.aggregate")
    out_dir = Path(out_dir) if out_dir else default_tables_dir(sweep_dir)
    spec = sweep_table_spec(sweep_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    runs = [r for r in sweep_runs(sweep_dir, spec) if all(o in r.overrides for o in only or [])]
    for file in filter(None, (eval_file, vs_eval_file)):  # a misspelt file would give an empty table
        done = [r for r in runs if r.done]
        if done and not any(has_json(r.path / file) for r in done):
            held = sorted({p.relative_to(r.path).as_posix() for r in done for p in (r.path / "evals").glob("*.json*")})
            raise ConfigError(f"--eval-file {file}: none of the {len(done)} finished runs of {sweep_dir} has it "
                              f"(their evaluation files: {', '.join(h.removesuffix('.gz') for h in held) or 'none'})")
    extra = None if eval_file else checked_extra_eval(spec.get("extra_eval"))  # more NFE settings for some rows (DF@1)
    frame, suites, cells = collect(runs, eval_file, extra)
    problems = [p for p in problems_of(sweep_dir, runs) if all(o in p for o in only or [])]
    problems += missing_includes(sweep_dir, spec)
    wanted = {r.path: file for r in runs if r.done and (file := extra_eval_file(extra, r))}
    # records (results/<sweep>) hold no checkpoints: the re-evaluation runs where the sweep trained
    trained = sweep_dir if any((p / "checkpoints").is_dir() for p in wanted) else f"outputs/sweeps/{sweep_dir.name}"
    problems += [f"no {file} (NFE {extra['nfe']}): {path}; "
                 f"`python -m dfx.reevaluate sweep={trained} extra_eval=true` adds it"
                 for path, file in wanted.items() if not has_json(path / file)]
    for file in filter(None, (eval_file, vs_eval_file)):  # a done run without a file it is read from
        problems += [f"no {file}: {r.path}" for r in runs if r.done and not has_json(r.path / file)]
        problems += [f"not final, left out: {r.path / file} (step {ev.get('global_step')}, {ev.get('run_state')})"
                     for r in runs if r.done and has_json(r.path / file)
                     and not final_evaluation(ev := read_json(r.path / file))]
    name = sweep_dir.name + "".join(f"-{o}" for o in only or []) + (f"-{Path(eval_file).stem}" if eval_file else "")
    name += f"-vs-{Path(vs_eval_file).stem}" if vs_eval_file else ""
    paths = {ext: out_dir / f"{name}.{ext}" for ext in ("md", "tex", "csv")}
    if frame.empty:
        from dfx.report.tables import training_metrics_markdown

        offline = [r for r in runs if r.done and not r.metrics.get("eval")]
        text = (training_metrics_markdown(offline, spec["title"]) if offline and not eval_file
                else f"### {spec['title']}\n\nno finished runs yet\n")
        paths["md"].write_text(text + "".join(f"- {p}\n" for p in problems))
        return {"md": paths["md"]}
    reference = None
    if vs_eval_file:
        refs, reference = {}, f"the same row and seed in {vs_eval_file}"
        paired = same_row_columns(cells, collect(runs, vs_eval_file)[2])
    else:
        refs = reference_keys(spec.get("delta_vs"), frame)
        problems += [*unmatched_references("delta_vs", spec.get("delta_vs"), frame),
                     *unmatched_references("standing_vs", spec.get("standing_vs"), frame)]
        paired = paired_columns(cells, refs)
    table = pivot(frame, suites, paired, refs)
    if spec.get("bench"):  # batch-1 latency per call, measured by `python -m dfx.bench mode=calls`
        add_bench_column(table, frame, spec["bench"], problems)
    verdicts = None

    family = holm_line(paired, list(paired)) if paired else None
    if spec.get("paper") and paired and not vs_eval_file:

        verdicts = verdict_lines(spec["paper"], paired, suites, lambda name: row_key(name, frame),
                                 spec.get("paper_source", ""))
    qualified = None
    if spec.get("qualify") and paired and not vs_eval_file:  # a candidate suite's rule (dfx/report/qualify.py)

        qualified = [*qualify_lines(spec["qualify"], paired, suites, lambda name: row_key(name, frame)), "",
                     rule_text(spec["qualify"], spec.get("delta_vs") or "the reference row")]
    standing = None
    if spec.get("standing") and paired and not vs_eval_file:  # the reading: dfx/report/standing.py

        standing = standing_lines(paired, refs, suites)
        if spec.get("standing_vs"):  # more readings, against rows the cells' Δ are not taken against
            more = reference_keys(spec["standing_vs"], frame)
            also = paired_columns(cells, more)
            family_also = holm_line(also, list(also), "the readings the Δ columns do not show")
            standing += [*standing_lines(also, more, suites), *(["", family_also] if family_also else [])]
        standing += ["", STANDING_TEXT]
    if spec.get("across") and paired and not vs_eval_file:  # differences between settings of one knob

        more = reference_keys(spec["across"], frame)
        problems += unmatched_references("across", spec["across"], frame)
        across = paired_columns(cells, more)
        family_across = holm_line(across, list(across), "the readings across settings")
        standing = [*(standing + [""] if standing else []), ACROSS_TEXT, "", *standing_lines(across, more, suites),
                    *(["", family_across] if family_across else []), *([] if standing else ["", STANDING_TEXT])]
    if spec.get("gap_across") and not vs_eval_file:  # does a gap narrow with a knob (scaling)?
        from dfx.report.gaps import GAP_TEXT, gap_lines

        gaps = gap_lines(spec["gap_across"], cells, frame, suites)
        standing = [*(standing + [""] if standing else []), "Gaps across settings:", "", *gaps, "", GAP_TEXT] \
            if gaps else standing
    if details is not None:
        details.update(spec=spec, frame=frame, suites=suites, paired=paired)
    paired_csv(frame, paired).to_csv(paths["csv"], index=False)
    notes = environment_notes(runs) + latency_rule_notes(runs, eval_file)
    md = to_markdown(table, suites, spec["title"], problems, paired, refs, verdicts, reference,
                     notes, family, qualified, standing)
    if not eval_file and not vs_eval_file:  # how each row fails, where its runs were diagnosed

        diagnosis = diagnosis_lines([r for r in runs if r.done])
        md += "\n" + "\n".join(diagnosis) + "\n" if diagnosis else ""
    paths["md"].write_text(md)
    paths["tex"].write_text(to_latex(table, suites, spec["title"]))
    paths["tasks"] = out_dir / f"{name}-tasks.md"
    paths["tasks"].write_text(to_task_markdown(cells, suites, spec["title"]))
    if spec.get("plot") == "scaling":
        paths["png"] = out_dir / f"{name}.png"
        scaling_plot(table, suites, paths["png"])
    if spec.get("plot") == "nfe":
        paths["png"] = out_dir / f"{name}.png"
        nfe_plot(frame, suites, paths["png"])
    return paths


def latency_rule_notes(runs, eval_file: str | None) -> list[str]:
    """A note when an evaluation file's delays were charged by the rule before 2026-12-22 (``round``, where
    now ``ceil``; ``dfx.eval.latency``): such a row's delay can be a step shorter than a new evaluation's."""
    if not eval_file:
        return []
    rules = {}
    for run in runs:
        if run.done and has_json(run.path / eval_file):
            results = read_json(run.path / eval_file)
            if results.get("latency", "none") != "none":
                rules.setdefault(results.get("latency_rule", "round"), []).append(run)
    if "round" not in rules:
        return []
    return [f"{len(rules['round'])} of these evaluations charged each call round(latency / period) steps, the rule "
            "before 2026-12-22 (now ceil, as real-time chunking charges it: one step more where the latency is "
            "not a whole number of periods); `python -m dfx.reevaluate ... overwrite=true` re-evaluates them"]


@report_errors
def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep_dir", type=Path, help="e.g. outputs/sweeps/alpha")
    parser.add_argument("--out", type=Path, default=None, help="folder for the tables (default outputs/tables)")
    parser.add_argument(
        "--eval-file",
        default=None,
        help="read each run's evaluation from this file in its run dir (e.g. a later "
        "`python -m dfx.evaluate ... out=<run>/results_100ep.json`) instead of metrics.json",
    )
    parser.add_argument(
        "--only",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="keep runs with this override (repeatable), e.g. --only task=bimodal",
    )
    parser.add_argument(
        "--vs-eval-file",
        default=None,
        help="Δ of each row against the same row in this evaluation file, paired by seed and episode "
        "(e.g. --eval-file evals/latency_paper.json --vs-eval-file evals/latency_none.json: what latency costs)",
    )
    args = parser.parse_args(argv)
    paths = aggregate(args.sweep_dir, args.out, args.eval_file, args.only, args.vs_eval_file)
    print(paths["md"].read_text())
    print("wrote " + ", ".join(str(p) for p in paths.values()))

