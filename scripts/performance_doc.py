#!/usr/bin/python3
"""Writes docs/performance.md from the Google Benchmark JSON of scripts/bench (bench/results/<host>-*.json).

Every number in the page comes from those files: medians over the repetitions (per-element costs as CPU time of
one thread, assembly and linear solves as wall time). The prose around the tables states what the numbers mean
and is kept here, so that a re-run regenerates the whole page.
"""
import argparse
import json
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load(host, name):
    path = os.path.join(ROOT, "bench", "results", f"{host}-{name}.json")
    with open(path) as f:
        return json.load(f), os.path.relpath(path, ROOT)


def medians(data):
    """run_name -> the median aggregate entry (or the single run when there are no aggregates)."""
    out = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if b.get("error_occurred"):
            continue
        out[b["run_name"]] = b
    return out


def ns(b, key="cpu_time"):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b[key] * scale


def fmt_ns(t):
    return f"{t:.0f} ns" if t < 1e4 else f"{t / 1e3:.1f} µs"


def context_lines(data, path):
    c = data["context"]
    caches = ", ".join(f"L{x['level']} {x['size'] // 1024} KiB" for x in c.get("caches", []) if x["type"] != "Instruction")
    return (f"`{path}`: {c.get('date', '?')}, host {c.get('host_name', '?')}, {c.get('num_cpus', '?')} CPUs at "
            f"{c.get('mhz_per_cpu', '?')} MHz ({caches}); load average before → after the run: "
            f"{' '.join(map(str, c.get('load_avg', [])))} → {c.get('bendlab_load_average_after', '?')}")


