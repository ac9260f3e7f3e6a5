#!/usr/bin/env python3
"""The whole system for a long run in real time (issue 31, item 4): lf-fleet flying
examples/arena16.json (16 multirotors) with people walking through and lifelong goals, and a
client that churns connections beside it. Every --sample-s it records lf-server's resident
memory, open file descriptors and threads, the database's size, and the replans' solve times
since the last sample (get_history), and the other processes' memory. Writes the samples
(--out-json), a Markdown table with what stayed flat and what grew (--out-md) and a plot of it
all over time (--out-svg). bench/README.md, "The soak".
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from datetime import datetime, timezone

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from soak_plot import write_svg  # noqa: E402

PROCESSES = ("lf-server", "lf-agent", "lf-sim", "lf-missiond")


class Client:
    """One TCP API connection (docs/api.md), one JSON line per request."""

    def __init__(self, port, timeout=5):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=timeout)
        self.reader = self.sock.makefile("r", encoding="utf-8")
        self.next_id = 1

    def request(self, request_type, **fields):
        request_id, self.next_id = self.next_id, self.next_id + 1
        self.sock.sendall((json.dumps({"type": request_type, "id": request_id, **fields}) + "\n").encode())
        while True:
            line = json.loads(self.reader.readline())
            if line.get("id") == request_id:
                return line

    def close(self):
        self.sock.close()


def churn(port, rate_hz, stop, counts):
    """Opens and closes connections at `rate_hz`: each says hello, asks for the state, and every
    fifth subscribes to robot states and leaves without unsubscribing; every tenth says nothing."""
    period = 1.0 / rate_hz
    while not stop.is_set():
        started = time.monotonic()
        n = counts["opened"]
        try:
            if n % 10 == 9:
                silent = socket.create_connection(("127.0.0.1", port), timeout=5)
                silent.close()
            else:
                client = Client(port)
                ok = client.request("hello", protocol=1, client="soak-churn")["ok"]
                ok = ok and client.request("get_state")["ok"]
                if n % 5 == 0:
                    ok = ok and client.request("subscribe", streams=[{"stream": "robot_states"}])["ok"]
                    client.reader.readline()
                client.close()
                counts["failed"] += 0 if ok else 1
        except (OSError, ValueError):
            counts["failed"] += 1
        counts["opened"] += 1
        stop.wait(max(0.0, period - (time.monotonic() - started)))


def pid_of(name, markers):
    """The pid of the process `name` whose command line holds one of `markers` (this run's domain
    or port), or None."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as cmdline:
                words = cmdline.read().decode(errors="replace").split("\0")
        except OSError:
            continue
        joined = " ".join(words)
        if words and os.path.basename(words[0]) == name and any(m in joined for m in markers):
            return int(pid)
    return None


def process_sample(pid):
    """Resident memory (MB), threads and open file descriptors of `pid`."""
    status = {}
    with open(f"/proc/{pid}/status") as lines:
        for line in lines:
            key, _, value = line.partition(":")
            status[key] = value.strip()
    return {"rss_mb": int(status["VmRSS"].split()[0]) / 1024, "threads": int(status["Threads"]),
            "fds": len(os.listdir(f"/proc/{pid}/fd"))}


def replans_since(client, from_ms):
    """Solve times (ms) of the replans recorded since `from_ms`, every page of them."""
    times, cursor = [], None
    while True:
        page = client.request("get_history", kind="plans", from_ms=from_ms, limit=1000,
                              **({"cursor": cursor} if cursor else {}))["result"]
        times += [p["solve_ms"] for p in page["items"]]
        cursor = page["next_cursor"]
        if not cursor:
            return times


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))] if ordered else None


def sample(args, work, pids, client, since_ms, counts):
    db = os.path.join(work, "soak.db")
    size = sum(os.path.getsize(f) for f in (db, db + "-wal") if os.path.exists(f)) / 2**20
    solve = replans_since(client, since_ms)
    planner = client.request("get_state")["result"]["planner"]["statistics"]
    row = {"t_s": time.monotonic(), "db_mb": size, "replans": len(solve),
           "solve_p50_ms": percentile(solve, 0.5), "solve_p99_ms": percentile(solve, 0.99),
           "solve_max_ms": max(solve) if solve else None, "deadline_misses": planner["deadline_misses"],
           "connections": counts["opened"], "connection_failures": counts["failed"]}
    for name, pid in pids.items():
        row[name] = process_sample(pid)
    return row


