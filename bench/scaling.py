#!/usr/bin/python3
"""The scaling benchmark (docs/results.md, "Scaling"): `voxplan plan` on blocks and voxelised
meshes of 10^3 to 10^5 voxels with 8, 32 and 100 teams and 1 and 4 depots, each in its own process,
recording planning seconds (wall and CPU), peak memory (the child's maximum resident set), the build
time against the lower bound, searches, searches given up and A* expansions; and, with --plot, a
log-log figure of planning time against voxels with the growth exponent of each series (a least-
squares fit of log time on log voxels). Every plan up to --verify-up-to voxels is checked with
`voxplan verify-plan`.

A case that runs past --timeout is stopped and recorded as such ("timeout"), so the table says how
far the planner gets on this machine; a case is skipped when a smaller one of its series timed out.

    /usr/bin/python3 bench/scaling.py [--voxplan build/apps/voxplan] [--csv docs/scaling.csv]
        [--sizes 1000,10000,30000,100000] [--teams 8,32,100] [--depots 1,4] [--timeout 900]
        [--meshes build/tests/data/cgal] [--plot docs/figures/scaling.png]

`plan` runs with --all-teams (the benchmark measures the team counts asked for) and --no-baseline,
and with plan's automatic claim spacing unless --claim-spacing R is given; the spacing used is a
column.
Needs Debian's python3-matplotlib for --plot.
"""
import argparse
import csv
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FIELDS = ["target", "kind", "voxels", "teams", "depots", "claim_spacing", "status", "wall_seconds",
          "cpu_seconds", "peak_mb", "makespan", "lower_bound", "searches", "gave_up", "expansions",
          "verified", "moves", "work_bound"]


def block(size):
    """A block of about `size` voxels, 10 layers high on a square footprint."""
    side = max(1, round(math.sqrt(size / 10)))
    return f"block{side}x{side}x10", [[x, y, z] for z in range(1, 11) for y in range(side)
                                     for x in range(side)]


# The bunny (y-up) at the resolution that gives about each size (measured: 24 -> 2,782 voxels;
# the count grows as the cube of the resolution).
def bunny_resolution(size):
    return round(24 * (size / 2782) ** (1 / 3))