def header(title, data, path, text, columns):
    """The lines that open a section: title, machine and load, explanation, table head."""
    return [f"## {title}", "", context_lines(data, path), "", text, "",
            "| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]


def element_section(data, path, title):
    m = medians(data)
    lines = [f"## {title}", "", context_lines(data, path), "",
             "Median CPU time per element. `core` is what the library runs (ElementEvaluator, "
             "src/energies/core/element_energy.hpp: ψ differentiated by the second-order scalar in the primitive "
             "variables of core/primitives.hpp — θ for the hinge, C = FᵀF for the triangle — whose own derivatives "
             "are closed forms); `hand` the hand-derived reference of bench/hand_derived.hpp, equal to the core to "
             "1e-10 relative (tests/energies/core/hand_derived.cpp) — for GH+03 the hand-written chain rule on the "
             "same closed-form θ derivatives, for StVK an independent derivation (P = FS and its derivative); the "
             "other strategies are those of bench/strategies.hpp, checked equal to the core by the same test. "
             "Command: `OMP_NUM_THREADS=1 build/bench/bench_elements --benchmark_repetitions=N "
             "--benchmark_report_aggregates_only=true` (scripts/bench).", "",
             "| quantity | GH+03 hinge | stvk triangle |", "|---|---|---|"]
    rows = [("value", "value"), ("gradient (Jet)", "gradient"), ("Hessian, hand-derived", "hessian/hand"),
            ("Hessian, core (closed-form primitive θ / C, second-order scalar for ψ, structured pull-back)",
             "hessian/core"),
            ("Hessian, second-order scalar through the primitive too, edge vectors / F (the core of 2026-12-14)",
             "hessian/second_order_base"),
            ("Hessian, nested Jets over edge vectors / F, dense pull-back (the core before that)",
             "hessian/nested_jet_reduced"),
            ("Hessian, nested Jets over all DOFs", "hessian/nested_jet_full"),
            ("one Hessian-vector product (Jet<Jet<double,W>,1>)", "hessian_vector/nested_jet_1"),
            ("Hessian + PSD projection, core", "hessian_psd/core"),
            ("PSD projection alone, Hessian in edge vectors / F (9×9 / 6×6), Cholesky test first", "psd/reduced"),
            ("PSD projection alone, in edge vectors / F, eigen-solver only", "psd/reduced_eigen_only"),
            ("PSD projection alone, full Hessian (12×12 / 9×9)", "psd/full")]
    t = {}
    for label, key in rows:
        cells = []
        for model in ("GH+03", "stvk"):
            b = m.get(f"{model}/{key}")
            t[(model, key)] = ns(b) if b else None
            cells.append(fmt_ns(ns(b)) if b else "—")
        lines.append(f"| {label} | {cells[0]} | {cells[1]} |")
    lines += ["", "| goal (issue 7) | GH+03 hinge | stvk triangle | target |", "|---|---|---|---|"]

    def ratio(a, b):
        return f"{t[a] / t[b]:.2f}" if t.get(a) and t.get(b) else "—"

    lines.append("| core Hessian / hand-derived Hessian | " + " | ".join(
        ratio((mo, "hessian/core"), (mo, "hessian/hand")) for mo in ("GH+03", "stvk")) + " | ≤ 1.5 |")
    lines.append("| the core of 2026-12-14 (AD through the primitive) / hand-derived | " + " | ".join(
        ratio((mo, "hessian/second_order_base"), (mo, "hessian/hand")) for mo in ("GH+03", "stvk")) + " | — |")
    lines.append("| nested Jets over edge vectors / F / hand-derived | " + " | ".join(
        ratio((mo, "hessian/nested_jet_reduced"), (mo, "hessian/hand")) for mo in ("GH+03", "stvk")) + " | — |")
    psd = []
    for mo in ("GH+03", "stvk"):
        a, b = t.get((mo, "hessian_psd/core")), t.get((mo, "hessian/core"))
        psd.append(f"{(a - b) / b:.2f}" if a and b else "—")
    lines.append(f"| PSD cost, core: (Hessian+PSD − Hessian) / Hessian | {psd[0]} | {psd[1]} | ≤ 0.5 |")
    lines += ["", "All strategies share one translation unit in bench_elements, where GCC inlines Jet code less "
              "than in a model's own TU (docs/design.md, \"Build facts\"), so the nested-Jet numbers here are "
              "higher than they would be alone. The fixtures are randomly deformed elements with both tension and compression, so their "
              "Hessians in edge vectors / F are indefinite and the Cholesky test never spares the eigen-solve of "
              "the `psd/` rows (which is what the core paid before the primitives; it now projects ψ″ (1 × 1) or "
              "the 3 × 3 ∇²ψ(C) and a 2 × 2 stress, core/primitives.hpp)."]
    return lines


def models_section(data, path, title):
    """One row per catalogue model (bench/model_elements.cpp), in registry order: its term's cost per element."""
    m = medians(data)
    lines = header(title, data, path,
                   "bench/model_elements.cpp: every model of the registry, its term built on a 24 × 24-cell jittered "
                   "sheet (bench/model_sheet.hpp: 24 cm, gently curved rest, or flat for the models that refuse a "
                   "curved one; deformed by a tighter roll in another direction and ±0.5 mm of noise). Each time is "
                   "the median CPU time of one evaluation of the whole term divided by its number of elements "
                   "(1 / items_per_second), so it includes the scatter into the global gradient and into a bound "
                   "Hessian pattern (TermBase::add_hessian) — what assembly pays per element on one thread. A "
                   "model with several element kinds (the one-ring and Loop-patch buckets) is timed per element of "
                   "its term. BWH+06 and KP-linear are quadratic terms (core/quadratic_term.hpp: value, gradient "
                   "and Hessian from constant matrices assembled once: Q and Q⁺, the sum of the projected element "
                   "Hessians); BMF03 is a force model, timed for its force and force Jacobian. Command: "
                   "`build/bench/bench_models --benchmark_repetitions=N --benchmark_report_aggregates_only=true` "
                   "(scripts/bench; the program runs one thread whatever OMP_NUM_THREADS says).",
                   ["model", "stencil", "stencil vertices", "elements", "rest", "value", "gradient", "Hessian",
                    "Hessian + PSD", "PSD cost (H+PSD − H) / H"])
    per_element = {}
    info = {}
    for name, b in m.items():
        f = re.match(r"model/(.+)/(value|gradient|hessian|hessian_psd|force|force_jacobian)$", name)
        if not f or not b.get("items_per_second"):
            continue
        model, quantity = f.groups()
        per_element[(model, quantity)] = 1e9 / b["items_per_second"]
        rest, _, stencil = b.get("label", "").partition(" rest: ")
        info.setdefault(model, (stencil.replace("|", "\\|") or "?", rest or "?", int(b["stencil_vertices"]),
                                int(b["elements"])))

    def cell(model, quantity, prefix=""):
        t = per_element.get((model, quantity))
        return prefix + fmt_ns(t) if t is not None else "—"

    for model, (stencil, rest, vertices, elements) in info.items():
        if (model, "force") in per_element:
            cells = [cell(model, "force", "force "), "—", cell(model, "force_jacobian", "Jacobian "), "—", "—"]
        else:
            h, p = per_element.get((model, "hessian")), per_element.get((model, "hessian_psd"))
            cells = [cell(model, "value"), cell(model, "gradient"), cell(model, "hessian"),
                     cell(model, "hessian_psd"), f"{(p - h) / h:.2f}" if h and p else "—"]
        lines.append(f"| {model} | {stencil} | {vertices} | {elements:,} | {rest} | " + " | ".join(cells) + " |")
    return lines


def assembly_section(data, path, title):
    m = medians(data)
    lines = header(title, data, path,
             "bench/assembly.cpp: a regular 1 m × 1 m sheet at a smooth ripple; the Hessian pattern is built once "
             "and its values written in place (Objective::hessian); median wall time of one evaluation. Memory: "
             "`Hessian MB` is the compressed matrix (8-byte values + 4-byte row indices), `peak RSS` the process "
             "maximum after the run (it includes the mesh, topology, per-element rest data and the larger sheets "
             "built before).",
             ["faces", "PSD", "1 thread", "2 threads", "speed-up", "Hessian nonzeros", "Hessian MB", "peak RSS MB"])
    runs = {}
    for name, b in m.items():
        f = re.search(r"faces:(\d+)/threads:(\d+)/psd:(\d)", name)
        if f:
            runs[tuple(map(int, f.groups()))] = b
    for faces in sorted({k[0] for k in runs}):
        for p in (0, 1):
            one, two = runs.get((faces, 1, p)), runs.get((faces, 2, p))
            if not one or not two:
                continue
            t1, t2 = ns(one, "real_time") / 1e6, ns(two, "real_time") / 1e6
            lines.append(f"| {int(one['faces']):,} | {'yes' if p else 'no'} | {t1:.1f} ms | {t2:.1f} ms | "
                         f"{t1 / t2:.2f} | {int(one['hessian_nnz']):,} | {one['hessian_MB']:.0f} | "
                         f"{one['peak_rss_MB']:.0f} |")
    return lines


def linear_section(data, path, title):
    m = medians(data)
    names = ["cholmod-simplicial", "cholmod-supernodal", "eigen-ldlt", "cg (diagonal)"]
    lines = header(title, data, path,
             "bench/linear_solvers.cpp: A = H_psd + M/Δt² of the benchmark sheet (Δt = 0.01 s), 2 threads; "
             "median wall time. `refactorize` reuses the symbolic analysis (what every Newton iteration and time "
             "step after the first pays; LinearSolver does this whenever the pattern is unchanged).",
             ["DOFs", "nonzeros", "solver", "analyze + factorize", "refactorize", "solve", "CG iterations"])
    rows = {}
    for name, b in m.items():
        f = re.match(r"(\w+)/solver:(\d)/dofs:(\d+)", name)
        if f:
            rows.setdefault((int(f.group(3)), int(f.group(2))), {})[f.group(1)] = b
    for (dofs, solver) in sorted(rows):
        r = rows[(dofs, solver)]
        any_b = next(iter(r.values()))

        def t(k):
            return f"{ns(r[k], 'real_time') / 1e6:.1f} ms" if k in r else "—"
        it = int(r["solve"]["cg_iterations"]) if "solve" in r and solver == 3 else ""
        lines.append(f"| {int(any_b['dofs']):,} | {int(any_b['nnz']):,} | {names[solver]} | {t('analyze_factorize')} | "
                     f"{t('refactorize')} | {t('solve')} | {it} |")
    return lines


# Template placeholder, JSON name (bench/results/<host>-<name>.json), section title, generator.
SECTIONS = [
    ("ELEMENTS", "elements", "Per-element derivatives (one thread)", element_section),
    ("MODELS", "models", "Per-element cost of every model (one thread)", models_section),
    ("ASSEMBLY", "assembly", "Assembly: energy + gradient + Hessian of a sheet (StVK + GH+03)", assembly_section),
    ("LINEAR", "linear_solvers", "Newton linear solves on cloth Hessians", linear_section),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--host", required=True)
    parser.add_argument("--output", required=True)
    args = parser.parse_args()
    with open(os.path.join(ROOT, "scripts", "performance_doc.md.in")) as f:
        template = f.read()
    sections = {}
    for key, name, title, fn in SECTIONS:
        try:
            data, path = load(args.host, name)
            sections[key] = "\n".join(fn(data, path, title))
        except FileNotFoundError as e:
            sections[key] = (f"## {title}\n\nNot measured yet: `{os.path.relpath(e.filename, ROOT)}` is missing; "
                             "run scripts/bench.")
    for key, text in sections.items():
        template = template.replace("@" + key + "@", text)
    with open(os.path.join(ROOT, args.output), "w") as f:
        f.write(template)


if __name__ == "__main__":
    main()
