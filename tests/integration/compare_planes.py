#!/usr/bin/env python3
"""Compares two planes.json files plane by plane: the same count and labels, and each plane of the first matched to
one of the second (same label, nearest centroid) with normals within --angle-deg, offsets and centroids within
--distance-m and areas within --area-share. Prints the largest differences; exit 1 on a mismatch.
Usage: compare_planes.py REFERENCE.json CANDIDATE.json [--angle-deg 0.1] [--distance-m 0.01] [--area-share 0.02]"""
import argparse
import collections
import json
import math
import sys


def load(path):
    with open(path) as file:
        document = json.load(file)
    if document.get("frame") != "mission":
        sys.exit(f"{path}: frame is {document.get('frame')!r}, not 'mission'")
    return document["planes"]


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b)) / (math.hypot(*a) * math.hypot(*b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot))))


def distance(a, b):
    return math.dist(a, b)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("reference")
    parser.add_argument("candidate")
    parser.add_argument("--angle-deg", type=float, default=0.1)
    parser.add_argument("--distance-m", type=float, default=0.01)
    parser.add_argument("--area-share", type=float, default=0.02)
    args = parser.parse_args()
    reference, candidate = load(args.reference), load(args.candidate)
    failures = []
    labels = collections.Counter(p["label"] for p in reference), collections.Counter(p["label"] for p in candidate)
    print(f"reference: {len(reference)} planes {dict(labels[0])}; candidate: {len(candidate)} planes {dict(labels[1])}")
    if len(reference) == 0:
        failures.append("the reference has no planes")
    if labels[0] != labels[1]:
        failures.append(f"labels differ: {dict(labels[0])} vs {dict(labels[1])}")
    unmatched = list(candidate)
    worst = {"angle_deg": 0.0, "offset_m": 0.0, "centroid_m": 0.0, "area_share": 0.0}
    for plane in sorted(reference, key=lambda p: -p["area_m2"]):
        same_label = [c for c in unmatched if c["label"] == plane["label"]]
        if not same_label:
            failures.append(f"plane {plane['id']} ({plane['label']}, {plane['area_m2']:.2f} m2) has no match")
            continue
        match = min(same_label, key=lambda c: distance(c["centroid"], plane["centroid"]))
        unmatched.remove(match)
        figures = {
            "angle_deg": angle_deg(plane["normal"], match["normal"]),
            "offset_m": abs(plane["offset_m"] - match["offset_m"]),
            "centroid_m": distance(plane["centroid"], match["centroid"]),
            "area_share": abs(plane["area_m2"] - match["area_m2"]) / max(plane["area_m2"], 1e-9),
        }
        limits = {"angle_deg": args.angle_deg, "offset_m": args.distance_m, "centroid_m": args.distance_m,
                  "area_share": args.area_share}
        for name, value in figures.items():
            worst[name] = max(worst[name], value)
            if value > limits[name]:
                failures.append(f"plane {plane['id']} ({plane['label']}, {plane['area_m2']:.2f} m2) vs "
                                f"{match['id']}: {name} {value:.4f} > {limits[name]}")
    print("largest differences: " + ", ".join(f"{name} {value:.4f}" for name, value in worst.items()))
    for failure in failures:
        print("MISMATCH: " + failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
