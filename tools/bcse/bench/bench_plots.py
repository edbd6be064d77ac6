#!/usr/bin/env python3
"""Draws a bench's plots from DIR/plot_data.json (written by `bcse bench`).

plot_views.png    mean views per pipeline, with each scene's mean as a point
plot_success.png  grasp success per pipeline with its Wilson 95% interval
plot_stages.png   stage breakdown (first failed stage, or grasped) per pipeline
                  and condition, as stacked bars
Needs Debian's python3-matplotlib.
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out: Path) -> None:
    data = json.loads((out / "plot_data.json").read_text())
    pipes = data["pipelines"]
    names = [p["name"] for p in pipes]
    x = range(len(pipes))

    fig, ax = plt.subplots(figsize=(6, 3.6))
    ax.bar(x, [p["views"] or 0 for p in pipes], color="#8fb3d9", label="all scenes")
    for i, p in enumerate(pipes):
        pts = [v for v in p["views_by_scene"].values() if v is not None]
        ax.scatter([i] * len(pts), pts, color="#1f3b73", zorder=3, s=14, label="per scene" if i == 0 else None)
    ax.set_xticks(list(x), names, rotation=20, ha="right")
    ax.set_ylabel("mean views")
    ax.set_title("Views per pipeline")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "plot_views.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 3.6))
    rates = [100 * p["success"] for p in pipes]
    lo = [r - 100 * p["success_ci"][0] for r, p in zip(rates, pipes)]
    hi = [100 * p["success_ci"][1] - r for r, p in zip(rates, pipes)]
    ax.bar(x, rates, yerr=[lo, hi], capsize=4, color="#9ccc8c")
    ax.set_xticks(list(x), names, rotation=20, ha="right")
    ax.set_ylim(0, 100)
    ax.set_ylabel("grasp success (%)")
    ax.set_title("Grasp success, Wilson 95% interval")
    fig.tight_layout()
    fig.savefig(out / "plot_success.png", dpi=100)
    plt.close(fig)

    # Each bar splits the trials by where they ended: grasped, or the first failed stage.
    fig, ax = plt.subplots(figsize=(7, 3.8))
    labels, parts = [], {"grasped": [], "failed at grasp": [], "failed at planning": [], "failed at localization": []}
    for p in pipes:
        for cond in data["conditions"]:
            st = p["stages"].get(cond)
            if not st:
                continue
            n = st["trials"] or 1
            loc = st["localized"] if st["localized"] is not None else st["trials"]
            plan = st["planned"] if st["planned"] is not None else loc
            grasp = st["grasped"] if st["grasped"] is not None else plan
            labels.append(f"{p['name']}\n{cond}")
            parts["grasped"].append(100 * grasp / n)
            parts["failed at grasp"].append(100 * (plan - grasp) / n)
            parts["failed at planning"].append(100 * (loc - plan) / n)
            parts["failed at localization"].append(100 * (st["trials"] - loc) / n)
    bottom = [0.0] * len(labels)
    colours = ["#4c9a4c", "#e0b040", "#e07b39", "#c44e52"]
    for (name, vals), c in zip(parts.items(), colours):
        ax.bar(range(len(labels)), vals, bottom=bottom, label=name, color=c)
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax.set_xticks(range(len(labels)), labels, fontsize=7)
    ax.set_ylabel("trials (%)")
    ax.set_ylim(0, 100)
    ax.set_title("Stage breakdown: localization -> planning -> grasp")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1, 1))
    fig.tight_layout()
    fig.savefig(out / "plot_stages.png", dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: bench_plots.py BENCH_DIR")
    main(Path(sys.argv[1]))
