#!/usr/bin/python3
"""Speed against error (issue 9): turns the output of `bendlab study` (OUT/<problem>.csv, OUT/meta.json,
OUT/checks.txt) into PNG plots and docs/results/speed_vs_error.md. Every number in the report comes from the CSVs;
the hand-written reading is docs/results/speed_vs_error_reading.md, included verbatim.

usage: scripts/study_report.py STUDY_DIR [STUDY_DIR ...] REPORT_DIR [--command "the command(s) that produced them"]
Several STUDY_DIRs (e.g. `bendlab study --problems ...` run in parts) are reported together, each with its own
machine line.
"""
import argparse
import csv
import json
import math
import os
import shutil
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_runs(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("resolution", "dofs", "converged", "iterations", "skipped"):
            r[k] = int(r[k])
        for k in ("seconds", "evaluation_seconds", "linear_solve_seconds", "quantity", "reference", "error"):
            r[k] = float(r[k])
    return rows


def finite(x):
    return not (math.isnan(x) or math.isinf(x))


def pareto(points):
    """The non-dominated (seconds, error) points: no other point is both faster and more accurate."""
    front = []
    for p in sorted(points, key=lambda p: (p["seconds"], p["error"])):
        if not front or p["error"] < front[-1]["error"]:
            front.append(p)
    return front


def plot_problem(name, runs, path):
    patterns = sorted({r["pattern"] for r in runs if not r["skipped"]})
    fig, axes = plt.subplots(len(patterns), 2, figsize=(11, 3.2 * len(patterns)), squeeze=False)
    models = sorted({r["model"] for r in runs if not r["skipped"]})
    colours = {m: plt.cm.tab20(i / max(1, len(models) - 1)) for i, m in enumerate(models)}
    for row, pattern in enumerate(patterns):
        for col, (key, label) in enumerate((("seconds", "wall time to solution [s]"), ("dofs", "DOFs"))):
            ax = axes[row][col]
            for m in models:
                pts = sorted((r for r in runs if r["model"] == m and r["pattern"] == pattern and not r["skipped"]
                              and finite(r["error"]) and r["error"] > 0 and r[key] > 0),
                             key=lambda r: r["resolution"])
                if pts:
                    ax.loglog([p[key] for p in pts], [p["error"] for p in pts], "o-", ms=3, color=colours[m],
                              label=m)
            ax.set_xlabel(label)
            ax.set_ylabel("error")
            ax.set_title(f"{name}: {pattern}", fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
            if col == 1:
                ax.legend(fontsize=6, ncol=2, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def fmt(x, digits=3):
    if not finite(x):
        return "–"
    return f"{x:.{digits}g}"


def problem_section(problem, runs, png):
    out = [f"## {problem['name']}", "",
           f"- quantity: {problem['quantity']}",
           f"- reference: {problem['reference_source']}",
           f"- resolutions: {', '.join(str(n) for n in problem['resolutions'])}; wall time of the problem "
           f"{problem['seconds']:.0f} s", "", f"![{problem['name']}]({png})", ""]
    skipped = [r for r in runs if r["skipped"]]
    if skipped:
        out += ["Skipped:", ""] + [f"- `{r['model']}`: {r['note']}" for r in skipped] + [""]
    ns = problem["resolutions"]
    out += ["Error by resolution n; DOFs, iterations, wall time (evaluation + assembly / linear solves) at the "
            "finest n that ran (– = no finite error: see the failures below).", "",
            "| model | pattern | " + " | ".join(f"n = {n}" for n in ns) +
            " | DOFs | iterations | time [s] | eval [s] | linear [s] |",
            "|---|---|" + "---|" * (len(ns) + 5)]
    series = defaultdict(dict)
    for r in runs:
        if not r["skipped"]:
            series[(r["model"], r["pattern"])][r["resolution"]] = r
    for (model, pattern), by_n in series.items():
        last = by_n[max(by_n)]
        out.append(f"| {model} | {pattern} | " + " | ".join(fmt(by_n[n]["error"]) if n in by_n else "" for n in ns) +
                   f" | {last['dofs']} | {last['iterations']} | {fmt(last['seconds'])} | "
                   f"{fmt(last['evaluation_seconds'])} | {fmt(last['linear_solve_seconds'])} |")
    out.append("")
    failed = [r for r in runs if not r["skipped"] and not finite(r["error"])]
    if failed:
        out += ["Runs without a finite error:", ""]
        out += [f"- {r['model']} {r['pattern']} n = {r['resolution']}: {r['note']}" for r in failed]
        out.append("")
    out += ["Pareto front (time against error, all runs of a pattern; a point is on it when no run is both faster "
            "and more accurate):", "", "| pattern | front: model (n, time s, error) |", "|---|---|"]
    for pattern in sorted({r["pattern"] for r in runs if not r["skipped"]}):
        pts = [r for r in runs if r["pattern"] == pattern and not r["skipped"] and finite(r["error"])]
        front = pareto(pts)
        out.append(f"| {pattern} | " + "; ".join(f"{p['model']} ({p['resolution']}, {fmt(p['seconds'], 2)}, "
                                                 f"{fmt(p['error'], 2)})" for p in front) + " |")
    out.append("")
    if problem["name"] == "cylinder":
        out += orientation_table(runs)
    if problem["name"] == "cusick":
        notes = {r["note"].split("; reference", 1)[1] for r in runs if not r["skipped"] and "; reference" in r["note"]}
        out += ["DC and node count per run (the reference and its spread: reference" + "".join(sorted(notes)) + "):",
                "", "| model | mesh | n | DC | nodes | converged |", "|---|---|---|---|---|---|"]
        for r in runs:
            if not r["skipped"]:
                out.append(f"| {r['model']} | {r['pattern']} | {r['resolution']} | {fmt(r['quantity'], 4)} | "
                           f"{r['note'].split(';')[0].replace('nodes = ', '')} | {'yes' if r['converged'] else 'no'} |")
        out.append("")
    return out


def orientation_table(runs):
    """Dependence on mesh orientation: the ratio at 0° and 45° at the finest n, per model and mesh pattern."""
    out = ["Orientation: energy ratio at bending directions 0° and 45° to the grid at the finest n (a model that "
           "does not depend on the mesh orientation has equal ratios):", "",
           "| model | pattern | ratio 0° | ratio 45° | 45°/0° |", "|---|---|---|---|---|"]
    best = {}
    for r in runs:
        if r["skipped"] or "/" not in r["pattern"]:
            continue
        mesh, deg = r["pattern"].split("/")
        key = (r["model"], mesh, deg)
        if key not in best or r["resolution"] > best[key]["resolution"]:
            best[key] = r
    for (model, mesh) in sorted({(k[0], k[1]) for k in best}):
        a, b = best.get((model, mesh, "0deg")), best.get((model, mesh, "45deg"))
        if a and b:
            out.append(f"| {model} | {mesh} | {fmt(a['quantity'], 4)} | {fmt(b['quantity'], 4)} | "
                       f"{fmt(b['quantity'] / a['quantity'], 3)} |")
    out.append("")
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study_dirs", nargs="+")
    parser.add_argument("report_dir")
    parser.add_argument("--command", default="build/apps/bendlab study")
    args = parser.parse_args()
    metas = [(d, json.load(open(os.path.join(d, "meta.json")))) for d in args.study_dirs]
    os.makedirs(args.report_dir, exist_ok=True)
    data_dir = os.path.join(args.report_dir, "speed_vs_error")
    os.makedirs(data_dir, exist_ok=True)
    lines = ["# Speed against error", "",
             "Generated by `scripts/study_report.py` from the output of `bendlab study` — every number below is "
             "measured; do not edit by hand (the reading is docs/results/speed_vs_error_reading.md).", "",
             f"- command: `{args.command}`"]
    for d, meta in metas:
        m = meta["machine"]
        lines += [f"- run `{os.path.basename(os.path.normpath(d))}` ({', '.join(p['name'] for p in meta['problems'])}): "
                  f"{meta['started']} to {meta['finished']}, {meta['seconds']:.0f} s, {meta['runs']} runs"
                  f"{' (quick mode)' if meta['quick'] else ''}{'' if meta.get('complete', True) else ' (INCOMPLETE)'}; "
                  f"{meta['failed_checks']} failed checks",
                  f"  - machine: {m['cpu']}, {m['hardware_threads']} hardware threads, Linux {m['kernel']}, "
                  f"OMP_NUM_THREADS={m['OMP_NUM_THREADS']}, OMP_WAIT_POLICY={m['OMP_WAIT_POLICY']}; load average "
                  f"(1, 5, 15 min) before: {' '.join(meta['loadavg_before'].split()[:3])}, after: "
                  f"{' '.join(meta['loadavg_after'].split()[:3])}"]
    lines += ["", "The machine was shared with other work (see the load averages): times are comparable within a run, "
              "and between models, only roughly across runs.", "",
              "Data: `speed_vs_error/<problem>.csv` (one line per run: DOFs, converged, iterations, seconds, "
              "evaluation and linear-solve seconds, quantity, reference, error, note, reference source).", ""]
    reading = os.path.join(args.report_dir, "speed_vs_error_reading.md")
    if os.path.exists(reading):
        lines += [open(reading).read().rstrip(), ""]
    checks = []
    for d, meta in metas:
        for problem in meta["problems"]:
            src = os.path.join(d, problem["name"] + ".csv")
            runs = read_runs(src)
            shutil.copy(src, os.path.join(data_dir, problem["name"] + ".csv"))
            png = problem["name"] + ".png"
            plot_problem(problem["name"], runs, os.path.join(data_dir, png))
            lines += problem_section(problem, runs, "speed_vs_error/" + png)
        checks += open(os.path.join(d, "checks.txt")).read().splitlines()
    lines += ["## Checks", "", "```"] + checks + ["```", ""]
    with open(os.path.join(data_dir, "checks.txt"), "w") as f:
        f.write("\n".join(checks) + "\n")
    with open(os.path.join(args.report_dir, "speed_vs_error.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote", os.path.join(args.report_dir, "speed_vs_error.md"))


if __name__ == "__main__":
    sys.exit(main())
