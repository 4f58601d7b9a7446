"""The paper's timing figures, drawn from the committed timings of the studies (run_all.py calls
:func:`draw`): Fig. 4 (MILP solve times, original and reduced graph, 20 and 50 hubs, as box
plots), Fig. 5 (mean solve time against the number of hubs) and Fig. 8 (the modified Dijkstra's
times against the number of hubs). Boxes span the quartiles, whiskers the 5th to 95th
percentile of the per-query times; the number of queries that hit the solver's time limit is
written under each box that has any (those queries are in the times at the limit, and out of
the cost means)."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def _read(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def _hubs(row: dict) -> int:
    return int(row["layout"].rsplit("_", 1)[-1])


def _box(row: dict, label: str, unit_ms: float = 1e3) -> dict:
    """A box of the row's per-query times, in units of ``unit_ms`` (1e3: seconds)."""
    stats = {"med": "median", "q1": "q1", "q3": "q3", "whislo": "p5", "whishi": "p95"}
    return {"label": label, "fliers": [],
            **{k: float(row[f"solve_ms_{q}"]) / unit_ms for k, q in stats.items()}}


def _hits(results: list[dict]) -> dict[str, int]:
    return {r["cell"]: int(float(r.get("time_limit_hits") or 0)) for r in results}


def _variant(row: dict) -> str:
    alg, solver = row["algorithm"], "CBC" if row.get("solver") == "cbc" else "HiGHS"
    if alg == "milp-per-edge":
        return f"OG per edge\n(the paper's), {solver}"
    if alg == "milp":
        return ("OG layered,\nevery arc" if row.get("prune") == "false" else
                "OG layered,\npruned") + f", {solver}"
    return {"milp-reduced": "RG (k + 2),\nHiGHS"}.get(alg, alg)


def fig4(docs: Path) -> Path | None:
    rows = [r for r in _read(docs / "milp_time" / "timings.csv") if r["status"] == "ok"]
    if not rows:
        return None
    hits = _hits(_read(docs / "milp_time" / "results.csv"))
    hubs = sorted({_hubs(r) for r in rows} & {20, 50})  # the paper's box plot's hub counts
    if not hubs:
        return None
    fig, axes = plt.subplots(1, len(hubs), figsize=(6.8 * len(hubs), 4.6), sharey=True)
    for ax, h in zip(axes if len(hubs) > 1 else [axes], hubs, strict=True):
        mine = [r for r in rows if _hubs(r) == h]
        ax.bxp([_box(r, _variant(r)) for r in mine], showfliers=False)
        for n, r in enumerate(mine, 1):
            if hits.get(r["cell"]):
                ax.annotate(f"{hits[r['cell']]} at limit", (n, float(r["solve_ms_p95"]) / 1e3),
                            textcoords="offset points", xytext=(0, 6), ha="center",
                            fontsize=8, color="firebrick")
        ax.set_title(f"{h} hubs ({mine[0].get('max_transitions', '')} transitions at most)")
        ax.set_yscale("log")
        ax.tick_params(axis="x", labelsize=7)
        ax.grid(axis="y", alpha=0.3)
    (axes[0] if len(hubs) > 1 else axes).set_ylabel("solve time per O-D pair (s)")
    fig.suptitle("MILP solve time, original (OG) and reduced (RG) graph (paper Fig. 4)")
    return _save(fig, docs / "figures" / "fig4_milp_time_box.png")


def fig5(docs: Path) -> Path | None:
    timed = [r for r in _read(docs / "milp_time" / "timings.csv") if r["status"] == "ok"]
    swept = [r for r in _read(docs / "cost_and_modes" / "timings.csv")
             if r["status"] == "ok" and r.get("ban") == "none"]
    if not timed and not swept:
        return None
    fig, ax = plt.subplots(figsize=(6.8, 4.4))

    def line(rows, label, style, precompute=False):
        rows = sorted(rows, key=_hubs)
        if rows:
            ax.plot([_hubs(r) for r in rows],
                    [float(r["solve_ms_mean"]) / 1e3 + (float(r["precompute_s"]) if precompute
                                                        else 0.0) for r in rows],
                    style, label=label, alpha=0.6 if precompute else 1.0)

    line([r for r in timed if r["algorithm"] == "milp-per-edge" and r.get("solver") == "highs"],
         "OG MILP per edge (the paper's), HiGHS", "^-")
    line([r for r in timed if r["algorithm"] == "milp-per-edge" and r.get("solver") == "cbc"],
         "OG MILP per edge, CBC", "v")
    line([r for r in timed if r["algorithm"] == "milp" and r.get("prune") == "true"],
         "OG MILP layered, pruned (ehubsim), HiGHS", "d-")
    line([r for r in timed if r["algorithm"] == "milp-reduced"], "RG MILP (k + 2), HiGHS", "o-")
    line([r for r in timed if r["algorithm"] == "milp-reduced"],
         "RG MILP + the layout's precompute, per query", "o:", precompute=True)
    line([r for r in swept if r["algorithm"] == "exact"],
         "exact router (500 pairs, T_max 4)", "s--")
    ax.set_xlabel("hubs")
    ax.set_ylabel("mean solve time per O-D pair (s)")
    ax.set_yscale("log")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("Mean solve time against the number of hubs, 10 pairs, T_max 2 (paper Fig. 5)",
                 fontsize=9)
    return _save(fig, docs / "figures" / "fig5_mean_time_vs_hubs.png")


def fig8(docs: Path) -> Path | None:
    rows = [r for r in _read(docs / "dijkstra" / "timings.csv")
            if r["status"] == "ok" and r.get("ban") == "none"]
    if not rows:
        return None
    algs = [a for a in ("paper", "paper-on-foot") if any(r["algorithm"] == a for r in rows)]
    fig, axes = plt.subplots(1, len(algs), figsize=(5.5 * len(algs), 4.2), sharey=True,
                             squeeze=False)
    for ax, alg in zip(axes[0], algs, strict=True):
        mine = sorted((r for r in rows if r["algorithm"] == alg), key=_hubs)
        stats = [_box(r, str(_hubs(r)), unit_ms=1.0) for r in mine]
        ax.bxp(stats, showfliers=False)
        ax.set_title(f"{alg} ({'as published' if alg == 'paper' else 'on-foot reading'})")
        ax.set_xlabel("hubs")
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("time per O-D pair (ms)")
    fig.suptitle("The modified Dijkstra's time against the number of hubs, T_max 2 "
                 "(paper Fig. 8)")
    return _save(fig, docs / "figures" / "fig8_dijkstra_time_box.png")


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def draw(docs: Path) -> list[Path]:
    return [p for p in (fig4(docs), fig5(docs), fig8(docs)) if p is not None]