def start_fleet(args, work):
    """lf-fleet in the background, and the pids of its processes once the API answers."""
    fleet = subprocess.Popen(
        [f"{args.build}/launcher/lf-fleet", "--fleet", args.fleet, "--pedestrians", str(args.people),
         "--mode", "async", "--duration-s", str(args.minutes * 60 + 120), "--domain", str(args.domain),
         "--port", str(args.port), "--db", os.path.join(work, "soak.db"), "--out", os.path.join(work, "fleet"),
         "--quiet", f"--server-flag=--telemetry-retention-h={args.retention_h}"],
        stdout=open(os.path.join(work, "lf-fleet.log"), "w"), stderr=subprocess.STDOUT)
    try:
        client = wait_for(lambda: hello(args.port), 60, "lf-server answering on " + str(args.port))
        markers = [f"--domain {args.domain} ", f"127.0.0.1:{args.port} "]
        pids = {name: wait_for(lambda: pid_of(name, markers), 60, name + " started") for name in PROCESSES}
    except BaseException:
        fleet.send_signal(2)
        fleet.wait(timeout=60)
        raise
    return fleet, client, pids


def hello(port):
    try:
        client = Client(port)
        return client if client.request("hello", protocol=1, client="soak-sampler")["ok"] else None
    except OSError:
        return None


