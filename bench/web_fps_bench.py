#!/usr/bin/env python3
"""How fast the web view draws a large fleet (issue 30, item 4): lf-server --http replanning a
generated arena of --robots multirotors at 10 Hz with lf-agent, lf-sim and lf-missiond, and the
page in headless Chromium; frames counted with requestAnimationFrame over --seconds once every
robot is on the page. Writes a Markdown row with machine, date and commit (bench/README.md,
"The web view"). Needs chromium, chromedriver and python3-selenium (scripts/setup.sh).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

# Counts frames and their intervals from the page's own requestAnimationFrame.
SAMPLER = """
window.lfFrameTimes = [];
const sample = (t) => { window.lfFrameTimes.push(t); requestAnimationFrame(sample); };
requestAnimationFrame(sample);
"""


def start_fleet(args, work, people):
    """lf-server, lf-agent, lf-sim (walking `people` through the arena, reported to the server)
    and lf-missiond on a generated arena; returns the processes and the HTTP port."""
    fleet = os.path.join(work, "fleet.json")
    subprocess.run([f"{args.build}/bench/lf-bench-fleet", "--robots", str(args.robots), "--seed", "1",
                    "--write-fleet", fleet], check=True)
    tcp, http = 17000 + args.domain, 18000 + args.domain
    sim = [f"{args.build}/sim_fleet/tools/lf-sim", fleet, "--domain", str(args.domain), "--quiet"]
    if people:
        sim += ["--random-pedestrians", str(people), "--seed", "1",
                "--report-obstacles", f"127.0.0.1:{tcp}"]
    commands = {
        "server": [f"{args.build}/server/lf-server", "--fleet", fleet, "--listen", f"127.0.0.1:{tcp}",
                   "--http", f"127.0.0.1:{http}", "--db", os.path.join(work, "m.db"),
                   "--domain", str(args.domain), "--rate-hz", "10"],
        "agent": [f"{args.build}/control_agents/tools/lf-agent", "--fleet", fleet, "--domain",
                  str(args.domain), "--quiet"],
        "sim": sim,
        "missiond": [f"{args.build}/clients/missiond/lf-missiond", "--server", f"127.0.0.1:{tcp}",
                     "--fleet", fleet, "--quiet"],
    }
    processes = []
    for name, command in commands.items():
        log = open(os.path.join(work, name + ".log"), "w")
        processes.append(subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT))
        time.sleep(1 if name == "server" else 0.2)
    return processes, http


def measure(args, http, people):
    """Frame times once every robot (and person) is on the page, and what the page showed."""
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for flag in ("--headless=new", "--no-sandbox", "--window-size=1280,1150"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    on_page = ("return [[...view.robots.values()].filter((r) => r.position).length,"
               " view.obstacles.filter((o) => o.prediction).length];")
    try:
        driver.get(f"http://127.0.0.1:{http}/")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and driver.execute_script(on_page) < [args.robots, people]:
            time.sleep(0.2)
        driver.execute_script(SAMPLER)
        time.sleep(args.seconds)
        times = driver.execute_script("return window.lfFrameTimes;")
        robots, predicted = driver.execute_script(on_page)
        planner_hz = driver.execute_script(
            "return view.planner ? view.planner.statistics.achieved_rate_hz : 0;")
    finally:
        driver.quit()
    return times, robots, predicted, planner_hz


def run_once(args, people):
    work = tempfile.mkdtemp(prefix="lf-web-bench-")
    processes, http = start_fleet(args, work, people)
    try:
        times, robots, predicted, planner_hz = measure(args, http, people)
    finally:
        for process in processes:
            process.terminate()
        for process in processes:
            process.wait(timeout=20)
        shutil.rmtree(work, ignore_errors=True)
    intervals = sorted(b - a for a, b in zip(times, times[1:]))
    fps = (len(times) - 1) / ((times[-1] - times[0]) / 1000) if len(times) > 1 else 0
    p50 = intervals[len(intervals) // 2] if intervals else 0
    p95 = intervals[int(0.95 * (len(intervals) - 1))] if intervals else 0
    row = (f"| {args.robots} | {robots} | {people} | {predicted} | {planner_hz:.1f} | {fps:.1f} | {p50:.1f} "
           f"| {p95:.1f} | {'yes' if fps >= 30 else '**no**'} |")
    return row, fps


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build")
    parser.add_argument("--robots", type=int, default=64)
    parser.add_argument("--people", default="0,4", help="runs, by how many people walk through")
    parser.add_argument("--seconds", type=float, default=20)
    parser.add_argument("--domain", type=int, default=142)
    parser.add_argument("--out-md", default="")
    args = parser.parse_args()
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True, text=True).stdout
    machine = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    rows, slowest = [], float("inf")
    for people in [int(p) for p in args.people.split(",")]:
        print(f"web_fps_bench: {args.robots} robots, {people} people, {args.seconds:.0f} s", file=sys.stderr)
        row, fps = run_once(args, people)
        rows.append(row)
        slowest = min(slowest, fps)
    text = (f"# The web view's frame rate\n\nMachine: {machine} ({os.cpu_count()} threads). Date: "
            f"{datetime.now(timezone.utc).strftime('%Y-%m-%dT%H:%M:%SZ')}. Commit: {commit}{'+dirty' if dirty else ''}.\n\n"
            f"Command: `{' '.join(sys.argv)}`\n\nHeadless Chromium drawing the live page (top and side views, plans, "
            f"goals, and people with the planner's predictions) while lf-server replans the fleet at 10 Hz, lf-agent, "
            f"lf-sim (walking the people, reported to the server) and lf-missiond on the same machine; frames from "
            f"requestAnimationFrame over {args.seconds:.0f} s. Target: 30 frames/s or more.\n\n"
            "| robots | on the page | people | predicted on the page | planner Hz | frames/s | frame interval p50 ms "
            "| p95 ms | >= 30 fps |\n|---:|---:|---:|---:|---:|---:|---:|---:|---|\n" + "\n".join(rows) + "\n")
    print(text)
    if args.out_md:
        with open(args.out_md, "w") as out:
            out.write(text)
    return 0 if slowest >= 30 else 3


if __name__ == "__main__":
    sys.exit(main())
