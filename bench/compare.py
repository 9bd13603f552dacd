"""Prints the change between two performance records (JSON written by `ctest -L perf` or `pytest -m perf`).

Usage: python bench/compare.py A.json B.json
For every figure present in both: A's and B's ratio to their same-run baseline, and B/A of those
ratios (the figure to trust on a shared machine: absolute times drift between runs), plus the raw
times. Figures present in one record only are listed.
"""

import json
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    return data, {r["figure"]: r for r in data["records"]}


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    (a, ra), (b, rb) = load(argv[1]), load(argv[2])
    print(f"A: {argv[1]}  commit {a.get('commit')}  machine {a.get('machine')}")
    print(f"B: {argv[2]}  commit {b.get('commit')}  machine {b.get('machine')}")
    if a.get("machine") != b.get("machine"):
        print("note: different machines; compare the ratios, not the times")
    print(f"{'figure':40s} {'A ratio':>9s} {'B ratio':>9s} {'B/A':>7s}   {'A ns':>10s} {'B ns':>10s}")
    for name in ra:
        if name not in rb:
            continue
        x, y = ra[name], rb[name]
        change = y["ratio"] / x["ratio"]
        print(f"{name:40s} {x['ratio']:9.3f} {y['ratio']:9.3f} {change:7.2f}x  {x['value_ns']:10.1f} {y['value_ns']:10.1f}"
              f"   (baseline: {x['baseline']})")
    for name in ra.keys() - rb.keys():
        print(f"{name:40s} only in A")
    for name in rb.keys() - ra.keys():
        print(f"{name:40s} only in B")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
