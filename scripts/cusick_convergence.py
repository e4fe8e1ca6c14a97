#!/usr/bin/env python3
"""Cusick drape under mesh refinement: DC, node count and total energy of each equilibrium (docs/scenes.md,
"Drape convergence").

Runs examples/scenes/cusick_drape.json with its bending model, ring count and start changed, one run per
(model, rings, start), and prints one table row per run. A start is either "mode N" (initial_state
perturbation_mode N: a 1 mm cos(N phi) perturbation, which seeds an N-node drape and follows it under
refinement) or "seed S" (the scene's 1 mm uniform random perturbation with seed S: which node counts occur).

    nice -n 10 scripts/cusick_convergence.py --models KL-midedge --rings 10 15 20 --modes 6 7 8 9 10 --out out/conv
    nice -n 10 scripts/cusick_convergence.py --models KL-midedge --rings 10 20 30 40 --modes 8 --nested

With --nested only the coarsest mesh starts from the mode or seed; every finer one starts from the previous
mesh's converged drape (nested iteration), so the sequence follows one equilibrium. With --from RUN every mesh
starts from that one run's drape (finer and coarser meshes alike), with the whole load at once: each mesh then
finds the equilibrium nearest one shape, whatever its own load path would have snapped to.

Ring counts must be multiples of 5: only then is a ring exactly on the 9 cm support edge of the 15 cm disk.
With --annulus the specimen is a polar lattice instead (docs/scenes.md, "Drape convergence"); --rings then counts
the radial cells outside the support, and any count puts a ring on its edge.

    nice -n 10 scripts/cusick_convergence.py --annulus --rings 16 24 32 40 48 --from RUN --psd shift
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(args, model, rings, mode, seed, previous=None, previous_rings=None):
    with open(os.path.join(ROOT, "examples/scenes/cusick_drape.json")) as f:
        scene = json.load(f)
    scene["mesh"]["rings"] = rings
    if args.segments is not None:
        scene["mesh"]["segments"] = args.segments
    if args.grading is not None:
        scene["mesh"]["grading"] = {"radius": 0.09, "exponent": args.grading}
    if args.annulus:  # `rings` radial cells from the 9 cm edge to the rim, one more inside it for the clamp
        disk = scene["mesh"]
        scene["mesh"] = {"generator": "annulus", "inner_radius": 0.09 - 0.06 / rings, "radius": 0.15,
                         "rings": rings + 1, "segments": args.segments or 20 * rings}
        if args.true_clamp:  # the specimen starts at the support edge; its inner boundary is the clamp line
            scene["mesh"].update({"inner_radius": 0.09, "rings": rings})
            del scene["constraints"]["clamp_disks"]
            scene["constraints"]["supports"] = [{"type": "clamp", "boundary": "inner"}]
        if "grading" in disk:
            scene["mesh"]["grading"] = disk["grading"]
    if args.absolute_gradient_tolerance is not None:
        scene["solver"]["absolute_gradient_tolerance"] = args.absolute_gradient_tolerance
    if args.psd is not None:
        scene["solver"]["psd"] = args.psd
    if args.load_steps is not None:
        scene["solver"]["load_steps"] = args.load_steps
    if args.youngs_modulus:
        scene["material"]["youngs_modulus"] = args.youngs_modulus
    scene["energies"] = [{"model": "stvk"}, {"model": model}]
    if previous:  # nested iteration: continue the coarser mesh's drape, no new perturbation
        scene["initial_state"] = {"transfer": {"rest_obj": os.path.abspath(os.path.join(previous, "rest.obj")),
                                               "positions_obj": os.path.abspath(os.path.join(previous, "final.obj"))}}
    else:
        scene["initial_state"] = {"perturbation": 1e-3, "seed": seed, "perturbation_mode": mode}
    scene["solver"]["max_iterations"] = args.max_iterations
    if previous:
        scene["solver"]["load_steps"] = 1  # the transferred drape already carries the whole load
    scene["outputs"]["vtk"] = False
    scene["outputs"]["obj"] = True  # for pictures, and the next mesh of --nested starts from rest.obj, final.obj
    grading = scene["mesh"].get("grading", {}).get("exponent", 1)
    start_tag = (f"from_r{previous_rings}" if args.start_from else (f"mode{mode}" if mode else f"seed{seed}")
                 + ("_nested" if args.nested else ""))
    tag = (("annulus_" if args.annulus else "") + ("clamp_" if args.true_clamp else "") + f"{model}_s{scene['mesh'].get('segments', 6)}_l{scene['solver'].get('load_steps', 1)}_g{grading:g}_"
           + (f"E{args.youngs_modulus:g}_" if args.youngs_modulus else "") + f"r{rings}_" + start_tag)
    out = os.path.join(args.out, tag)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
    # The run writes its own directory (replaced as a whole at its end: docs/scenes.md), beside the scene and the
    # log; an unconverged run's goes to run.failed/.
    run_dir = os.path.join(out, "run")
    with open(os.path.join(out, "log.txt"), "w") as log:
        rc = subprocess.call([args.bendlab, "run", path, "--out", run_dir], stdout=log, stderr=subprocess.STDOUT)
    if not os.path.exists(os.path.join(run_dir, "result.json")):
        run_dir += ".failed"
    start = (f"r{previous_rings}'s drape" if args.start_from else
             (f"mode {mode}" if mode else f"seed {seed}") + (f" from r{previous_rings}" if previous else ""))
    try:
        with open(os.path.join(run_dir, "result.json")) as f:
            r = json.load(f)
    except (OSError, ValueError):
        return f"| {model} | {rings} | {start} | failed (exit {rc}, see {out}/log.txt) | | | | | |", None
    # One solve reports under "solver"; load stepping reports its steps and the totals at the top level.
    s = r.get("solver") or {"status": r["status"], "seconds": r["seconds"],
                            "iterations": sum(step["iterations"] for step in r["load_steps"])}
    energy = sum(r["energies_J"].values())
    # A minimum whose smallest eigenvalues Lanczos could not separate reports none (docs/solvers.md, Stability).
    lam = (r.get("stability", {}).get("eigenvalues_J_per_m2") or [float("nan")])[0]
    c = r["cusick"]
    return (f"| {model} | {rings} | {start} | {c['drape_coefficient']:.4f} | {c['nodes']} | {energy * 1e3:.5f} | "
            f"{s['status']} {s['iterations']} | {lam:.2g} | {s['seconds']:.1f} |"), run_dir


def run_rings(run_dir):
    """The mesh.rings of an earlier run: its output directory (rest.obj, final.obj) lies beside its scene.json."""
    with open(os.path.join(os.path.dirname(os.path.normpath(run_dir)), "scene.json")) as f:
        return json.load(f)["mesh"]["rings"]


def richardson(n, f):
    """Fits f(n) = f_inf - C n^-p exactly through the last three (resolution, value) pairs, n increasing (h ~ 1/n).
    Returns (p, f_inf, gci): the observed order, the extrapolated value, and Roache's grid convergence index of
    the finest value, 1.25 |f3 - f2| / ((n3/n2)^p - 1) (P. J. Roache, J. Fluids Eng. 116:405, 1994; I. B. Celik et
    al., J. Fluids Eng. 130:078001, 2008, for unequal refinement ratios). None when the last two changes differ in
    sign (oscillating: no order can be fitted)."""
    (n1, n2, n3), (f1, f2, f3) = n[-3:], f[-3:]
    ratio = (f2 - f1) / (f3 - f2)
    if not ratio > 0:
        return None
    g = lambda p: (n1 ** -p - n2 ** -p) / (n2 ** -p - n3 ** -p) - ratio  # increasing in p
    lo, hi = 1e-3, 20.0
    if g(lo) > 0 or g(hi) < 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(mid) < 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    c = (f3 - f2) / (n2 ** -p - n3 ** -p)
    return p, f3 + c * n3 ** -p, 1.25 * abs(f3 - f2) / ((n3 / n2) ** p - 1)


def report_extrapolation(model, results):
    if len(results) < 3:
        print(f"\n{model}: fewer than three converged runs, no extrapolation")
        return
    fit = richardson([r for r, _ in results], [dc for _, dc in results])
    if fit is None:
        print(f"\n{model}: the last two DC changes do not shrink monotonically: no order can be fitted")
        return
    p, dc, gci = fit
    rings = [r for r, _ in results][-3:]
    print(f"\n{model}, rings {rings}: observed order p = {p:.2f}, Richardson DC = {dc:.4f}, "
          f"GCI of the finest (rings {rings[-1]}) = {gci:.4f}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--models", nargs="+", default=["KL-midedge"])
    p.add_argument("--rings", nargs="+", type=int, default=[10, 15, 20])
    p.add_argument("--modes", nargs="*", type=int, default=[], help="cos(N phi) starts")
    p.add_argument("--seeds", nargs="*", type=int, default=[], help="random starts")
    p.add_argument("--segments", type=int, default=None,
                   help="mesh.segments (default: the scene's): ring k has segments*k vertices, so the mesh has "
                        "segments-fold rotational symmetry")
    p.add_argument("--load-steps", type=int, default=None,
                   help="solver.load_steps (default: the scene's): gravity in this many increments")
    p.add_argument("--grading", type=float, default=None,
                   help="mesh.grading exponent p (default: the scene's; 1: uniform rings): rings crowded towards the "
                        "9 cm support edge, where the drape has a boundary layer")
    p.add_argument("--youngs-modulus", type=float, default=None,
                   help="material.youngs_modulus in Pa (default: the scene's): the membrane stiffness E h")
    p.add_argument("--annulus", action="store_true",
                   help="mesh the specimen as a polar lattice (generator annulus) instead of the disk: RINGS radial "
                        "cells from the 9 cm support edge to the rim plus one inside it for the clamp, 20*RINGS "
                        "vertices per ring (--segments overrides), the scene's grading")
    p.add_argument("--true-clamp", action="store_true",
                   help="with --annulus: the specimen starts at the 9 cm support edge and is clamped on its inner "
                        "boundary (constraints.supports, one row; for the director shells, whose boundary directors "
                        "are then held at rest) instead of by two rows of a disk")
    p.add_argument("--psd", default=None, help="solver.psd (default: the scene's)")
    p.add_argument("--absolute-gradient-tolerance", type=float, default=None,
                   help="solver.absolute_gradient_tolerance in J/m (default: the scene's)")
    p.add_argument("--max-iterations", type=int, default=2000)
    p.add_argument("--nested", action="store_true",
                   help="nested iteration: only the coarsest mesh starts from the mode or seed; each finer one "
                        "starts from the previous mesh's drape (initial_state.transfer), so all follow one drape")
    p.add_argument("--from", dest="start_from", metavar="RUN", default=None,
                   help="start every mesh from this earlier run's drape (its output directory, with rest.obj and "
                        "final.obj; initial_state.transfer, one load step) instead of a mode or seed")
    p.add_argument("--continue-from", metavar="RUN", default=None,
                   help="with --nested: the first mesh starts from this earlier run's drape (its output directory, "
                        "beside its scene.json) instead of the mode or seed, continuing an interrupted chain")
    p.add_argument("--extrapolate", action="store_true",
                   help="after the table: the observed order, Richardson-extrapolated DC and its grid convergence "
                        "index from the three finest runs (one start; h taken as 1/rings)")
    p.add_argument("--bendlab", default=os.path.join(ROOT, "build/apps/bendlab"))
    p.add_argument("--out", default="out/cusick_convergence")
    args = p.parse_args()
    if args.true_clamp and not args.annulus:
        sys.exit("cusick_convergence: --true-clamp needs --annulus (only the annulus has the support edge as a boundary)")
    for r in [] if args.annulus else args.rings:
        if r % 5:
            sys.exit(f"cusick_convergence: --rings {r} is not a multiple of 5 (no ring on the 9 cm support edge)")
    print("| model | rings | start | DC | nodes | E [mJ] | solver | lambda_min [J/m^2] | time [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    if args.start_from:
        if args.nested:
            sys.exit("cusick_convergence: --from and --nested exclude each other (one start shape, or a chain)")
        source_rings = run_rings(args.start_from)
        for model in args.models:
            results = []
            for rings in args.rings:
                row, out = run(args, model, rings, 0, 1, args.start_from, source_rings)
                print(row, flush=True)
                if out:
                    with open(os.path.join(out, "result.json")) as f:
                        results.append((rings, json.load(f)["cusick"]["drape_coefficient"]))
            if args.extrapolate:
                report_extrapolation(model, sorted(results))
        return
    for model in args.models:
        starts = [(mode, 1) for mode in args.modes] + [(0, seed) for seed in args.seeds]
        if args.nested:
            for mode, seed in starts:
                previous, previous_rings, results = None, None, []
                if args.continue_from:  # the chain goes on from an earlier run's drape
                    previous, previous_rings = args.continue_from, run_rings(args.continue_from)
                for rings in sorted(args.rings):
                    row, previous = run(args, model, rings, mode, seed, previous, previous_rings)
                    previous_rings = rings
                    print(row, flush=True)
                    if previous is None:
                        break  # a failed run leaves nothing to continue from
                    with open(os.path.join(previous, "result.json")) as f:
                        results.append((rings, json.load(f)["cusick"]["drape_coefficient"]))
                if args.extrapolate:
                    report_extrapolation(model, results)
        else:
            for rings in args.rings:
                for mode, seed in starts:
                    print(run(args, model, rings, mode, seed)[0], flush=True)


if __name__ == "__main__":
    main()