def run_case(voxplan, scenario, teams, depots, timeout, plan_path, directory, claim_spacing):
    """Runs one plan in its own process; returns the row's measured fields (the child's own CPU
    time and peak resident set, from wait4). claim_spacing None: plan's automatic spacing."""
    command = [voxplan, "plan", str(scenario), "--teams", str(teams), "--depots", str(depots),
               "--all-teams", "--no-baseline", "--plan", str(plan_path)]
    if claim_spacing is not None:
        command += ["--claim-spacing", str(claim_spacing)]
    out_path, err_path = Path(directory) / "out.txt", Path(directory) / "err.txt"
    started = time.time()
    with open(out_path, "w") as out_file, open(err_path, "w") as err_file:
        child = subprocess.Popen(command, stdout=out_file, stderr=err_file, start_new_session=True)
        status = None
        while True:
            pid, code, usage = os.wait4(child.pid, os.WNOHANG)
            if pid:
                break
            if time.time() - started > timeout and status is None:
                os.killpg(child.pid, signal.SIGKILL)
                status = "timeout"
            time.sleep(0.2)
    wall = time.time() - started
    out, err = out_path.read_text(), err_path.read_text()
    if status is None:
        code = os.waitstatus_to_exitcode(code)
        status = "ok" if code == 0 else f"exit {code}: {err.strip()[:80]}"
    row = {"status": status, "wall_seconds": f"{wall:.1f}",
           "cpu_seconds": f"{usage.ru_utime + usage.ru_stime:.1f}",
           "peak_mb": f"{usage.ru_maxrss / 1024:.0f}"}
    if status == "ok":
        m = re.search(r"makespan: (\d+)", out)
        b = re.search(r"lower bound: (\d+)", out)
        p = re.search(r"planning: ([\d.]+) s, (\d+) searches \((\d+) gave up\), (\d+) A\* "
                      r"expansions", out)
        spacing = re.search(r"claims: spacing (\d+)", out)
        moves = re.search(r"moves +(\d+)", out)
        work = re.search(r"lower bound: \d+ steps \(depot \d+, work (\d+)", out)
        row.update(makespan=m.group(1), lower_bound=b.group(1), searches=p.group(2),
                   gave_up=p.group(3), expansions=p.group(4),
                   claim_spacing=spacing.group(1) if spacing else "0",
                   moves=moves.group(1) if moves else "",
                   work_bound=work.group(1) if work else "")
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--voxplan", default="build/apps/voxplan")
    parser.add_argument("--csv", default="docs/scaling.csv")
    parser.add_argument("--sizes", default="1000,10000,30000,100000")
    parser.add_argument("--teams", default="8,32,100")
    parser.add_argument("--depots", default="1,4")
    parser.add_argument("--kinds", default="block,bunny")
    parser.add_argument("--timeout", type=float, default=900)
    parser.add_argument("--verify-up-to", type=int, default=10000)
    parser.add_argument("--meshes", default="build/tests/data/cgal")
    parser.add_argument("--plot", default="")
    parser.add_argument("--claim-spacing", type=int, default=None,
                        help="plan's --claim-spacing (default: its automatic spacing, 1 from 64 "
                             "teams on)")
    parser.add_argument("--from-csv", default="",
                        help="only print the table and draw the figure of CSV files already written "
                             "(comma-separated)")
    args = parser.parse_args()
    if args.from_csv:
        rows = [r for path in args.from_csv.split(",") for r in csv.DictReader(open(path))]
        print(markdown(rows))
        print()
        print(growth(rows))
        if args.plot:
            plot(rows, args.plot)
        return 0
    sizes = [int(s) for s in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as directory:
        targets = []  # (name, kind, path, voxels), by kind then size
        for kind in args.kinds.split(","):
            for size in sizes:
                path = Path(directory) / f"{kind}{size}.json"
                if kind == "block":
                    name, voxels = block(size)
                    json.dump({"name": name, "voxels": voxels}, open(path, "w"))
                else:
                    r = bunny_resolution(size)
                    done = subprocess.run([args.voxplan, "voxelize",
                                           str(Path(args.meshes) / "bunny00.off"), "--resolution",
                                           str(r), "--rotate", "90,0,0", "--keep", "grounded",
                                           "-o", str(path)], capture_output=True, text=True)
                    if done.returncode != 0:
                        sys.exit(f"voxelize failed: {done.stderr.strip()}")
                    scenario = json.load(open(path))
                    scenario.pop("base", None)  # the default site, grown for the robots
                    name = scenario["name"] = f"bunny_r{r}"
                    voxels = scenario["voxels"]
                    json.dump(scenario, open(path, "w"))
                targets.append((name, kind, path, len(voxels)))
        timed_out = set()  # (kind, teams, depots) series that timed out at a smaller size
        for teams in [int(t) for t in args.teams.split(",")]:
            for depots in [int(d) for d in args.depots.split(",")]:
                for name, kind, path, voxels in targets:
                    row = {"target": name, "kind": kind, "voxels": voxels, "teams": teams,
                           "depots": depots}
                    if (kind, teams, depots) in timed_out:
                        row["status"] = "skipped"
                        rows.append(row)
                        continue
                    plan = Path(directory) / "plan.json"
                    row.update(run_case(args.voxplan, path, teams, depots, args.timeout, plan,
                                        directory, args.claim_spacing))
                    if row["status"] == "timeout":
                        timed_out.add((kind, teams, depots))
                    if row["status"] == "ok" and voxels <= args.verify_up_to:
                        check = subprocess.run([args.voxplan, "verify-plan", str(path), str(plan)],
                                               capture_output=True, text=True)
                        row["verified"] = "valid" if "verdict: valid" in check.stdout else "INVALID"
                    if plan.exists():
                        plan.unlink()
                    rows.append(row)
                    print(", ".join(f"{k}={row.get(k, '')}" for k in FIELDS), flush=True)
                    write(args.csv, rows)
    write(args.csv, rows)
    print(markdown(rows))
    print()
    print(growth(rows))
    if args.plot:
        plot(rows, args.plot)
    return 1 if any(r.get("verified") == "INVALID" or r["status"].startswith("exit") for r in rows) else 0


def write(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})


