"""The quality suite's peer: Shewchuk's Triangle (`triangle -pq30`) on one planar graph.

Usage: triangle_peer.py INPUT.json [--angle 30] [--min-runs 5] [--max-runs 11] [--budget 2.0]

INPUT.json is written by the Rust side (tessera_bench::quality): {"vertices": [[x, y], ...],
"segments": [[i, j], ...], "holes": [[x, y], ...]}, indices 0-based. The script calls
`triangle.triangulate(input, "pq<angle>Q")` between `min_runs` and `max_runs` times (stopping
once `budget` seconds were spent after `min_runs`), timing only that call with
`time.perf_counter` (the dict of numpy arrays is built before; converting it to Triangle's C
structures and the result back to numpy arrays is inside the call), and prints one JSON object:
triangles, vertices, min/max angle (degrees, computed here from the last result), the number of
triangles whose smallest angle is below the bound and how many of those have that angle between
two output segments (forced by a small input angle), the meshed area, the median and every run
in ms, Triangle's package version. On failure it prints {"error": "..."} and exits 1.
"""

import argparse
import json
import statistics
import sys
import time


def fail(message):
    print(json.dumps({"error": message}))
    sys.exit(1)


def angles(vertices, triangles):
    """The three interior angles (degrees) of every triangle: rows of (at v0, at v1, at v2)."""
    import numpy as np

    p = vertices[triangles]  # (t, 3, 2)
    out = np.empty((len(triangles), 3))
    for k in range(3):
        a = p[:, k]
        u = p[:, (k + 1) % 3] - a
        v = p[:, (k + 2) % 3] - a
        cross = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
        dot = (u * v).sum(axis=1)
        out[:, k] = np.degrees(np.arctan2(np.abs(cross), dot))
    return out


def summary(result, bound):
    import numpy as np

    vertices = result["vertices"]
    triangles = result.get("triangles", np.zeros((0, 3), dtype=np.int32))
    if len(triangles) == 0:
        return {"triangles": 0, "vertices": int(len(vertices)), "min_angle": 0.0,
                "max_angle": 0.0, "below_bound": 0, "forced": 0, "area": 0.0}
    a = angles(vertices, triangles)
    low = a.min(axis=1)
    segments = {tuple(sorted(map(int, s))) for s in result.get("segments", [])}
    below = np.nonzero(low < bound)[0]
    forced = 0
    for t in below:
        k = int(a[t].argmin())
        tri = [int(v) for v in triangles[t]]
        corner, u, w = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
        if tuple(sorted((corner, u))) in segments and tuple(sorted((corner, w))) in segments:
            forced += 1
    p = vertices[triangles]
    d1 = p[:, 1] - p[:, 0]
    d2 = p[:, 2] - p[:, 0]
    area = 0.5 * np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]).sum()
    return {
        "triangles": int(len(triangles)),
        "vertices": int(len(vertices)),
        "min_angle": float(low.min()),
        "max_angle": float(a.max()),
        "below_bound": int(len(below)),
        "forced": forced,
        "area": float(area),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("input")
    ap.add_argument("--angle", type=float, default=30.0)
    ap.add_argument("--min-runs", type=int, default=5)
    ap.add_argument("--max-runs", type=int, default=11)
    ap.add_argument("--budget", type=float, default=2.0)
    args = ap.parse_args()
    try:
        import numpy as np
        import triangle
    except ImportError as e:
        fail(f"cannot import the peer's packages ({e}): pip install -r requirements.txt")
    with open(args.input) as f:
        data = json.load(f)
    pslg = {
        "vertices": np.array(data["vertices"], dtype=np.float64).reshape(-1, 2),
        "segments": np.array(data["segments"], dtype=np.int32).reshape(-1, 2),
    }
    if data.get("holes"):
        pslg["holes"] = np.array(data["holes"], dtype=np.float64).reshape(-1, 2)
    switches = f"pq{args.angle:g}Q"
    times = []
    result = None
    spent = 0.0
    while len(times) < args.max_runs and (len(times) < args.min_runs or spent < args.budget):
        t = time.perf_counter()
        result = triangle.triangulate(pslg, switches)
        dt = time.perf_counter() - t
        times.append(dt)
        spent += dt
        # A call over twice the budget is run once, as the Rust side's timing policy does.
        if len(times) == 1 and dt > 2 * args.budget:
            break
    out = summary(result, args.angle)
    out.update({
        "median_ms": statistics.median(times) * 1e3,
        "runs": len(times),
        "times_ms": [t * 1e3 for t in times],
        "switches": switches,
        "version": getattr(triangle, "__version__", "?"),
    })
    print(json.dumps(out))


if __name__ == "__main__":
    main()
