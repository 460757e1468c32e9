#!/usr/bin/python3
"""The soak: many seeded random targets through order -> plan -> verify-plan, each with a random
team count (1..16) and depot count (1, 2 or 4), and a count of what went wrong (issue 13, item 6).

Targets come from scripts/random_targets.py, alternating heightmaps (terrain) and random growths
(overhangs). For each: `voxplan order` (G_C and its order verifier), `voxplan plan` in the paper's
order with --no-baseline and `--all-teams` (the team count drawn, not the one `plan` would choose),
and `voxplan verify-plan` on the plan. A build that fails or stalls, a plan the verifier refuses,
and a crash or an exit code other than 0 are counted and listed; exit 1 if there is any.

  /usr/bin/python3 scripts/soak.py [--voxplan build/apps/voxplan] [--count 10000] [--seed 2026]
      [--jobs 2] [--csv soak.csv]

Prints the counts and the wall time; --csv writes one row per target.
"""
import argparse
import csv
import multiprocessing
import os
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from random_targets import growth, heightmap, write_targets  # noqa: E402

FIELDS = ["target", "voxels", "teams", "depots", "order", "plan", "verify", "makespan", "problem"]


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr.strip()


def soak_one(job):
    """Order, plan and verify one target; returns its CSV row."""
    voxplan, path, teams, depots = job
    row = {"target": Path(path).stem, "teams": teams, "depots": depots, "order": "", "plan": "",
           "verify": "", "makespan": "", "problem": ""}
    code, out, err = run([voxplan, "order", path])
    row["order"] = "ok" if code == 0 else f"exit {code}"
    if code != 0:
        row["problem"] = err
        return row
    plan = f"{path}.plan.json"
    code, out, err = run([voxplan, "plan", path, "--teams", str(teams), "--depots", str(depots),
                          "--all-teams", "--no-baseline", "--quiet", "--plan", plan])
    row["plan"] = "ok" if code == 0 else f"exit {code}"
    if code != 0:
        row["problem"] = err
        return row
    for line in out.splitlines():
        if line.startswith("makespan:"):
            row["makespan"] = line.split()[1]
    code, out, err = run([voxplan, "verify-plan", path, plan])
    row["verify"] = "valid" if code == 0 and "verdict: valid" in out else f"exit {code}"
    if row["verify"] != "valid":
        row["problem"] = (out.strip().splitlines() or [err])[-1]
    os.remove(plan)
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--count", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--csv", default="")
    args = parser.parse_args()
    voxplan = str(Path(args.voxplan).resolve())
    rng = random.Random(args.seed)
    targets = [heightmap(rng, i) if i % 2 == 0 else growth(rng, i) for i in range(args.count)]
    for i, t in enumerate(targets):
        t["name"] = f"soak{i}_{t['name']}"
    draws = [(rng.randint(1, 16), rng.choice([1, 2, 4])) for _ in targets]
    started = time.time()
    with tempfile.TemporaryDirectory() as directory:
        files = write_targets(directory, targets)
        jobs = [(voxplan, f, teams, depots) for f, (teams, depots) in zip(files, draws)]
        with multiprocessing.Pool(args.jobs) as pool:
            rows = []
            for k, row in enumerate(pool.imap(soak_one, jobs, chunksize=4), 1):
                row["voxels"] = len(targets[k - 1]["voxels"])
                rows.append(row)
                if k % 500 == 0:
                    print(f"... {k} of {len(jobs)} ({time.time() - started:.0f} s)", flush=True)
    if args.csv:
        with open(args.csv, "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=FIELDS)
            writer.writeheader()
            writer.writerows(rows)
    failed_order = [r for r in rows if r["order"] != "ok"]
    failed_plan = [r for r in rows if r["order"] == "ok" and r["plan"] != "ok"]
    invalid = [r for r in rows if r["plan"] == "ok" and r["verify"] != "valid"]
    print(f"soak: {len(rows)} targets (seed {args.seed}), {sum(r['voxels'] for r in rows)} voxels, "
          f"1-16 teams, 1/2/4 depots, {time.time() - started:.0f} s on {args.jobs} jobs")
    print(f"order failed: {len(failed_order)}; plan failed: {len(failed_plan)}; "
          f"plans verified: {len(rows) - len(failed_order) - len(failed_plan)}, "
          f"invalid: {len(invalid)}")
    for r in (failed_order + failed_plan + invalid)[:20]:
        print(f"  {r['target']} ({r['teams']} teams, {r['depots']} depots): {r['problem']}")
    return 1 if failed_order or failed_plan or invalid else 0


if __name__ == "__main__":
    sys.exit(main())
