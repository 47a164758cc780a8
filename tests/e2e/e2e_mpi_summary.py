#!/usr/bin/env python3
"""End-to-end: summary.json of a distributed run (K=3: a master and 2 workers) has the parallel
section, and its numbers add up: 3 ranks (0 master, 1 and 2 workers), the workers' boxes sum to
stats.boxes minus the master's boxes, the workers' jobs sum to the master's, every job was
answered by one message, both workers had work, and the times are sane. With --trace, trace.csv
has one row per job whose boxes, workers and times agree with the summary. An initial split for
many workers (boxes_per_worker 64) stays a split: the master searches under 2 % of the boxes.

Usage: e2e_mpi_summary.py CDPR_DGP MPIRUN_CDPR CONFIG.yaml
"""
import csv
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import launcher_env, run_group  # noqa: E402
from verdict import finish

K, N = 3, 100


def main():
    binary, launcher, config = sys.argv[1:4]
    failures = []

    def check(ok, message):
        if not ok:
            failures.append(message)

    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-mpi-summary-") as tmp:
        out = os.path.join(tmp, "out")
        r = run_group([launcher, "-np", str(K), "solve", config, "--out", out, "--quiet",
                       "--bisections-per-job", str(N), "--trace"], 300, env=launcher_env(binary))
        if r.timed_out or r.returncode != 0:
            print(f"FAIL: exit status {r.returncode} (timed out: {r.timed_out}), stderr: {r.stderr!r}")
            sys.exit(1)
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            s = json.load(f)
        with open(os.path.join(out, "trace.csv"), newline="", encoding="utf-8") as f:
            trace = list(csv.DictReader(f))
    par = s.get("parallel")
    if not isinstance(par, dict):
        print(f"FAIL: no parallel section in summary.json: keys {sorted(s)}")
        sys.exit(1)
    print(json.dumps(par, indent=1))
    for key in ["ranks_total", "bisections_per_job", "master_s_per_job", "ranks"]:
        check(key in par, f"parallel.{key} missing")
    ranks = par.get("ranks", [])
    check(par.get("ranks_total") == K, f"ranks_total is {par.get('ranks_total')}, expected {K}")
    check(par.get("bisections_per_job") == N, f"bisections_per_job is {par.get('bisections_per_job')}, expected {N}")
    check(len(ranks) == K, f"{len(ranks)} entries in ranks, expected {K}")
    if failures or len(ranks) != K:
        ranks = ranks + [{}] * K
    keys = ["rank", "role", "jobs", "boxes", "busy_s", "idle_s", "cpu_s", "messages_sent", "bytes_sent", "max_rss_mb"]
    for i, rk in enumerate(ranks[:K]):
        missing = [k for k in keys if k not in rk]
        check(not missing, f"ranks[{i}] lacks {missing}")
        if missing:
            continue
        check(rk["rank"] == i, f"ranks[{i}].rank is {rk['rank']}")
        check(rk["role"] == ("master" if i == 0 else "worker"), f"ranks[{i}].role is {rk['role']}")
        for k in ["busy_s", "idle_s", "cpu_s"]:
            check(isinstance(rk[k], (int, float)) and 0 <= rk[k] <= s["time"]["total_s"] + 1,
                  f"ranks[{i}].{k} is {rk[k]}, total_s {s['time']['total_s']}")
        # A rank's peak memory: a few MB at least (the program), not more than this machine has.
        check(isinstance(rk["max_rss_mb"], (int, float)) and 2 < rk["max_rss_mb"] < 64 * 1024,
              f"ranks[{i}].max_rss_mb is {rk['max_rss_mb']}")
        if i > 0:
            check(rk["jobs"] >= 1 and rk["boxes"] >= 1, f"worker {i} had no work: {rk}")
            check(rk["messages_sent"] == rk["jobs"] + 1, f"worker {i}: {rk['messages_sent']} messages for {rk['jobs']} jobs (one result each, then its stats)")
            check(rk["bytes_sent"] > 0, f"worker {i} sent no bytes")
    # memory: the process's peak, for the whole run (the rank 0 entry is the same figure).
    check(s.get("memory", {}).get("max_rss_mb", 0) >= 2, f"memory.max_rss_mb missing: {s.get('memory')}")
    if not failures:
        master, workers = ranks[0], ranks[1:K]
        boxes = s["stats"]["boxes"]
        wsum = sum(w["boxes"] for w in workers)
        check(wsum == boxes - master["boxes"],
              f"workers' boxes sum to {wsum}, stats.boxes {boxes} - master's {master['boxes']} = {boxes - master['boxes']}")
        check(0 < master["boxes"] < boxes, f"master's boxes {master['boxes']} of {boxes}")
        jsum = sum(w["jobs"] for w in workers)
        check(jsum == master["jobs"], f"workers ran {jsum} jobs, the master handled {master['jobs']}")
        check(master["messages_sent"] == master["jobs"] + K - 1,
              f"master sent {master['messages_sent']} messages for {master['jobs']} jobs and {K - 1} stops")
        check(0 <= s["time"]["solve_s"] <= s["time"]["total_s"], f"time is {s['time']}")
        check(s["status"] == "complete", f"status {s['status']}")
        check(par.get("trace") == "trace.csv", f"parallel.trace is {par.get('trace')}")
        check(len(trace) == master["jobs"], f"trace.csv has {len(trace)} rows for {master['jobs']} jobs")
        check(sorted(int(t["job"]) for t in trace) == sorted(set(int(t["job"]) for t in trace)), "a job twice in trace.csv")
        for w in (1, 2):
            rows = [t for t in trace if int(t["worker"]) == w]
            check(len(rows) == ranks[w]["jobs"], f"trace.csv: {len(rows)} jobs of worker {w}, summary {ranks[w]['jobs']}")
            check(sum(int(t["boxes"]) for t in rows) == ranks[w]["boxes"], f"trace.csv: boxes of worker {w} do not add up")
        bad = [t for t in trace if not (0 <= float(t["sent_s"]) <= float(t["received_s"]) <= s["time"]["solve_s"] + 1e-3
                                        and int(t["bisections"]) <= int(t["budget"]) and int(t["result_bytes"]) > 0)]
        check(not bad, f"trace.csv rows with impossible times or sizes: {bad[:2]}")
    # The master's initial split must not turn into a search of the whole tree (it did when it
    # split depth first and the list never reached workers x boxes_per_worker).
    with tempfile.TemporaryDirectory(prefix="cdpr-e2e-mpi-split-") as tmp:
        with open(config, encoding="utf-8") as f:
            text = f.read()
        wide = os.path.join(tmp, "wide.yaml")
        with open(wide, "w", encoding="utf-8") as f:
            f.write(text + "\nparallel:\n  boxes_per_worker: 64\n")
        r = run_group([launcher, "-np", str(K), "solve", wide, "--out", os.path.join(tmp, "out"), "--quiet"], 300,
                      env=launcher_env(binary))
        if r.timed_out or r.returncode != 0:
            failures.append(f"boxes_per_worker 64: exit status {r.returncode}; {r.stderr.strip()!r}")
        else:
            with open(os.path.join(tmp, "out", "summary.json"), encoding="utf-8") as f:
                w = json.load(f)
            share = w["parallel"]["ranks"][0]["boxes"] / w["stats"]["boxes"]
            print(f"boxes_per_worker 64: the master searched {share:.2%} of the boxes")
            check(share < 0.02, f"boxes_per_worker 64: the master searched {share:.1%} of the boxes itself")
    finish(failures)


if __name__ == "__main__":
    main()