def wait_for(get, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = get()
        if value is not None:
            return value
        time.sleep(0.5)
    raise SystemExit(f"soak: not within {timeout_s} s: {what}")


def run(args, work):
    fleet, client, pids = start_fleet(args, work)
    stop, counts = threading.Event(), {"opened": 0, "failed": 0}
    churner = threading.Thread(target=churn, args=(args.port, args.churn_hz, stop, counts))
    churner.start()
    samples, started = [], time.monotonic()
    since_ms = int(time.time() * 1000)
    try:
        while time.monotonic() - started < args.minutes * 60:
            time.sleep(args.sample_s)
            now_ms = int(time.time() * 1000)
            row = sample(args, work, pids, client, since_ms, counts)
            row["t_s"] -= started
            since_ms = now_ms
            samples.append(row)
            print(f"soak: {row['t_s'] / 60:5.1f} min  server {row['lf-server']['rss_mb']:.1f} MB "
                  f"{row['lf-server']['fds']} fds {row['lf-server']['threads']} threads  db {row['db_mb']:.1f} MB  "
                  f"replan p50 {row['solve_p50_ms']} ms  {counts['opened']} connections", file=sys.stderr)
    finally:
        stop.set()
        churner.join()
        client.close()
        fleet.send_signal(2)
        fleet_exit = fleet.wait(timeout=120)
    return samples, fleet_exit


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build")
    parser.add_argument("--fleet", default="examples/arena16.json")
    parser.add_argument("--minutes", type=float, default=60)
    parser.add_argument("--people", type=int, default=2)
    parser.add_argument("--churn-hz", type=float, default=20)
    parser.add_argument("--sample-s", type=float, default=10)
    parser.add_argument("--retention-h", type=float, default=0.25)
    parser.add_argument("--domain", type=int, default=150)
    parser.add_argument("--port", type=int, default=17150)
    parser.add_argument("--out-md", default="")
    parser.add_argument("--out-json", default="")
    parser.add_argument("--out-svg", default="")
    args = parser.parse_args()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    work = tempfile.mkdtemp(prefix="lf-soak-")
    samples, fleet_exit = run(args, work)
    summary = summarize(samples)
    with open(os.path.join(work, "fleet", "sim-summary.json")) as sim:
        ground = json.load(sim)
    meta = {"machine": next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?"),
            "threads": os.cpu_count(), "date": datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
            "commit": commit, "command": " ".join(sys.argv), "lf_fleet_exit": fleet_exit, "work": work,
            "collisions": ground["collisions"]["summary"], "pedestrian_contacts": ground["pedestrian_contacts"]}
    if args.out_json:
        with open(args.out_json, "w") as out:
            json.dump({"meta": meta, "summary": summary, "samples": samples}, out, indent=1)
    if args.out_svg:
        write_svg(args.out_svg, samples, f"LF soak at {commit}: {args.minutes:.0f} min, {args.fleet}")
    text = markdown(meta, summary, samples, args)
    print(text)
    if args.out_md:
        with open(args.out_md, "w") as out:
            out.write(text)
    return 0 if fleet_exit == 0 else 3


def window_mean(samples, key, first):
    """The mean of `key` over the first (or last) sixth of the run."""
    count = max(1, len(samples) // 6)
    part = samples[:count] if first else samples[-count:]
    values = [key(s) for s in part if key(s) is not None]
    return statistics.mean(values) if values else None


def growth_per_hour(samples, key):
    """Least-squares slope of `key` over the second half of the run, per hour."""
    half = samples[len(samples) // 2:]
    if len(half) < 2:
        return 0.0
    xs, ys = [s["t_s"] / 3600 for s in half], [key(s) for s in half]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def summarize(samples):
    keys = {
        "server RSS (MB)": lambda s: s["lf-server"]["rss_mb"],
        "server file descriptors": lambda s: s["lf-server"]["fds"],
        "server threads": lambda s: s["lf-server"]["threads"],
        "database (MB, with its WAL)": lambda s: s["db_mb"],
        "replan solve p50 (ms)": lambda s: s["solve_p50_ms"],
        "replan solve p99 (ms)": lambda s: s["solve_p99_ms"],
        "agent RSS (MB)": lambda s: s["lf-agent"]["rss_mb"],
        "sim RSS (MB)": lambda s: s["lf-sim"]["rss_mb"],
        "missiond RSS (MB)": lambda s: s["lf-missiond"]["rss_mb"],
    }
    summary = {}
    for name, key in keys.items():
        values = [key(s) for s in samples if key(s) is not None]
        summary[name] = {"first_sixth": window_mean(samples, key, True),
                         "last_sixth": window_mean(samples, key, False),
                         "min": min(values) if values else None, "max": max(values) if values else None,
                         "growth_per_hour_second_half": growth_per_hour([s for s in samples if key(s) is not None], key)}
    return summary


def markdown(meta, summary, samples, args):
    fmt = lambda v: "-" if v is None else f"{v:.2f}"
    lines = [f"# The soak\n\nMachine: {meta['machine']} ({meta['threads']} threads). Date: {meta['date']}. "
             f"Commit: {meta['commit']}.\n\nCommand: `{meta['command']}`\n\n"
             f"lf-fleet flying {args.fleet} in real time for {args.minutes:.0f} min with {args.people} people walking "
             f"through and lifelong asynchronous goals (lf-missiond), lf-server at 10 Hz with "
             f"`--telemetry-retention-h {args.retention_h}`, and a client churning {args.churn_hz:.0f} connections/s "
             f"beside it (hello and get_state; every fifth subscribes and leaves; every tenth says nothing). "
             f"Sampled every {args.sample_s:.0f} s. Plot: soak.svg.\n",
             "| measure | first sixth | last sixth | min | max | growth per hour (second half) |",
             "|---|---:|---:|---:|---:|---:|"]
    for name, s in summary.items():
        lines.append(f"| {name} | {fmt(s['first_sixth'])} | {fmt(s['last_sixth'])} | {fmt(s['min'])} | {fmt(s['max'])} "
                     f"| {fmt(s['growth_per_hour_second_half'])} |")
    last = samples[-1]
    c = meta["collisions"]
    lines.append(f"\nConnections opened and closed: {last['connections']} ({last['connection_failures']} failed). "
                 f"Deadline misses over the run: {last['deadline_misses']}. lf-fleet exit: {meta['lf_fleet_exit']}. "
                 f"Ground truth: {c['robot_robot_collisions']} robot-robot and {c['robot_obstacle_collisions']} "
                 f"robot-obstacle collisions, {meta['pedestrian_contacts']['contacts']} contacts with people "
                 f"({meta['pedestrian_contacts']['at_fault']} at the robot's fault).\n")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
