#!/usr/bin/python3
"""What each finished run of a campaign cost: steps, wall seconds, the
threads it ran on (core-seconds = seconds x threads), log bytes and peak
memory, from the engine's console (SEED.out) and
the run's folder (the console's size of the folder at the run's end where
it gives one: a campaign with drop_snapshots drops them afterwards). Appends to (or creates) a CSV; rows already there are kept. A resumed
run whose console lacks part of its steps is left out (and dropped from
the CSV).

  /usr/bin/python3 docs/scripts/run_costs.py results/run_costs.csv CAMPAIGN_DIR..."""
import csv
import glob
import os
import re
import sys

FIELDS = ["campaign", "group", "seed", "grains", "steps", "seconds", "threads", "log_bytes", "max_rss_kb"]
PARTIAL = "partial"  # a finished run whose console lacks some of its steps


def first_step(run_dir):
    """The step of the run's first macro row (0 unless it continued another run's preparation)."""
    with open(os.path.join(run_dir, "macro.csv")) as f:
        f.readline()
        row = f.readline()
    return int(row.split(",")[0]) if row else 0


def run_cost(run_dir):
    """(steps, grains, seconds, threads, bytes, peak kB or "") of a finished run, None
    if it is not finished, PARTIAL if its cost is not known."""
    console = run_dir + ".out"
    if not os.path.exists(os.path.join(run_dir, "result.ini")) or not os.path.exists(console):
        return None
    text = open(console).read()
    found = re.findall(r"(\d+) steps of (\d+) grains in ([0-9.]+) s \([0-9.e+]+ particle-steps/s, (\d+) threads?\)",
                       text)
    if not found:
        return None
    # A run killed and resumed keeps only the parts its console saw whole;
    # if those do not add up to the run, its cost is not known.
    # A run continuing another's preparation (grains.from_run) starts at
    # the step that preparation ended: its first macro row.
    final = re.search(r"^final_step = (\d+)", open(os.path.join(run_dir, "result.ini")).read(), re.M)
    own_steps = int(final.group(1)) - first_step(run_dir) if final else None
    if own_steps is not None and sum(int(f[0]) for f in found) < own_steps:
        print("run_costs: %s: its console holds %d of its %d steps; left out" %
              (run_dir, sum(int(f[0]) for f in found), own_steps), file=sys.stderr)
        return PARTIAL
    footprint = re.findall(r"peak memory ([0-9.]+) MB; the run's folder holds ([0-9]+) bytes", text)
    if footprint:
        size = int(footprint[-1][1])
        peak_kb = "%.0f" % (max(float(f[0]) for f in footprint) * 1024)
    else:
        size, peak_kb = 0, ""
        for base, _, files in os.walk(os.path.realpath(run_dir)):
            size += sum(os.path.getsize(os.path.join(base, f)) for f in files)
    threads = {f[3] for f in found}
    if len(threads) > 1:
        print("run_costs: %s: its parts ran on %s threads; left out" % (run_dir, " and ".join(sorted(threads))),
              file=sys.stderr)
        return PARTIAL
    return (sum(int(f[0]) for f in found), int(found[-1][1]), sum(float(f[2]) for f in found), int(found[-1][3]),
            size, peak_kb)


def main(table, campaigns):
    rows = {}
    if os.path.exists(table):
        with open(table) as f:
            # Rows from before the threads column are of one-thread runs
            # (every committed campaign ran threads_per_run = 1).
            rows = {(r["campaign"], r["group"], r["seed"]): dict(r, threads=r.get("threads") or "1")
                    for r in csv.DictReader(f)}
    for campaign in campaigns:
        name = os.path.basename(os.path.normpath(campaign)).replace("campaign_", "")
        for run in sorted(glob.glob(os.path.join(campaign, "*", "seed_*"))):
            if run.endswith((".out", ".lock", ".failed")):
                continue
            group, seed = os.path.basename(os.path.dirname(run)), str(int(run.rsplit("_", 1)[1]))
            cost = run_cost(run)
            if cost == PARTIAL:
                rows.pop((name, group, seed), None)
            if cost is None or cost == PARTIAL:
                continue
            rows[(name, group, seed)] = dict(zip(FIELDS, [name, group, seed, cost[1], cost[0], "%.1f" % cost[2], cost[3],
                                                          cost[4], cost[5]]))
    with open(table, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS, restval="")
        w.writeheader()
        for key in sorted(rows, key=lambda k: (k[0], k[1], int(k[2]))):
            w.writerow(rows[key])


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
