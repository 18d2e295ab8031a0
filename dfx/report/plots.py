"""The sweep tables' figures: success vs parameters (scaling) and success vs NFE."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from dfx.methods import baseline, proposed, registered


def scaling_plot(table: pd.DataFrame, suites: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter

    # Two panels: total parameters, and parameters on one execution path (what one pass runs, SPEC §3).
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key, xlabel in zip(axes, ("params_total", "params_per_path"), ("total parameters", "parameters per path")):
        for method, label, colour in (
            (proposed().name, f"{proposed().label} (2 NFE)", "tab:red"),
            (baseline().name, f"{baseline().label} (max NFE)", "tab:blue"),
        ):
            part = table[table["method"] == method]
            if method == baseline().name and len(part):  # the baseline at its largest NFE, as in the paper's figure
                part = part[part["nfe"] == part.groupby("row")["nfe"].transform("max")]
            part = part.sort_values(key)
            if not len(part):
                continue
            x, y = part[key].to_numpy(dtype=float), part["average"].to_numpy() * 100
            ax.plot(x, y, "-", color=colour, alpha=0.5)
            if len(suites) == 1:  # one suite: its cells carry the 95% interval over seeds (none for one seed)
                low, high = (np.array([c[i] if isinstance(c, tuple) else np.nan for c in part[suites[0]]]) * 100
                             for i in (1, 2))
                err = np.nan_to_num(np.stack([y - low.clip(0, 100), high.clip(0, 100) - y]))
                ax.errorbar(x, y, yerr=err, fmt="none", ecolor=colour, capsize=3, alpha=0.7)
            ax.scatter(x, y, s=30 + 200 * x / table[key].max(), color=colour, label=label, zorder=3)
            for xi, yi, ms in zip(x, y, part["policy_call_ms"]):
                ax.annotate(f"{ms:.1f} ms", (xi, yi), textcoords="offset points", xytext=(5, 5), fontsize=7)
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels overlap on a short range
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"success rate (%), mean over {', '.join(suites)}")
    fig.suptitle("scaling: marker size = parameters, label = policy call latency (ms per batched call), "
                 "bars = 95% interval over seeds (one suite)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def nfe_plot(frame: pd.DataFrame, suites: list[str], path: Path) -> None:
    """Success vs NFE per suite: the baseline as a curve, DF@2 as a point (mean over seeds, 95% CI)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(suites), figsize=(4.2 * len(suites), 3.4), squeeze=False)
    for ax, suite in zip(axes[0], suites):
        part = frame[frame["suite"] == suite]
        for (row, method), group in part.groupby(["row", "method"]):
            group = group.sort_values("nfe")
            # intervals drawn within [0, 1] (a t-interval over few seeds can leave it; the table keeps it)
            mean, low, high = (group[k].to_numpy(dtype=float) for k in ("success", "ci_low", "ci_high"))
            err = [mean - low.clip(0, 1), high.clip(0, 1) - mean]
            entry = registered().get(method)
            many = len(group) > 1  # a method swept over its NFE is a line, one fixed NFE a marker
            style = dict(fmt="-o", capsize=3) if many else dict(fmt="*", ms=12, capsize=3)
            label = f"{entry.label if entry else method}: {row}"
            ax.errorbar(group["nfe"].to_numpy(), 100 * mean, yerr=[100 * e for e in err], label=label, **style)
        ax.set_xscale("log", base=2)
        ax.set_xticks([1, 2, 4, 10], ["1", "2", "4", "10"])
        ax.set_xlabel("NFE")
        ax.set_ylabel("success rate (%)")
        ax.set_title(suite, fontsize=10)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
