#!/usr/bin/python3
"""Hostile-input and fault cases of the `bendlab` tool (issue 19), one ctest test per case (tests/cli/CMakeLists.txt).

Each case runs the tool as a careless or hostile user would and asserts three things: the exit code (0 converged,
1 a check failed or the solve did not converge, 2 bad input, 3 internal error, 130 interrupted), a fragment of the
message, and the state of the output directory afterwards (what exists, what the previous result still holds).
The scenes are small (tests/cli/hostile/disk.json: 61 vertices, converges in well under a second), so every case
runs in seconds.

    hostile.py --bendlab BUILD/apps/bendlab --work SCRATCH_DIR CASE
"""
import argparse
import json
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DISK = os.path.join(HERE, "hostile", "disk.json")
SKIP = 77  # ctest SKIP_RETURN_CODE

CASES = {}


def case(function):
    CASES[function.__name__] = function
    return function


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


def run(args, expect, message, timeout=60):
    """Runs bendlab with `args`; asserts the exit code and that stdout+stderr match the regex `message`."""
    p = subprocess.run([BENDLAB] + args, capture_output=True, text=True, timeout=timeout, cwd=WORK)
    output = p.stdout + p.stderr
    check(p.returncode == expect, f"exit code {p.returncode}, expected {expect}\n{output}")
    check(re.search(message, output), f"output does not match {message!r}:\n{output}")
    return output


def scene(path, **changes):
    """The disk scene with top-level keys replaced (None deletes), written to WORK/path; returns the path."""
    with open(DISK) as f:
        s = json.load(f)
    for key, value in changes.items():
        if value is None:
            s.pop(key, None)
        else:
            s[key] = value
    full = os.path.join(WORK, path)
    with open(full, "w") as f:
        json.dump(s, f)
    return full


def result(directory):
    with open(os.path.join(WORK, directory, "result.json")) as f:
        return json.load(f)


def exists(path):
    return os.path.exists(os.path.join(WORK, path))


def previous_result(out):
    """A converged run into `out` (the previous result a failing run must not touch); returns its result.json."""
    run(["run", DISK, "--out", out], 0, r"status: converged")
    return result(out)


def only_previous_left(out, previous):
    """`out` still holds exactly the previous converged run, and no temporary directory is left beside it."""
    check(result(out) == previous, f"{out}/result.json changed")
    check(sorted(os.listdir(os.path.join(WORK, out))) == ["final.obj", "final.vtk", "rest.obj", "result.json"],
          f"{out} holds {sorted(os.listdir(os.path.join(WORK, out)))}")
    leftovers = [n for n in os.listdir(WORK) if ".tmp-" in n]
    check(not leftovers, f"temporary directories left: {leftovers}")


# --- exit codes and honest statuses -------------------------------------------------------------------------------

@case
def converged_exit_0():
    run(["run", DISK, "--out", "o"], 0, r"status: converged")
    check(result("o")["status"] == "converged" and result("o")["usable"], "result.json: converged, usable")
    check(not exists("o.failed") and not exists("o.interrupted"), "no sibling directories")


@case
def iteration_limit_exit_1():
    previous = previous_result("o")
    s = scene("s.json", solver={"max_iterations": 2})
    run(["run", s, "--out", "o"], 1, r"status: iteration-limit[\s\S]*not converged: o was left as it was")
    check(result("o.failed")["status"] == "iteration-limit", "o.failed/result.json says iteration-limit")
    only_previous_left("o", previous)


@case
def huge_point_load_not_converged():
    # 1e300 N: |g| overflows; a convergence test on it (inf <= inf) used to pass at iteration 0.
    s = scene("s.json", loads={"point_loads": [{"vertex": 60, "force": [0, 0, 1e300]}]})
    run(["run", s, "--out", "o"], 1, r"numerical-error[\s\S]*loads too large")
    r = result("o.failed")
    check(r["status"] == "numerical-error" and not r["usable"], "o.failed: numerical-error, not usable")
    check(not exists("o"), "no o/ written")


@case
def overflowing_loads_bad_input():
    s = scene("s.json", loads={"point_loads": [{"vertex": 60, "force": [0, 0, 1e308]}, {"vertex": 60, "force": [0, 0, 1e308]}]})
    run(["run", s, "--out", "o"], 2, r"loads: the total dead load \|f\| = inf N overflows")


@case
def nlopt_failing_at_first_iteration_not_usable():
    # A 1e12 N load: the gradient back end cannot take a first step; the start is not a usable result and the
    # stability check must not call it a minimum.
    s = scene("s.json", loads={"point_loads": [{"vertex": 60, "force": [0, 0, 1e12]}]},
              solver={"backend": "nlopt-lbfgs", "max_iterations": 50, "stability": True})
    # Measured: NLopt's line search fails at iteration 0 (13 evaluations, result -1).
    out = run(["run", s, "--out", "o"], 1, r"status: line-search-failed[\s\S]*no iteration was accepted")
    r = result("o.failed")
    check(r["solver"]["iterations"] == 0 and not r["usable"], "failed at its first iteration: not usable")
    check("stability" not in r and "minimum" not in out, "no stability check on an unusable state")


