#!/usr/bin/python3
"""Do two plan JSONs agree to a relative tolerance? Everything but `timing` and the input's
file name: strings, booleans, integers and the structure exactly, other numbers to
|a - b| <= ABS + REL |a|. Prints the largest relative difference found and each path that
disagrees (at most 20); exits 1 on any disagreement.
    /usr/bin/python3 scripts/plan_diff.py OLD.json NEW.json [--rel 1e-9] [--abs 1e-12]
"""
import argparse
import json
import sys


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--rel", type=float, default=1e-9)
    parser.add_argument("--abs", type=float, default=1e-12)
    args = parser.parse_args()
    old, new = (json.load(open(p)) for p in (args.old, args.new))
    for plan in (old, new):
        plan.pop("timing", None)
        plan.get("mesh", {}).pop("file", None)
    bad = []
    largest = [0.0, ""]

    def walk(a, b, path):
        if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, int) and isinstance(b, int):
            if a != b:
                bad.append(f"{path}: {a!r} != {b!r}")
            return
        if isinstance(a, (int, float)) and isinstance(b, (int, float)):
            diff = abs(a - b)
            if diff > 0.0:
                rel = diff / max(abs(a), abs(b))
                if rel > largest[0]:
                    largest[:] = [rel, path]
            if diff > args.abs + args.rel * abs(a):
                bad.append(f"{path}: {a!r} != {b!r}")
            return
        if type(a) is not type(b):
            bad.append(f"{path}: type {type(a).__name__} != {type(b).__name__}")
        elif isinstance(a, dict):
            for k in sorted(set(a) | set(b)):
                if k not in a or k not in b:
                    bad.append(f"{path}/{k}: only in {'new' if k not in a else 'old'}")
                else:
                    walk(a[k], b[k], f"{path}/{k}")
        elif isinstance(a, list):
            if len(a) != len(b):
                bad.append(f"{path}: {len(a)} != {len(b)} entries")
            for i, (x, y) in enumerate(zip(a, b)):
                walk(x, y, f"{path}/{i}")
        elif a != b:
            bad.append(f"{path}: {a!r} != {b!r}")

    walk(old, new, "")
    print(f"largest relative difference {largest[0]:.3g} at {largest[1] or '-'}")
    for line in bad[:20]:
        print("DIFF", line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
