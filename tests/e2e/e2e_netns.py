#!/usr/bin/env python3
"""End-to-end: a network of workstations in one machine. Two Linux network namespaces joined by a
veth pair (10.201.0.1/24 and 10.201.0.2/24) play two hosts; Open MPI runs over TCP only
(btl tcp,self, both the MPI and the runtime's traffic restricted to 10.201.0.0/24), mpirun runs
in the first namespace, and its rsh launcher is a script that starts the remote daemon with
`ip netns exec HOST`, so the host names are the namespace names. Each namespace also gets a UTS
namespace with its own host name, so each "host" sees itself under the name mpirun knows it by.
The master (rank 0) runs on host 1, the two workers on host 2. The run must solve CONFIG with
the serial run's solutions (same order, coordinates within 1e-9, same status), and the veth of
host 2 must have carried at least the bytes the workers report sending.

The namespaces are removed whatever happens (processes left in them are killed first), a run
that exceeds its time-out is killed with every process of its session, and namespaces left by
an earlier run that was killed are removed. When namespaces cannot be made (not root, no
CAP_NET_ADMIN or CAP_SYS_ADMIN, `ip`, `unshare` or `mpirun` missing) the reason is printed and the exit status is
77, which CTest reports as skipped (SKIP_RETURN_CODE).

Usage: e2e_netns.py CDPR_DGP CONFIG.yaml
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mpi_common import compare_solutions, read_solutions, run_group  # noqa: E402

SKIP = 77
TIMEOUT_S = 180
PREFIX = "cdpre2e"
ADDRESSES = ["10.201.0.1/24", "10.201.0.2/24"]
SUBNET = "10.201.0.0/24"


def skip(reason):
    print(f"SKIP: {reason}")
    sys.exit(SKIP)


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def ip(*args, check=True):
    r = subprocess.run(["ip"] + list(args), capture_output=True, text=True, timeout=30)
    if check and r.returncode != 0:
        raise RuntimeError(f"ip {' '.join(args)}: {r.stderr.strip() or 'exit status %d' % r.returncode}")
    return r


def namespaces():
    r = ip("netns", "list", check=False)
    return [line.split()[0] for line in r.stdout.splitlines() if line.strip()]


def remove_namespace(name):
    # Processes left inside (a killed rank or daemon) would keep using it: kill them first.
    r = ip("netns", "pids", name, check=False)
    for pid in r.stdout.split():
        try:
            os.kill(int(pid), signal.SIGKILL)
        except (ProcessLookupError, ValueError):
            pass
    ip("netns", "del", name, check=False)


def remove_stale():
    """Namespaces of an earlier run of this test whose process is gone (named PREFIX-PID-k)."""
    for name in namespaces():
        parts = name.split("-")
        if len(parts) == 3 and parts[0] == PREFIX and parts[1].isdigit() and not os.path.exists(f"/proc/{parts[1]}"):
            remove_namespace(name)


def veth_tx_bytes(ns, dev):
    r = ip("-n", ns, "-s", "-j", "link", "show", "dev", dev)
    return json.loads(r.stdout)[0]["stats64"]["tx"]["bytes"]


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    binary, config = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    for tool in ["ip", "unshare", "mpirun"]:
        if shutil.which(tool) is None:
            skip(f"'{tool}' is not installed")
    if os.geteuid() != 0:
        skip("not root: creating network namespaces needs CAP_NET_ADMIN")
    r = subprocess.run(["unshare", "--uts", "/bin/sh", "-c", "hostname cdpr-probe"], capture_output=True, text=True)
    if r.returncode != 0:
        skip(f"cannot make a UTS namespace with its own host name: {r.stderr.strip()}")
    mpirun = shutil.which("mpirun")
    orted = os.path.join(os.path.dirname(os.path.realpath(mpirun)), "orted")
    if not os.access(orted, os.X_OK):
        orted = shutil.which("orted")
    if orted is None:
        skip("Open MPI's orted not found next to mpirun nor on PATH (is this Open MPI?)")

    # SIGTERM (e.g. from CTest or the user) must still run the clean-up below.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))
    remove_stale()
    pid = os.getpid()
    hosts = [f"{PREFIX}-{pid}-1", f"{PREFIX}-{pid}-2"]
    veths = [f"cdpr{pid % 1000000}a", f"cdpr{pid % 1000000}b"]  # at most 15 characters
    made = []
    try:
        try:
            for h in hosts:
                ip("netns", "add", h)
                made.append(h)
        except RuntimeError as e:
            skip(f"cannot create network namespaces: {e}")
        try:
            ip("link", "add", veths[0], "type", "veth", "peer", "name", veths[1])
            for h, v, a in zip(hosts, veths, ADDRESSES):
                ip("link", "set", v, "netns", h)
                ip("-n", h, "addr", "add", a, "dev", v)
                ip("-n", h, "link", "set", v, "up")
                ip("-n", h, "link", "set", "lo", "up")
        except RuntimeError as e:
            skip(f"cannot set up the veth pair between the namespaces: {e}")
        with tempfile.TemporaryDirectory(prefix="cdpr-e2e-netns-") as tmp:
            run_test(binary, config, mpirun, orted, hosts, veths, tmp)
    finally:
        for h in made:
            remove_namespace(h)
        ip("link", "del", veths[0], check=False)  # if it never moved into a namespace
        left = [h for h in namespaces() if h in hosts]
        if left:
            print(f"FAIL: namespaces left behind: {left}")
            sys.exit(1)


def run_test(binary, config, mpirun, orted, hosts, veths, tmp):
    agent = os.path.join(tmp, "netns-rsh-agent")
    log = os.path.join(tmp, "agent.log")
    with open(agent, "w", encoding="utf-8") as f:
        f.write(f"""#!/bin/sh