@case
def unknown_command_names_itself():
    run(["frobnicate"], 2, r"unknown command 'frobnicate'; valid commands: models, .*run")


@case
def help_lists_exit_codes():
    run(["--help"], 0, r"Exit codes: 0 success.*130 interrupted")
    run(["run", "--help"], 0, r"Exit codes: 0 success.*130 interrupted")


# --- output integrity ---------------------------------------------------------------------------------------------

@case
def out_is_a_file():
    open(os.path.join(WORK, "f"), "w").close()
    run(["run", DISK, "--out", "f"], 2, r"output directory 'f' exists and is not a directory")
    check(os.path.isfile(os.path.join(WORK, "f")), "the file is untouched")


@case
def out_below_a_file():
    open(os.path.join(WORK, "f"), "w").close()
    run(["run", DISK, "--out", "f/sub"], 2, r"cannot create its parent 'f': Not a directory")


@case
def out_empty():
    run(["run", DISK, "--out", ""], 2, r"--out is empty")


@case
def out_parent_not_writable():
    if os.geteuid() == 0:
        print("skipped: root ignores directory permissions")
        sys.exit(SKIP)
    os.mkdir(os.path.join(WORK, "ro"))
    os.chmod(os.path.join(WORK, "ro"), stat.S_IRUSR | stat.S_IXUSR)
    try:
        run(["run", DISK, "--out", "ro/o"], 2, r"cannot create a directory in 'ro'.*Permission denied")
    finally:
        os.chmod(os.path.join(WORK, "ro"), stat.S_IRWXU)


@case
def rerun_replaces_whole_directory():
    # A stale file (an old frame, say) must not survive into a new run's directory.
    previous_result("o")
    open(os.path.join(WORK, "o", "frame_9999.obj"), "w").close()
    run(["run", DISK, "--out", "o"], 0, r"status: converged")
    check(not exists("o/frame_9999.obj"), "the old directory's files are gone")
    check(not [n for n in os.listdir(WORK) if ".tmp-" in n], "no temporary directory left")


@case
def late_scene_error_keeps_previous():
    # An error found after the output directory exists (here an OBJ start state that cannot be read) leaves the
    # previous result intact and the failed run's files, with result.json saying why, in o.failed/.
    previous = previous_result("o")
    s = scene("s.json", initial_state={"positions_obj": "missing.obj"})
    run(["run", s, "--out", "o"], 2, r"missing\.obj")
    r = result("o.failed")
    check(r["status"] == "error" and "missing.obj" in r["message"], "o.failed/result.json says error and why")
    only_previous_left("o", previous)


@case
def converged_run_clears_stale_failed():
    s = scene("s.json", solver={"max_iterations": 2})
    run(["run", s, "--out", "o"], 1, r"iteration-limit")
    check(exists("o.failed"), "o.failed written")
    run(["run", DISK, "--out", "o"], 0, r"converged")
    check(not exists("o.failed"), "the stale o.failed is removed by a converged run")


@case
def concurrent_runs_never_mix():
    procs = [subprocess.Popen([BENDLAB, "run", DISK, "--out", "o"], cwd=WORK, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL) for _ in range(3)]
    codes = [p.wait(timeout=60) for p in procs]
    check(codes == [0, 0, 0], f"exit codes {codes}")
    check(sorted(os.listdir(os.path.join(WORK, "o"))) == ["final.obj", "final.vtk", "rest.obj", "result.json"],
          "one run's files")
    check(not [n for n in os.listdir(WORK) if ".tmp-" in n], "no temporary directory left")


# --- input guards -------------------------------------------------------------------------------------------------

@case
def scene_is_a_directory():
    run(["run", WORK + "/", "--out", "o"], 2, r"is a directory, not a scene file")


@case
def scene_is_dev_zero():
    run(["run", "/dev/zero", "--out", "o"], 2, r"'/dev/zero' is not a regular file", timeout=10)


@case
def scene_is_a_fifo():
    fifo = os.path.join(WORK, "fifo.json")
    os.mkfifo(fifo)
    run(["run", fifo, "--out", "o"], 2, r"is not a regular file", timeout=10)


@case
def mesh_is_dev_zero():
    s = scene("s.json", mesh={"generator": "obj", "path": "/dev/zero"})
    run(["run", s, "--out", "o"], 2, r"/dev/zero: is not a regular file", timeout=10)


