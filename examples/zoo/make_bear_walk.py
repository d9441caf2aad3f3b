#!/usr/bin/env python3
"""Keys the bear walk cycle into examples/zoo/bear_walk.zoo (made by `zooworld-cli rig`), as an animator would.

The zoo bear (examples/zoo/meshes/bear.off, skeleton examples/zoo/bear.txt) is Y-up, facing +Z, a sitting teddy
whose arms and legs stretch sideways. The cycle: 24 fps, frames 0..23, a 24-frame loop (frame 24 = frame 0).
Diagonal pairs step together: foot.L with hand.R, then foot.R with hand.L, half a cycle later. Each limb end
slides back on the ground for 12 frames (linear stance), then lifts and swings forward (smooth). The pelvis and
the head bob up a little twice per cycle (at each pair's mid swing).

usage: python3 examples/zoo/make_bear_walk.py examples/zoo/bear_walk.zoo
"""
import json
import sys

STRIDE = 0.10   # half stride along +Z (bear units; the bear is ~1.5 tall)
LIFT = 0.08     # foot lift at mid swing
BOB = 0.02      # pelvis / head bob


def limb_keys(p, phase):
    """Keys of one limb end at rest position p; phase 0 (stance first) or 12 (swing first)."""
    x, y, z = p
    # One cycle starting in stance: 0 front on the ground -> 12 back (linear), 18 lifted mid (smooth) -> 24 front.
    cycle = [(0, (x, y, z + STRIDE), "linear"), (12, (x, y, z - STRIDE), "smooth"),
             (18, (x, y + LIFT, z), "smooth"), (24, (x, y, z + STRIDE), "smooth")]
    if phase == 0:
        keys = cycle
    else:  # shifted by half a cycle
        keys = [(0, (x, y, z - STRIDE), "smooth"), (6, (x, y + LIFT, z), "smooth"),
                (12, (x, y, z + STRIDE), "linear"), (24, (x, y, z - STRIDE), "smooth")]
    return [{"frame": f, "position": [round(v, 6) for v in pos], "interpolation": i} for f, pos, i in keys]


def bob_keys(p):
    x, y, z = p
    return [{"frame": f, "position": [x, round(y + (BOB if f in (6, 18) else 0.0), 6), z], "interpolation": "smooth"}
            for f in (0, 6, 12, 18, 24)]


def main(path):
    with open(path) as f:
        project = json.load(f)
    joints = {j["name"]: j["position"] for j in project["skeleton"]["joints"]}
    tracks = []
    for name, phase in (("foot.L", 0), ("hand.R", 0), ("foot.R", 12), ("hand.L", 12)):
        tracks.append({"joint": name, "keys": limb_keys(joints[name], phase)})
    for name in ("pelvis", "head"):
        tracks.append({"joint": name, "keys": bob_keys(joints[name])})
    project["animation"] = {"fps": 24, "first_frame": 0, "last_frame": 23, "tracks": tracks}
    with open(path, "w") as f:
        json.dump(project, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main(sys.argv[1])
