"""The heat map of a report as a self-contained SVG (for static report folders and papers).

The same layout as the browser's (``frontend/src/lib/robustness.ts``): one row per perturbation
(noise, wheel gains, delay) in the report's order, one column per swarm size; a cell's colour
goes from red (share 0) to green (share 1), its text is the share in %, and its ``<title>`` (a
tooltip in a browser) names the runs and the 95 % interval.
"""

from __future__ import annotations

from html import escape

from swarmatlas.robustness.conditions import Condition
from swarmatlas.robustness.report import ConditionResult, RobustnessReport

LABEL_WIDTH = 250
CELL = (56, 24)
HEAD = 44


def perturbation_text(c: Condition) -> str:
    """``"noise 5 % / 5 % · gains ±0.10 · delay 2"`` (as the browser's row labels)."""
    if c.false_positive == 0 and c.false_negative == 0:
        noise = "no noise"
    else:
        noise = f"noise {round(100 * c.false_positive)} % / {round(100 * c.false_negative)} %"
    gains = "exact gains" if c.gain_spread == 0 else f"gains ±{c.gain_spread:.2f}"
    delay = "no delay" if c.delay == 0 else f"delay {c.delay}"
    return f"{noise} · {gains} · {delay}"


def cell_title(r: ConditionResult) -> str:
    c = r.condition
    return (
        f"N = {c.n_agents}, {perturbation_text(c)}: {r.same} of {r.runs} runs kept the behaviour "
        f"({round(100 * r.share)} %), 95 % CI {round(100 * r.low)} % – {round(100 * r.high)} %"
    )


def _colour(share: float) -> str:
    return f"hsl({round(120 * min(1.0, max(0.0, share)))}, 60%, 84%)"


def heat_map_svg(report: RobustnessReport) -> str:
    """The report's heat map: an ``<svg>`` document as text (UTF-8, no external references)."""
    sizes = sorted({r.condition.n_agents for r in report.results})
    rows: dict[str, dict[int, ConditionResult]] = {}
    for r in report.results:
        rows.setdefault(perturbation_text(r.condition), {})[r.condition.n_agents] = r
    w, h = CELL
    width, height = LABEL_WIDTH + w * len(sizes) + 8, HEAD + h * len(rows) + 8
    label = escape(str(report.judge.get("label") or "its behaviour"))
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'font-family="sans-serif" font-size="12" role="img" '
        f'aria-label="Share of runs still showing {label}">',
        f'<text x="4" y="16" font-weight="bold">Share of runs (%) still showing {label}</text>',
    ]
    for j, n in enumerate(sizes):
        x = LABEL_WIDTH + j * w + w / 2
        out.append(f'<text x="{x}" y="{HEAD - 8}" text-anchor="middle">N={n}</text>')
    for i, (text, cells) in enumerate(rows.items()):
        y = HEAD + i * h
        out.append(f'<text x="4" y="{y + h * 0.68}">{escape(text)}</text>')
        for j, n in enumerate(sizes):
            if n not in cells:
                continue
            r, x = cells[n], LABEL_WIDTH + j * w
            fill = _colour(r.share)
            out.append(
                f"<g><title>{escape(cell_title(r))}</title>"
                f'<rect x="{x}" y="{y}" width="{w - 2}" height="{h - 2}" fill="{fill}"/>'
                f'<text x="{x + w / 2 - 1}" y="{y + h * 0.66}" text-anchor="middle">'
                f"{round(100 * r.share)}</text></g>"
            )
    out.append("</svg>")
    return "\n".join(out) + "\n"
