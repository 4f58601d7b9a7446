"""A study's tables, plots and report.

* ``results.csv`` / ``results.parquet``: tidy, one row per cell x seed, the factors as columns,
  then every outcome metric (deterministic: the same inputs give the same file);
* ``timings.csv``: solve times and wall times per cell x seed (machine-dependent, so apart);
* ``hubs.csv``: per cell, seed and hub (and mode): pickups, stock-out minutes;
* ``summary.csv``: per cell and metric: seeds, mean and 95 % confidence interval (Student t
  over seeds), and against the baseline the paired difference (same seeds) with its CI;
* PNG plots: each metric against each numeric factor with CI bands (one line per level of
  the other factors), each metric by each categorical factor as bars with CI error bars, and
  stacked mode-combination shares per cell;
* ``report.md``: the tables and the plots together.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .._files import write_csv
from .spec import SHARES, Study

KEY_METRICS = ("cost_mean", "travel_time_mean_s", "no_journey_share", "time_limit_hits",
               "share_no_path", "share_off_hub", "miss_rate", "mean_gap",
               "completion_rate", "realised_time_median_s", "stockouts", "stockout_minutes",
               "walked_after_stockouts", "full_docks", "replans", "van_km")


def ci95(values: Sequence[float]) -> tuple[float, float, float]:
    """(mean, low, high) of the 95 % Student-t interval; the interval is NaN for one value."""
    from scipy import stats

    x = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if x.size == 0:
        return math.nan, math.nan, math.nan
    m = float(x.mean())
    if x.size < 2:
        return m, math.nan, math.nan
    half = float(stats.t.ppf(0.975, x.size - 1) * x.std(ddof=1) / math.sqrt(x.size))
    return m, m - half, m + half


def _rows(study: Study, records: list[dict], part: str) -> tuple[list[str], list[dict]]:
    ordered = sorted(records, key=lambda r: (r["cell_index"], r["seed"]))
    names: list[str] = []
    for r in ordered:
        for k in r[part]:
            if k not in names:
                names.append(k)
    rows = []
    for r in ordered:
        row = {"cell": r["cell"], **{f: r["levels"].get(f, "") for f in study.factors},
               "seed": r["seed"], "status": r["status"], "error": r["error"]}
        row.update({k: r[part].get(k) for k in names})
        rows.append(row)
    return ["cell", *study.factors, "seed", "status", "error", *names], rows


def metric_range(metric: str) -> tuple[float, float]:
    """The values a metric can take: shares and rates in [0, 1], the gap to the optimum any
    number (a journey outside the model, as the published Dijkstra's, can cost less), everything
    else (counts, times, costs, ratios) at least 0."""
    if metric.endswith(("_rate", "_share")) or metric.startswith(("share_", "use_")):
        return 0.0, 1.0
    if metric == "mean_gap":
        return -math.inf, math.inf
    return 0.0, math.inf


def summary_rows(study: Study, records: list[dict]) -> list[dict]:
    ok = [r for r in records if r["status"] == "ok"]
    metrics: list[str] = []
    for r in ok:
        metrics += [m for m, v in r["metrics"].items() if m not in metrics
                    and isinstance(v, (int, float)) and not isinstance(v, bool)]
    if study.metrics:
        metrics = [m for m in study.metrics if m in metrics]
    by_cell: dict[str, dict[int, dict]] = {}
    for r in ok:
        by_cell.setdefault(r["cell"], {})[r["seed"]] = r["metrics"]
    base = by_cell.get(study.baseline.label, {}) if study.baseline else {}
    out = []
    for cell in study.cells:
        seeds = by_cell.get(cell.label, {})
        for m in metrics:
            vals = [seeds[s].get(m) for s in sorted(seeds)]
            mean, lo, hi = ci95([v for v in vals if v is not None])
            floor, ceil = metric_range(m)  # a t interval knows no bounds: [0.909, 1.06]
            lo, hi = (min(max(x, floor), ceil) if math.isfinite(x) else x for x in (lo, hi))
            row = {"cell": cell.label, **{f: cell.level_text(f) for f in study.factors},
                   "metric": m, "seeds": sum(v is not None for v in vals),
                   "mean": _f(mean), "ci_low": _f(lo), "ci_high": _f(hi)}
            if study.baseline is not None:
                common = [s for s in sorted(seeds) if s in base
                          and seeds[s].get(m) is not None and base[s].get(m) is not None]
                d = [seeds[s][m] - base[s][m] for s in common]
                dm, dlo, dhi = ci95(d)
                row.update(diff=_f(dm), diff_ci_low=_f(dlo), diff_ci_high=_f(dhi),
                           paired_seeds=len(common))
            out.append(row)
    return out


def _f(x):
    return None if x is None or not math.isfinite(x) else round(float(x), 6)


def write_report(study: Study, records: list[dict]) -> list[Path]:
    from ..outputs import write_together

    out = study.output
    out.mkdir(parents=True, exist_ok=True)
    cols, rows = _rows(study, records, "metrics")
    tcols, trows = _rows(study, records, "timings")
    hub_rows = [{"cell": r["cell"], "seed": r["seed"], **h}
                for r in sorted(records, key=lambda r: (r["cell_index"], r["seed"]))
                for h in r.get("hubs", [])]
    summ = summary_rows(study, records)
    scols = list(dict.fromkeys(k for r in summ for k in r)) or ["cell", "metric"]

    def parquet(tmp: Path) -> None:
        import pandas as pd

        write_csv(tmp.with_suffix(".csv"), rows, cols)
        try:
            frame = pd.read_csv(tmp.with_suffix(".csv"), dtype={f: str for f in study.factors})
        finally:
            tmp.with_suffix(".csv").unlink()
        frame.to_parquet(tmp, index=False)

    tables = {out / "results.csv": lambda tmp: write_csv(tmp, rows, cols),
              out / "results.parquet": parquet,
              out / "timings.csv": lambda tmp: write_csv(tmp, trows, tcols),
              out / "summary.csv": lambda tmp: write_csv(tmp, summ, scols)}
    if hub_rows:
        hcols = list(dict.fromkeys(k for h in hub_rows for k in h))
        tables[out / "hubs.csv"] = lambda tmp: write_csv(tmp, hub_rows, hcols)
    files = write_together(tables)  # the tables of one state of the study, or the old ones
    plots = _plots(study, summ, records)
    files += plots
    files.append(_markdown(study, records, summ, plots))
    return files


def _save(fig, path: Path) -> None:
    from ..outputs import atomic

    with atomic(path, "wb") as fh:
        fig.savefig(fh, format="png")


def _numeric(study: Study, factor: str) -> list[float] | None:
    try:
        vals = [float(c.level_text(factor)) for c in study.cells]
    except ValueError:
        if factor == "layout":  # layouts named by their hub count sort as numbers
            try:
                return [float(c.level_text(factor).rsplit("_", 1)[-1]) for c in study.cells]
            except ValueError:
                return None
        return None
    return vals


def _plots(study: Study, summ: list[dict], records: list[dict]) -> list[Path]:
    from matplotlib.figure import Figure  # no pyplot: no backend or global state is set

    from ..report import subplots as _subplots

    out = study.output
    files = []
    specs = list(study.plots or [])
    if not specs:
        metrics = [m for m in dict.fromkeys(r["metric"] for r in summ)
                   if m in KEY_METRICS or (study.metrics and m in study.metrics)]
        for f in study.factors:  # numeric factors as lines, categorical ones as bars
            if len({c.level_text(f) for c in study.cells}) > 1:
                specs += [{"x": f, "y": m} for m in metrics]
    for spec in specs:
        x, y = spec.get("x"), spec["y"]
        xs = _numeric(study, x) if x else None
        if xs is None:
            if x in study.factors:
                path = _bars(study, summ, x, y)
                files += [path] if path else []
            continue
        others = [f for f in study.factors if f != x]
        groups: dict[str, list] = {}
        for cell, xv in zip(study.cells, xs, strict=True):
            row = next((r for r in summ if r["cell"] == cell.label and r["metric"] == y), None)
            if row is None or row["mean"] is None:
                continue
            g = " ".join(f"{f}={cell.level_text(f)}" for f in others) or y
            groups.setdefault(g, []).append((xv, row["mean"], row["ci_low"], row["ci_high"]))
        if not groups:
            continue
        fig, ax = _subplots(Figure, figsize=(6.4, 4.0), dpi=110)
        for g, pts in groups.items():
            pts.sort()
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=g)
            if all(p[2] is not None for p in pts):
                ax.fill_between([p[0] for p in pts], [p[2] for p in pts], [p[3] for p in pts],
                                alpha=0.2)
        ax.set_xlabel(x if x != "layout" else "hubs (layout)")
        ax.set_ylabel(y)
        ax.grid(alpha=0.3)
        if len(groups) > 1:
            ax.legend(fontsize=7)
        ax.set_title(f"{study.name}: {y} against {x}", fontsize=9)
        fig.tight_layout()
        path = out / f"{y}_vs_{x}.png"
        _save(fig, path)
        files.append(path)
    shares = [m for m in dict.fromkeys(r["metric"] for r in summ) if m in SHARES]
    if shares:
        fig, ax = _subplots(Figure, figsize=(max(6.4, 0.35 * len(study.cells) + 3), 5.0), dpi=110)
        bottom = np.zeros(len(study.cells))
        for m in shares:
            vals = np.array([next((r["mean"] for r in summ if r["cell"] == c.label
                                   and r["metric"] == m), None) or 0.0 for c in study.cells])
            if vals.sum() <= 0:
                continue
            ax.bar(range(len(study.cells)), vals, bottom=bottom,
                   label=m.removeprefix("share_").replace("_", " + ").replace(
                       "walk + only", "walk only"))
            bottom += vals
        varying = [f for f in study.factors
                   if len({c.level_text(f) for c in study.cells}) > 1] or list(study.factors)
        ax.set_xticks(range(len(study.cells)),
                      [" ".join(c.level_text(f) for f in varying) for c in study.cells],
                      fontsize=7, rotation=90)
        ax.set_ylabel("share of journeys")
        ax.set_ylim(0, 1.0)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
        ax.set_title(f"{study.name}: journeys by mode combination", fontsize=9)
        fig.tight_layout()
        path = out / "mode_combinations.png"
        _save(fig, path)
        files.append(path)
    return files


def _bars(study: Study, summ: list[dict], factor: str, metric: str) -> Path | None:
    """``metric`` by the levels of a categorical ``factor``: one bar per level and per level of
    the other factors, its 95 % CI as an error bar (clipped, as in summary.csv)."""
    from matplotlib.figure import Figure

    from ..report import subplots as _subplots

    levels = list(dict.fromkeys(c.level_text(factor) for c in study.cells))
    others = [f for f in study.factors if f != factor
              and len({c.level_text(f) for c in study.cells}) > 1]
    groups: dict[str, dict[str, tuple]] = {}
    for cell in study.cells:
        row = next((r for r in summ if r["cell"] == cell.label and r["metric"] == metric), None)
        if row is None or row["mean"] is None or not math.isfinite(row["mean"]):
            continue
        g = " ".join(f"{f}={cell.level_text(f)}" for f in others) or metric
        groups.setdefault(g, {})[cell.level_text(factor)] = (
            row["mean"], row["ci_low"], row["ci_high"])
    if not groups:
        return None
    fig, ax = _subplots(Figure, figsize=(max(6.4, 0.6 * len(levels) * len(groups) + 2), 4.0),
                        dpi=110)
    width = 0.8 / len(groups)
    for i, (g, by_level) in enumerate(groups.items()):
        xs = [j + (i - (len(groups) - 1) / 2) * width for j, lv in enumerate(levels)
              if lv in by_level]
        vals = [by_level[lv] for lv in levels if lv in by_level]
        means = np.array([v[0] for v in vals])
        low = np.array([v[0] - v[1] if v[1] is not None and math.isfinite(v[1]) else 0.0
                        for v in vals])
        high = np.array([v[2] - v[0] if v[2] is not None and math.isfinite(v[2]) else 0.0
                         for v in vals])
        ax.bar(xs, means, width=width, yerr=[low, high], capsize=3, label=g)
    ax.set_xticks(range(len(levels)), levels, fontsize=7, rotation=30 if len(levels) > 4 else 0)
    ax.set_xlabel(factor)
    ax.set_ylabel(metric)
    ax.grid(alpha=0.3, axis="y")
    if len(groups) > 1:
        ax.legend(fontsize=7)
    ax.set_title(f"{study.name}: {metric} by {factor} (95 % CI)", fontsize=9)
    fig.tight_layout()
    path = study.output / f"{metric}_by_{factor}.png"
    _save(fig, path)
    return path


def _markdown(study: Study, records, summ, plots) -> Path:
    lines = [f"# Study {study.name}", "",
             f"{study.kind} study from `{study.path.name}`: {len(study.cells)} cells x "
             f"{len(study.seeds)} seeds; {sum(r['status'] == 'ok' for r in records)} results, "
             f"{sum(r['status'] != 'ok' for r in records)} failed."]
    if study.baseline is not None:
        lines.append(f"Baseline: `{study.baseline.label}` (differences are paired by seed).")
    lines += ["", "Mean over seeds [95 % CI]" + (", difference to the baseline [95 % CI]"
                                                  if study.baseline else "") + ":", ""]
    metrics = [m for m in dict.fromkeys(r["metric"] for r in summ)
               if (study.metrics and m in study.metrics) or (not study.metrics
                                                             and m in KEY_METRICS)]
    if metrics:
        lines.append("| cell | " + " | ".join(metrics) + " |")
        lines.append("|---|" + "---:|" * len(metrics))
        for c in study.cells:
            cells = []
            for m in metrics:
                row = next((r for r in summ if r["cell"] == c.label and r["metric"] == m), None)
                if row is None or row["mean"] is None:
                    cells.append("")
                    continue
                text = _num(row["mean"])
                if row["ci_low"] is not None:
                    text += f" [{_num(row['ci_low'])}, {_num(row['ci_high'])}]"
                if row.get("diff") is not None and c is not study.baseline:
                    text += f"; Δ {_num(row['diff'])}"
                    if row.get("diff_ci_low") is not None:
                        text += f" [{_num(row['diff_ci_low'])}, {_num(row['diff_ci_high'])}]"
                cells.append(text)
            lines.append(f"| {c.label} | " + " | ".join(cells) + " |")
    failed = [r for r in records if r["status"] != "ok"]
    if failed:
        lines += ["", "Failed:", ""] + [f"- `{r['cell']}` seed {r['seed']}: {r['error']}"
                                        for r in failed]
    lines += ["", "Tables: `results.csv` (per cell and seed), `summary.csv`, `timings.csv`"
              + (", `hubs.csv`" if any(r.get("hubs") for r in records) else "") + "."]
    for p in plots:
        lines += ["", f"![{p.stem}]({p.name})"]
    path = study.output / "report.md"
    from ..outputs import write_text

    write_text(path, "\n".join(lines) + "\n")
    return path


def _num(x: float) -> str:
    ax = abs(x)
    return f"{x:.4f}" if ax < 1 else f"{x:.2f}" if ax < 100 else f"{x:,.0f}"