@case
def scene_too_large():
    path = os.path.join(WORK, "big.json")
    with open(path, "w") as f:
        f.write('{"name": "' + "x" * (17 << 20) + '"}')
    run(["run", path, "--out", "o"], 2, r"bytes, more than the 16777216 a scene file may have")


@case
def deeply_nested_json():
    path = os.path.join(WORK, "nested.json")
    with open(path, "w") as f:
        f.write('{"name": ' + "[" * 100000 + "]" * 100000 + "}")
    run(["run", path, "--out", "o"], 2, r"nested deeper than 64 levels")


@case
def bad_value_excerpt_is_bounded():
    # A wrong type whose value is large: the message quotes a bounded excerpt, not the whole value.
    s = scene("s.json", name=[[[[list(range(1000))]]]])
    output = run(["run", s, "--out", "o"], 2, r"name: expected a string, got array \[\[\[\[…\]\]\]\]")
    check(len(output) < 600, f"message of {len(output)} characters")


@case
def huge_seed_reported_as_written():
    s = scene("s.json", initial_state={"perturbation": 1e-3, "seed": 18446744073709551615})
    run(["run", s, "--out", "o"], 2, r"initial_state\.seed: 18446744073709551615 is outside the valid range")


@case
def missing_scene():
    run(["run", "no_such.json", "--out", "o"], 2, r"cannot read the scene file 'no_such.json': no such file")


# --- derived quantities and geometry ------------------------------------------------------------------------------

@case
def bending_stiffness_overflows():
    s = scene("s.json", material={"youngs_modulus": 1e300, "thickness": 1e10})
    run(["run", s, "--out", "o"], 2, r"material: the bending stiffness D = E h\^3/\(12\(1 - nu\^2\)\) = inf N m overflows")


@case
def bending_stiffness_underflows():
    s = scene("s.json", material={"thickness": 1e-300})
    run(["run", s, "--out", "o"], 2, r"material: the bending stiffness .* underflows")


@case
def overflowing_width_is_not_a_sliver():
    s = scene("s.json", mesh={"generator": "rectangle", "width": 1e300, "height": 0.1, "nx": 2, "ny": 2})
    run(["run", s, "--out", "o"], 2, r"mesh\.width: 1e\+300 is outside the valid range")


@case
def cusick_support_outside_specimen():
    s = scene("s.json", outputs={"cusick": {"support_radius": 0.5}})
    run(["run", s, "--out", "o"], 2, r"outputs\.cusick\.support_radius: 0\.5 m is not inside the specimen")
    check(not exists("o"), "nothing in o/")


@case
def obstacle_crossing_start_state():
    s = scene("s.json", obstacles=[{"type": "plane", "point": [0, 0, 0.01], "normal": [0, 0, 1]}])
    run(["run", s, "--out", "o"], 2, r"obstacles\[0\]: initial state infeasible: start vertex \d+")


# --- signals ------------------------------------------------------------------------------------------------------