def markdown(rows):
    """The table of docs/results.md: one row per case."""
    lines = ["| target | voxels | teams | depots | spacing | planning (CPU s) | peak MB | "
             "build / bound | searches (gave up) | expansions | moves | plan |",
             "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in rows:
        spacing = r.get("claim_spacing") or ""  # CSVs from before the column: unknown
        if r["status"] != "ok":
            lines.append(f"| {r['target']} | {r['voxels']} | {r['teams']} | {r['depots']} | "
                         f"{spacing} | {r['status']} ({r.get('wall_seconds', '')} s) "
                         "| | | | | | |")
            continue
        ratio = int(r["makespan"]) / max(1, int(r["lower_bound"]))
        lines.append(f"| {r['target']} | {r['voxels']} | {r['teams']} | {r['depots']} | "
                     f"{spacing} | {r['cpu_seconds']} | {r['peak_mb']} | "
                     f"{r['makespan']} / {r['lower_bound']} "
                     f"= {ratio:.2f} | {r['searches']} ({r['gave_up']}) | {r['expansions']} | "
                     f"{r.get('moves') or ''} | {r.get('verified') or 'not verified'} |")
    return "\n".join(lines)


def growth(rows):
    """The table of growth exponents, one row per series of two sizes or more: of the planning CPU
    seconds; of the work bound (teams x it bounds the cargo robots' moves and work in every plan of
    the build, so no planner writes its plan in less: it grows at least as n^(4/3), docs/results.md
    "Scaling"); of the plan's moves (what this planner wrote out) and of the seconds per move (the
    planner's own growth)."""
    series = {}
    for r in rows:
        if r["status"] == "ok":
            series.setdefault((r["kind"], int(r["teams"]), int(r["depots"])), []).append(r)
    lines = ["| series | sizes | CPU s | work bound | moves | CPU s per move |",
             "| --- | --- | ---: | ---: | ---: | ---: |"]
    for (kind, teams, depots), points in sorted(series.items()):
        if len(points) < 2:
            continue
        points.sort(key=lambda r: int(r["voxels"]))
        cpu = exponent([(int(r["voxels"]), float(r["cpu_seconds"])) for r in points])
        with_moves = [r for r in points if r.get("moves")]
        if len(with_moves) == len(points):
            moves = exponent([(int(r["voxels"]), int(r["moves"])) for r in points])
            per_move = exponent([(int(r["voxels"]), float(r["cpu_seconds"]) / int(r["moves"]))
                                 for r in points])
            moves, per_move = f"{moves:.2f}", f"{per_move:.2f}"
        else:
            moves = per_move = ""  # a CSV from before the column
        work = ""
        if all(r.get("work_bound") for r in points):
            work = f"{exponent([(int(r['voxels']), int(r['work_bound'])) for r in points]):.2f}"
        sizes = f"{points[0]['voxels']}-{points[-1]['voxels']}"
        lines.append(f"| {kind}, {teams} teams, {depots} depot{'s' if depots > 1 else ''} | "
                     f"{sizes} | {cpu:.2f} | {work} | {moves} | {per_move} |")
    return "\n".join(lines)


def exponent(points):
    """Least-squares slope of log(y) on log(voxels), for points (voxels, y)."""
    xs = [math.log(v) for v, _ in points]
    ys = [math.log(s) for _, s in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def plot(rows, path):
    """Planning CPU seconds against voxels, log-log, a line per series with its growth exponent;
    beside it, where the rows have the plan's moves, the CPU microseconds per move (the planner's
    own growth, once the plan's size is taken out)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    series = {}
    for r in rows:
        if r["status"] == "ok":
            series.setdefault((r["kind"], int(r["teams"]), int(r["depots"]),
                               int(r.get("claim_spacing") or 0)), []).append(
                (int(r["voxels"]), float(r["cpu_seconds"]), int(r.get("moves") or 0)))
    per_move = any(m for points in series.values() for _, _, m in points)
    fig, axes = plt.subplots(1, 2 if per_move else 1, figsize=(14 if per_move else 9.5, 4.8),
                             squeeze=False)
    ax, ax_moves = axes[0][0], axes[0][1] if per_move else None
    # A colour per team and depot count, the same for the block and the bunny (line style tells
    # them apart), so a dozen series stay readable.
    settings = sorted({(teams, depots) for _, teams, depots, _ in series})
    colours = plt.get_cmap("tab10")
    for (kind, teams, depots, spacing), points in sorted(series.items()):
        points.sort()
        label = f"{kind}, {teams} teams, {depots} depot{'s' if depots > 1 else ''}"
        if spacing:
            label += f", spacing {spacing}"
        if len(points) >= 2:
            label += f" (n^{exponent([(v, c) for v, c, _ in points]):.2f})"
        style = dict(markersize=4, color=colours(settings.index((teams, depots)) % 10))
        line = "o-" if kind == "block" else "s--"
        ax.loglog([v for v, _, _ in points], [c for _, c, _ in points], line, label=label, **style)
        if ax_moves is not None and all(m for _, _, m in points):
            ax_moves.semilogx([v for v, _, _ in points], [1e6 * c / m for _, c, m in points], line,
                              **style)
    ax.set_xlabel("voxels")
    ax.set_ylabel("planning CPU seconds")
    ax.grid(alpha=0.3, which="both")
    if ax_moves is not None:
        ax_moves.set_xlabel("voxels")
        ax_moves.set_ylabel("planning CPU microseconds per move in the plan")
        ax_moves.set_ylim(bottom=0)
        ax_moves.grid(alpha=0.3, which="both")
        ax_moves.legend(*ax.get_legend_handles_labels(), fontsize=7, loc="upper left",
                        bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    else:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
