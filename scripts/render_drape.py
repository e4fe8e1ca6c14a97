#!/usr/bin/python3
"""Pictures of a drape written by `bendlab run`: a top view (the vertical shadow, the rim outline, the support
disk and the flat specimen's outline) and an oblique 3-D view, side by side in one PNG.

    scripts/render_drape.py OUT_DIR [--png FILE]

Reads OUT_DIR/final.obj (and OUT_DIR/result.json for the Cusick metrics when present); writes OUT_DIR/drape.png
unless --png says otherwise. Needs Debian's python3-matplotlib (scripts/setup installs it)."""
import argparse
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def read_obj(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            tokens = line.split()
            if not tokens:
                continue
            if tokens[0] == "v":
                vertices.append(tuple(float(t) for t in tokens[1:4]))
            elif tokens[0] == "f":
                faces.append(tuple(int(t.split("/")[0]) - 1 for t in tokens[1:4]))
    return vertices, faces


def boundary_loop(faces):
    """The longest boundary loop (the rim), as vertex indices in order."""
    count = {}
    for a, b, c in faces:
        for u, v in ((a, b), (b, c), (c, a)):
            key = (min(u, v), max(u, v))
            count[key] = count.get(key, 0) + 1
    neighbours = {}
    for (u, v), n in count.items():
        if n == 1:
            neighbours.setdefault(u, []).append(v)
            neighbours.setdefault(v, []).append(u)
    best, seen = [], set()
    for start in neighbours:
        if start in seen:
            continue
        loop, previous, current = [start], None, start
        seen.add(start)
        while True:
            nxt = [w for w in neighbours[current] if w != previous]
            if not nxt or nxt[0] == start:
                break
            previous, current = current, nxt[0]
            if current in seen:
                break
            seen.add(current)
            loop.append(current)
        if len(loop) > len(best):
            best = loop
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--png", default=None)
    args = parser.parse_args()
    vertices, faces = read_obj(os.path.join(args.out_dir, "final.obj"))
    result_path = os.path.join(args.out_dir, "result.json")
    result = json.load(open(result_path)) if os.path.exists(result_path) else {}
    cusick = result.get("cusick")

    fig = plt.figure(figsize=(12, 5.5))
    top = fig.add_subplot(1, 2, 1)
    polygons = [[vertices[i][:2] for i in face] for face in faces]
    top.add_collection(PolyCollection(polygons, facecolors="0.75", edgecolors="none"))
    rim = boundary_loop(faces)
    if rim:
        xs = [vertices[i][0] for i in rim + rim[:1]]
        ys = [vertices[i][1] for i in rim + rim[:1]]
        top.plot(xs, ys, "k-", lw=1.2, label="rim")
    extent = max(max(abs(v[0]), abs(v[1])) for v in vertices) * 1.08
    if cusick:
        r_disk = math.sqrt(cusick["disk_area_m2"] / math.pi)
        r_spec = math.sqrt(cusick["specimen_area_m2"] / math.pi)
        t = [2 * math.pi * k / 200 for k in range(201)]
        top.plot([r_disk * math.cos(a) for a in t], [r_disk * math.sin(a) for a in t], "b--", lw=1,
                 label="support disk")
        top.plot([r_spec * math.cos(a) for a in t], [r_spec * math.sin(a) for a in t], "r:", lw=1,
                 label="flat specimen")
        extent = max(extent, r_spec * 1.05)
        top.set_title("shadow (top view): DC = %.3f, %d nodes" % (cusick["drape_coefficient"], cusick["nodes"]))
    else:
        top.set_title("shadow (top view)")
    top.set_xlim(-extent, extent)
    top.set_ylim(-extent, extent)
    top.set_aspect("equal")
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    top.legend(loc="upper right", fontsize=8)

    side = fig.add_subplot(1, 2, 2, projection="3d")
    side.plot_trisurf([v[0] for v in vertices], [v[1] for v in vertices], [v[2] for v in vertices],
                      triangles=faces, color="0.8", edgecolor="0.35", linewidth=0.1, shade=True)
    side.view_init(elev=25, azim=-60)
    side.set_xlabel("x [m]")
    side.set_ylabel("y [m]")
    side.set_zlabel("z [m]")
    z_min = min(v[2] for v in vertices)
    side.set_box_aspect((1, 1, max(0.2, (max(v[2] for v in vertices) - z_min) / (2 * extent))))
    side.set_title("oblique view" + (" — %s" % result["scene"] if "scene" in result else ""))
    png = args.png or os.path.join(args.out_dir, "drape.png")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print("wrote " + png)


if __name__ == "__main__":
    main()
