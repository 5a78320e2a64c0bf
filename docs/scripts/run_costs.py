#!/usr/bin/python3
"""What each finished run of a campaign cost: steps, wall seconds on one
core and log bytes, from the engine's console (SEED.out) and the run's
folder. Appends to (or creates) a CSV; rows already there are kept.

  /usr/bin/python3 docs/scripts/run_costs.py results/run_costs.csv CAMPAIGN_DIR..."""
import csv
import glob
import os
import re
import sys

FIELDS = ["campaign", "group", "seed", "grains", "steps", "seconds", "log_bytes"]


def run_cost(run_dir):
    """(steps, grains, seconds, bytes) of a finished run, or None."""
    console = run_dir + ".out"
    if not os.path.exists(os.path.join(run_dir, "result.ini")) or not os.path.exists(console):
        return None
    found = re.findall(r"(\d+) steps of (\d+) grains in ([0-9.]+) s", open(console).read())
    if not found:
        return None
    size = 0
    for base, _, files in os.walk(os.path.realpath(run_dir)):
        size += sum(os.path.getsize(os.path.join(base, f)) for f in files)
    return sum(int(f[0]) for f in found), int(found[-1][1]), sum(float(f[2]) for f in found), size


def main(table, campaigns):
    rows = {}
    if os.path.exists(table):
        with open(table) as f:
            rows = {(r["campaign"], r["group"], r["seed"]): r for r in csv.DictReader(f)}
    for campaign in campaigns:
        name = os.path.basename(os.path.normpath(campaign)).replace("campaign_", "")
        for run in sorted(glob.glob(os.path.join(campaign, "*", "seed_*"))):
            if run.endswith((".out", ".lock", ".failed")):
                continue
            cost = run_cost(run)
            if cost is None:
                continue
            group, seed = os.path.basename(os.path.dirname(run)), str(int(run.rsplit("_", 1)[1]))
            rows[(name, group, seed)] = dict(zip(FIELDS, [name, group, seed, cost[1], cost[0], "%.1f" % cost[2], cost[3]]))
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for key in sorted(rows, key=lambda k: (k[0], k[1], int(k[2]))):
            w.writerow(rows[key])


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
