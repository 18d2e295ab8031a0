"""The one table renderer: rows of cell texts → a Markdown or a LaTeX (booktabs) table.

Every table dfx prints (sweep tables, latency and training benches, structure metrics) goes through
these two functions; callers format their own cells.
"""

from __future__ import annotations


def markdown_table(header: list[str], rows: list[list[str]], bold: set[tuple[int, int]] = frozenset()) -> str:
    """``bold``: (row index, column index) of cells to print in bold (e.g. each column's best)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    for i, row in enumerate(rows):
        lines.append("| " + " | ".join(f"**{c}**" if (i, j) in bold else c for j, c in enumerate(row)) + " |")
    return "\n".join(lines)


def latex_escape(text: str) -> str:
    return (
        str(text).replace("_", r"\_").replace("%", r"\%").replace("±", r"$\pm$").replace("Δ", r"$\Delta$")
    )


def latex_table(
    header: list[str], rows: list[list[str]], caption: str, bold: set[tuple[int, int]] = frozenset(), left: int = 2
) -> str:
    """A ``table`` float with a booktabs ``tabular``: the first ``left`` columns left-aligned, the rest right."""
    esc = latex_escape
    out = [
        r"\begin{table}[t]",
        r"\centering",
        f"\\caption{{{esc(caption)}}}",
        r"\begin{tabular}{" + "l" * left + "r" * (len(header) - left) + "}",
        r"\toprule",
        " & ".join(esc(h) for h in header) + r" \\",
        r"\midrule",
    ]
    for i, row in enumerate(rows):
        cells = (f"\\textbf{{{esc(c)}}}" if (i, j) in bold else esc(c) for j, c in enumerate(row))
        out.append(" & ".join(cells) + r" \\")
    out += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    return "\n".join(out) + "\n"
