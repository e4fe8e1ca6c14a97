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
mesh's converged drape (nested iteration), so the sequence follows one equilibrium.

Ring counts must be multiples of 5: only then is a ring exactly on the 9 cm support edge of the 15 cm disk.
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
    tag = (f"{model}_s{scene['mesh'].get('segments', 6)}_l{scene['solver'].get('load_steps', 1)}_g{grading:g}_"
           + (f"E{args.youngs_modulus:g}_" if args.youngs_modulus else "") + f"r{rings}_") + (f"mode{mode}" if mode else f"seed{seed}") + ("_nested" if args.nested else "")
    out = os.path.join(args.out, tag)
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "scene.json")
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
    with open(os.path.join(out, "log.txt"), "w") as log:
        rc = subprocess.call([args.bendlab, "run", path, "--out", out], stdout=log, stderr=subprocess.STDOUT)
    start = (f"mode {mode}" if mode else f"seed {seed}") + (f" from r{previous_rings}" if previous else "")
    try:
        with open(os.path.join(out, "result.json")) as f:
            r = json.load(f)
    except (OSError, ValueError):
        return f"| {model} | {rings} | {start} | failed (exit {rc}, see {out}/log.txt) | | | | | |", None
    # One solve reports under "solver"; load stepping reports its steps and the totals at the top level.
    s = r.get("solver") or {"status": r["status"], "seconds": r["seconds"],
                            "iterations": sum(step["iterations"] for step in r["load_steps"])}
    energy = sum(r["energies_J"].values())
    lam = r.get("stability", {}).get("eigenvalues_J_per_m2", [float("nan")])[0]
    c = r["cusick"]
    return (f"| {model} | {rings} | {start} | {c['drape_coefficient']:.4f} | {c['nodes']} | {energy * 1e3:.5f} | "
            f"{s['status']} {s['iterations']} | {lam:.2g} | {s['seconds']:.1f} |"), out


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
    p.add_argument("--max-iterations", type=int, default=2000)
    p.add_argument("--nested", action="store_true",
                   help="nested iteration: only the coarsest mesh starts from the mode or seed; each finer one "
                        "starts from the previous mesh's drape (initial_state.transfer), so all follow one drape")
    p.add_argument("--bendlab", default=os.path.join(ROOT, "build/apps/bendlab"))
    p.add_argument("--out", default="out/cusick_convergence")
    args = p.parse_args()
    for r in args.rings:
        if r % 5:
            sys.exit(f"cusick_convergence: --rings {r} is not a multiple of 5 (no ring on the 9 cm support edge)")
    print("| model | rings | start | DC | nodes | E [mJ] | solver | lambda_min [J/m^2] | time [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for model in args.models:
        starts = [(mode, 1) for mode in args.modes] + [(0, seed) for seed in args.seeds]
        if args.nested:
            for mode, seed in starts:
                previous, previous_rings = None, None
                for rings in sorted(args.rings):
                    row, previous = run(args, model, rings, mode, seed, previous, previous_rings)
                    previous_rings = rings
                    print(row, flush=True)
                    if previous is None:
                        break  # a failed run leaves nothing to continue from
        else:
            for rings in args.rings:
                for mode, seed in starts:
                    print(run(args, model, rings, mode, seed)[0], flush=True)


if __name__ == "__main__":
    main()