# Open MPI rsh agent: $1 is the host (a network namespace), the rest the command for a shell
# there, as ssh would pass it on.
host="$1"; shift
echo "$host: $*" >> '{log}'
exec ip netns exec "$host" unshare --uts /bin/sh -c "hostname $host && $*"
""")
    os.chmod(agent, 0o755)

    serial_out = os.path.join(tmp, "serial")
    r = run_group([binary, "solve", config, "--out", serial_out, "--quiet"], TIMEOUT_S)
    if r.timed_out or r.returncode != 0:
        fail(f"serial run: exit status {r.returncode} (timed out: {r.timed_out}), stderr {r.stderr!r}")
    reference = read_solutions(os.path.join(serial_out, "solutions.csv"))

    out = os.path.join(tmp, "netns")
    mpi = [mpirun, "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
           "--mca", "btl", "tcp,self", "--mca", "btl_tcp_if_include", SUBNET,
           "--mca", "oob_tcp_if_include", SUBNET, "--mca", "plm_rsh_agent", agent,
           "--mca", "orte_launch_agent", orted,
           "--host", f"{hosts[0]}:1,{hosts[1]}:2", "-np", "3",
           binary, "solve", config, "--out", out, "--quiet"]
    # mpirun in host 1, under host 1's name.
    cmd = ["ip", "netns", "exec", hosts[0], "unshare", "--uts", "/bin/sh", "-c",
           f'hostname {hosts[0]} && exec "$0" "$@"'] + mpi
    tx_before = veth_tx_bytes(hosts[1], veths[1])
    r = run_group(cmd, TIMEOUT_S)
    print(f"mpirun across namespaces: exit status {r.returncode} in {r.wall_s:.2f} s")
    agent_log = open(log, encoding="utf-8").read() if os.path.exists(log) else "(the agent was never called)"
    if r.timed_out:
        fail(f"no answer in {TIMEOUT_S} s (killed); stderr {r.stderr!r}; agent log: {agent_log}")
    if r.returncode != 0:
        fail(f"exit status {r.returncode}; stdout {r.stdout!r}; stderr {r.stderr!r}; agent log: {agent_log}")
    if not agent_log.startswith(hosts[1] + ": ") or hosts[0] + ": " in agent_log:
        fail(f"the agent should have started one daemon, on {hosts[1]}: {agent_log!r}")
    tx = veth_tx_bytes(hosts[1], veths[1]) - tx_before

    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        s = json.load(f)
    problems = compare_solutions(reference, read_solutions(os.path.join(out, "solutions.csv")))
    par = s.get("parallel") or {}
    ranks = par.get("ranks", [])
    if s["status"] != "complete":
        problems.append(f"status {s['status']}")
    if par.get("ranks_total") != 3 or len(ranks) != 3:
        problems.append(f"parallel section: {par}")
    else:
        sent = sum(w["bytes_sent"] for w in ranks[1:])
        print(f"workers sent {sent} bytes of results; {hosts[1]}'s veth sent {tx} bytes")
        if any(w["jobs"] < 1 for w in ranks[1:]):
            problems.append(f"a worker had no job: {ranks[1:]}")
        if tx < sent:
            problems.append(f"{hosts[1]}'s veth sent {tx} bytes, less than the workers' {sent}: "
                            "the workers did not talk to the master over it")
    if s["provenance"].get("host") != hosts[0]:
        problems.append(f"the master ran on {s['provenance'].get('host')}, not {hosts[0]}")
    for p in problems:
        print("FAIL: " + p)
    if problems:
        sys.exit(1)
    print(f"PASS: {len(reference)} solutions, master on {hosts[0]}, 2 workers on {hosts[1]}, over TCP")


if __name__ == "__main__":
    main()