def interrupt(scene_path, sig, wait_for):
    """Starts a run, sends `sig` once its log shows `wait_for`, returns (exit code, output)."""
    p = subprocess.Popen([BENDLAB, "run", scene_path, "--out", "o"], cwd=WORK, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    lines = []
    deadline = time.time() + 60
    for line in p.stdout:
        lines.append(line)
        if re.search(wait_for, line):
            p.send_signal(sig)
            break
        check(time.time() < deadline, "the run did not reach the point to interrupt")
    rest, _ = p.communicate(timeout=60)
    return p.returncode, "".join(lines) + rest


def long_dynamics(path, method):
    # 4000 frames of a falling disk: far longer than the test waits, so the signal always arrives mid-run.
    return scene(path, integrator={"method": method, "dt": 1e-4, "frames": 4000, "steps_per_frame": 1},
                 outputs={"vtk": False, "frames": False})


@case
def sigterm_symplectic_euler():
    previous = previous_result("o")
    code, output = interrupt(long_dynamics("s.json", "symplectic-euler"), signal.SIGTERM, r"^\s+5\s")
    check(code == 130, f"exit code {code}\n{output}")
    r = result("o.interrupted")
    check(r["status"] == "interrupted" and exists("o.interrupted/final.obj"), "o.interrupted holds the last state")
    only_previous_left("o", previous)


@case
def sigint_backward_euler():
    code, output = interrupt(long_dynamics("s.json", "backward-euler"), signal.SIGINT, r"^\s+3\s")
    check(code == 130, f"exit code {code}\n{output}")
    check(result("o.interrupted")["status"] == "interrupted", "result.json says interrupted")


@case
def sigint_nlopt_lbfgs():
    # A large problem with a tight tolerance, so that the solve is still running at iteration 3.
    s = scene("s.json", mesh={"generator": "disk", "radius": 0.1, "rings": 24},
              solver={"backend": "nlopt-lbfgs", "max_iterations": 100000, "gradient_tolerance": 1e-14})
    code, output = interrupt(s, signal.SIGINT, r"^\s+3\s+[-+]")
    check(code == 130, f"exit code {code}\n{output}")
    r = result("o.interrupted")
    check(r["status"] == "interrupted", f"status {r['status']}, not line-search-failed")


@case
def sigint_ceres_lbfgs():
    s = scene("s.json", mesh={"generator": "disk", "radius": 0.1, "rings": 24},
              solver={"backend": "ceres-lbfgs", "max_iterations": 100000, "gradient_tolerance": 1e-14})
    code, output = interrupt(s, signal.SIGINT, r"^\s+3\s+[-+]")
    check(code == 130, f"exit code {code}\n{output}")
    check(result("o.interrupted")["status"] == "interrupted", "result.json says interrupted")


@case
def sigterm_newton_load_steps():
    # Stopped during load step 3 of 200: the state written is the last completed step's.
    s = scene("s.json", mesh={"generator": "disk", "radius": 0.1, "rings": 12}, solver={"load_steps": 200})
    code, output = interrupt(s, signal.SIGTERM, r"load step: lambda = 0\.0100")
    check(code == 130, f"exit code {code}\n{output}")
    r = result("o.interrupted")
    check(r["status"] == "interrupted" and "last completed step" in r["message"], "interrupted at a step")
    check(exists("o.interrupted/final.obj") and not exists("o"), "the last step's state in o.interrupted only")


# ---- the other commands: one hostile input each (exit 2 with a message naming what is wrong), plus the director
# shells' `energy`, which must solve its directors and say so ----------------------------------------------------

GRID_REST = os.path.join(HERE, "grid_rest.obj")
GRID_BENT = os.path.join(HERE, "grid_bent.obj")


@case
def energy_rest_is_dev_zero():
    run(["energy", "--model", "GH+03", "--rest", "/dev/zero", "--mesh", GRID_BENT], 2,
        r"/dev/zero: is not a regular file", timeout=10)


@case
def energy_director_model_solves_its_directors():
    out = run(["energy", "--model", "KL-director-tan", "--rest", GRID_REST, "--mesh", GRID_BENT], 0,
              r"edge directors minimised at the given positions")
    check(re.search(r"energy [0-9.e+-]+ J", out), "an energy is printed")


@case
def energy_meshes_do_not_match():
    other = os.path.join(WORK, "one_face.obj")
    with open(other, "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    run(["energy", "--model", "GH+03", "--rest", GRID_REST, "--mesh", other], 2, r"does not have the connectivity")


@case
def check_derivatives_unknown_model():
    run(["check-derivatives", "--model", "nosuch"], 2, r"unknown model id 'nosuch'; valid ids: .*KL-director-tan")


@case
def calibrate_membrane_model():
    run(["calibrate", "--model", "stvk"], 2, r"'stvk' is a membrane model")


@case
def calibrate_resolutions_not_doubling():
    run(["calibrate", "--model", "GH+03", "--resolutions", "8,12"], 2, r"the last two doubling")


@case
def curvature_mesh_is_a_directory():
    run(["curvature", WORK], 2, r"directory")


@case
def roll_unknown_pattern():
    run(["roll", "--pattern", "zigzag", "--out", "o"], 2, r"unknown triangulation pattern \"zigzag\"; valid names")


@case
def study_unknown_problem():
    cusick = os.path.join(HERE, "..", "..", "examples", "scenes", "cusick_drape.json")
    run(["study", "--cusick-scene", cusick, "--problems", "nosuch", "--out", "o"], 2,
        r"unknown problem 'nosuch'; valid: cylinder")


@case
def study_cusick_scene_missing():
    run(["study", "--cusick-scene", "missing.json", "--out", "o"], 2, r"cannot read the scene file 'missing.json'")


@case
def robustness_unknown_flag():
    run(["robustness", "--bogus"], 2, r"--bogus")


@case
def models_unknown_flag():
    run(["models", "--bogus"], 2, r"--bogus")


@case
def run_unknown_backend():
    s = scene("s.json", solver={"backend": "nosuch"})
    run(["run", s, "--out", "o"], 2, r"solver\.backend[\s\S]*'nosuch' unknown; valid: newton")
    check(not exists("o") and not exists("o.failed"), "nothing written for a scene refused when read")


def main():
    global BENDLAB, WORK
    parser = argparse.ArgumentParser()
    parser.add_argument("--bendlab", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    BENDLAB = os.path.abspath(args.bendlab)
    WORK = os.path.join(os.path.abspath(args.work), args.case)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    try:
        CASES[args.case]()
    except Failure as e:
        print(f"FAILED {args.case}: {e}")
        sys.exit(1)
    print(f"passed {args.case}")


if __name__ == "__main__":
    main()
