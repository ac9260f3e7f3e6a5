#!/usr/bin/env python3
"""The web view in a real browser (issue 30): headless Chromium through Selenium against a live
lf-server --http with lf-agent and lf-sim flying examples/nav5.json, checked over the TCP API.

Run by CTest (tests/CMakeLists.txt) with the binaries' paths. Exits 77, which CTest reports as
skipped, naming what is missing, when Chromium, chromedriver or python3-selenium are not there;
scripts/setup.sh installs them. A failing test keeps a screenshot, the page and the logs in --out,
where a passing run leaves web-view.png, the picture of docs/web-view.png.
DDS domains 140, 141 and 143, TCP ports 17140-17143 and HTTP ports 18140-18143.
"""
import argparse
import hashlib
import json
import math
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

ARGS = None
ROBOTS = ["cf01", "cf02", "cf03", "cf04", "cf05"]
CENTRE = [3.0, 3.0, 1.0]


class ApiClient:
    """The TCP API (docs/api.md), one JSON line per request."""

    def __init__(self, port, token=None):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=10)
        self.reader = self.sock.makefile("r", encoding="utf-8")
        self.next_id = 1
        hello = {"protocol": 1, "client": "web-view-test"}
        if token:
            hello["token"] = token
        assert self.request("hello", **hello)["ok"]

    def request(self, request_type, **fields):
        request_id = self.next_id
        self.next_id += 1
        line = json.dumps({"type": request_type, "id": request_id, **fields}) + "\n"
        self.sock.sendall(line.encode())
        while True:
            line = json.loads(self.reader.readline())
            if line.get("id") == request_id:
                return line

    def robots(self):
        return {r["robot"]: r for r in self.request("get_state")["result"]["robots"]}

    def close(self):
        self.sock.close()


def try_connect(port, token=None):
    try:
        return ApiClient(port, token)
    except OSError:
        return None


def file_digest(path):
    with open(path, "rb") as data:
        return hashlib.sha256(data.read()).hexdigest()


def wait_until(what, condition, timeout_s, period_s=0.1):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(period_s)
    raise AssertionError(f"not within {timeout_s} s: {what}")


class Fleet:
    """lf-server (TCP and HTTP), lf-agent and lf-sim on one DDS domain, logs in a scratch dir."""

    def __init__(self, domain, tokens=None, fleet_file="nav5.json"):
        self.dir = tempfile.mkdtemp(prefix=f"lf-web-{domain}-")
        self.tcp_port, self.http_port = 17000 + domain, 18000 + domain
        fleet = os.path.join(ARGS.source, "examples", fleet_file)
        server = [ARGS.server, "--fleet", fleet, "--listen", f"127.0.0.1:{self.tcp_port}",
                  "--http", f"127.0.0.1:{self.http_port}", "--db", os.path.join(self.dir, "m.db"),
                  "--domain", str(domain)]
        if tokens:
            path = os.path.join(self.dir, "tokens.json")
            with open(path, "w") as out:
                json.dump({"tokens": tokens}, out)
            server += ["--tokens", path]
        self.processes = [
            self.start("server", server),
            self.start("agent", [ARGS.agent, "--fleet", fleet, "--domain", str(domain), "--quiet"]),
            self.start("sim", [ARGS.sim, fleet, "--domain", str(domain), "--quiet"]),
        ]

    def start(self, name, command):
        log = open(os.path.join(self.dir, name + ".log"), "w")
        return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)

    def api(self, token=None):
        return wait_until("the TCP API answers", lambda: self.try_api(token), 20, 0.2)

    def try_api(self, token):
        return try_connect(self.tcp_port, token)

    def stop(self):
        for process in self.processes:
            process.terminate()
        for process in self.processes:
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()
        shutil.rmtree(self.dir, ignore_errors=True)


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = ARGS.chromium
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,1150"):
        options.add_argument(flag)
    return webdriver.Chrome(service=ChromeService(ARGS.chromedriver), options=options)


class WebViewTest(unittest.TestCase):
    TOKENS = None
    DOMAIN = 140
    FLEET = "nav5.json"

    @classmethod
    def setUpClass(cls):
        cls.fleet = Fleet(cls.DOMAIN, cls.TOKENS, cls.FLEET)
        cls.driver = browser()

    @classmethod
    def tearDownClass(cls):
        cls.driver.quit()
        cls.fleet.stop()

    def tearDown(self):
        # unittest records a test's error before its tearDown runs.
        result = self._outcome.result
        if any(test is self for test, _ in result.errors + result.failures):
            os.makedirs(ARGS.out, exist_ok=True)
            base = os.path.join(ARGS.out, self.id().split(".")[-1])
            self.driver.save_screenshot(base + ".png")
            with open(base + ".html", "w") as out:
                out.write(self.driver.page_source)
            for name in ("server", "agent", "sim"):
                shutil.copy(os.path.join(self.fleet.dir, name + ".log"), base + "-" + name + ".log")

    def open_page(self, token=""):
        self.driver.get(f"http://127.0.0.1:{self.fleet.http_port}/")
        if token:
            self.driver.find_element(By.ID, "token").send_keys(token)
            self.driver.find_element(By.CSS_SELECTOR, "#connect button").click()
        wait_until("the page says hello", lambda: self.driver.find_element(By.ID, "role").text, 5)

    def assert_no_error_shown(self):
        """The page has shown no API error (hello and subscribe went through)."""
        self.assertEqual(self.driver.find_element(By.ID, "error").text, "")

    def table_rows(self):
        """The robots table as the page shows it: robot id to the row's text."""
        return self.driver.execute_script(
            "return Object.fromEntries([...document.querySelectorAll('#robots tbody tr')]"
            ".map((row) => [row.dataset.robot, row.innerText]));")

    def click_at(self, point):
        """Clicks the top view where `point` (world metres) is drawn."""
        canvas = self.driver.find_element(By.ID, "top")
        x, y = self.driver.execute_script(
            "return transform(document.getElementById('top'), 0, 1).at(arguments[0]);", point)
        width, height = canvas.size["width"], canvas.size["height"]
        ActionChains(self.driver).move_to_element_with_offset(
            canvas, x - width / 2, y - height / 2).click().perform()

    def page_position(self, robot):
        return self.driver.execute_script(
            "const r = view.robots.get(arguments[0]); return r && r.position;", robot)

    def select(self, robot):
        self.driver.find_element(By.CSS_SELECTOR, f"#robots tbody tr[data-robot='{robot}']").click()


class OpenAccess(WebViewTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.api = cls.fleet.api()
        wait_until("every robot has a state", lambda: all(
            r["position"] is not None for r in cls.api.robots().values()), 30, 0.2)

    @classmethod
    def tearDownClass(cls):
        cls.api.close()
        super().tearDownClass()

    def test_1_every_robot_appears_within_five_seconds_and_they_move(self):
        self.open_page()
        wait_until("five robots in the table", lambda: len(self.table_rows()) == 5, 5)
        wait_until("plans on the page", lambda: self.driver.execute_script(
            "return view.plans.size;") == 5, 5)
        self.assert_no_error_shown()
        before = {robot: self.page_position(robot) for robot in ROBOTS}
        inward = []
        for robot in ROBOTS[1:]:
            x, y, z = before[robot]
            length = math.hypot(x - CENTRE[0], y - CENTRE[1])
            inward.append({"robot": robot, "position": [x + (CENTRE[0] - x) * 0.8 / length,
                                                        y + (CENTRE[1] - y) * 0.8 / length, z]})
        reply = self.api.request("set_goals", goals=inward)
        self.assertTrue(reply["ok"], reply)
        wait_until("the page shows them moving", lambda: all(
            math.dist(self.page_position(r), before[r]) > 0.3 for r in ROBOTS[1:]), 20, 0.2)
        os.makedirs(ARGS.out, exist_ok=True)
        self.driver.save_screenshot(os.path.join(ARGS.out, "web-view-nav5.png"))

    def test_2_a_click_sets_a_goal_that_the_robot_reaches(self):
        self.open_page()
        wait_until("cf01 in the table", lambda: "cf01" in self.table_rows(), 5)
        self.select("cf01")
        self.click_at(CENTRE)
        goal = wait_until("cf01 has the goal", lambda: self.api.robots()["cf01"]["goal"], 5)
        self.assertLess(math.dist(goal["position"], CENTRE), 0.05, goal)
        self.assert_no_error_shown()
        wait_until("the goal event in the page's log", lambda: "goal " in self.driver.find_element(
            By.ID, "events").text, 5)
        wait_until("cf01 at the goal", lambda: math.dist(
            self.api.robots()["cf01"]["position"], goal["position"]) < 0.15, 40, 0.2)

    def test_3_emergency_stop_stops_the_fleet(self):
        self.open_page()
        self.driver.find_element(By.ID, "estop").click()
        wait_until("the planner in emergency stop", lambda: self.api.request(
            "get_state")["result"]["planner"]["state"] == "emergency_stop", 5)
        wait_until("every robot still", lambda: all(
            math.hypot(*r["velocity"]) < 0.05 for r in self.api.robots().values()), 10, 0.2)


    def raw_http(self, request):
        """The status line the HTTP port answers `request` with."""
        with socket.create_connection(("127.0.0.1", self.fleet.http_port), timeout=5) as raw:
            raw.sendall(request.encode())
            return raw.makefile("r", encoding="latin-1").readline().strip()

    def test_4_a_page_of_another_site_cannot_open_the_api_nor_files_outside_the_page(self):
        upgrade = ("GET /api HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                   "Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
                   "Sec-WebSocket-Version: 13\r\nOrigin: {origin}\r\n\r\n")
        port = self.fleet.http_port
        self.assertIn(" 403 ", self.raw_http(upgrade.format(port=port, origin="http://evil.example")))
        self.assertIn(" 101 ", self.raw_http(upgrade.format(port=port, origin=f"http://127.0.0.1:{port}")))
        for target in ("/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/.hidden", "//etc/passwd"):
            self.assertIn(" 400 ", self.raw_http(f"GET {target} HTTP/1.1\r\nHost: x\r\n\r\n"), target)
        self.assertIn(" 404 ", self.raw_http("GET /no-such-file.js HTTP/1.1\r\nHost: x\r\n\r\n"))
        self.assertIn(" 405 ", self.raw_http("POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\n\r\n"))


    def recorded_plans(self):
        """How many replans the server's history holds, over TCP."""
        plans, cursor = 0, None
        while True:
            page = self.api.request("get_history", kind="plans", limit=1000,
                                    **({"cursor": cursor} if cursor else {}))["result"]
            plans += len(page["items"])
            cursor = page["next_cursor"]
            if not cursor:
                return plans

    def test_5_the_history_page_draws_its_plots_from_the_database(self):
        # The store writes behind the loop, so the page's count lies between two counts over TCP.
        before = self.recorded_plans()
        self.driver.get(f"http://127.0.0.1:{self.fleet.http_port}/history.html")
        drawn = self.history_plots()
        self.assert_no_error_shown()
        self.assertGreaterEqual(drawn["replan-times"]["points"], before)
        self.assertLessEqual(drawn["replan-times"]["points"], self.recorded_plans())
        self.assertGreater(drawn["tracking-error"]["points"], 10)
        self.assertGreaterEqual(drawn["goals-per-minute"]["max"], 1)  # cf01's goal, at least
        self.assertGreaterEqual(drawn["goal-waits"]["points"], 1)
        self.assertGreaterEqual(drawn["goal-durations"]["points"], 1)
        self.driver.save_screenshot(os.path.join(ARGS.out, "history.png"))

    def history_plots(self):
        return wait_until("the five plots drawn", lambda: self.driver.execute_script(
            "return Object.keys(drawn).length === 5 ? drawn : null;"), 20)

    def test_6_the_history_page_reads_an_old_database_read_only(self):
        """A copy of the live history, served by lf-history-server: the page plots exactly what
        the file holds, and the file is not changed by it."""
        copy = os.path.join(self.fleet.dir, "old.db")
        with sqlite3.connect(os.path.join(self.fleet.dir, "m.db")) as live, \
                sqlite3.connect(copy) as old:
            live.backup(old)
        with sqlite3.connect(copy) as old:
            plans, reached = (old.execute(sql).fetchone()[0] for sql in (
                "SELECT COUNT(*) FROM plans", "SELECT COUNT(*) FROM goals WHERE state = 'reached'"))
            old.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        before = file_digest(copy)
        http, tcp = 18142, 17142
        log = open(os.path.join(self.fleet.dir, "history-server.log"), "w")
        server = subprocess.Popen([ARGS.history_server, "--db", copy, "--http", f"127.0.0.1:{http}",
                                   "--listen", f"127.0.0.1:{tcp}"], stdout=log, stderr=subprocess.STDOUT)
        try:
            api = wait_until("lf-history-server answers", lambda: try_connect(tcp), 10, 0.2)
            refused = api.request("set_goals", goals=[{"robot": "cf01", "position": CENTRE}])
            self.assertEqual(refused["error"]["code"], "conflict", refused)
            api.close()
            self.driver.get(f"http://127.0.0.1:{http}/history.html")
            drawn = self.history_plots()
            self.assert_no_error_shown()
            self.assertEqual(drawn["replan-times"]["points"], plans)
            self.assertGreaterEqual(drawn["goal-durations"]["points"], reached)
            self.assertIn("read-only", self.driver.find_element(By.ID, "progress").text)
        finally:
            server.terminate()
            server.wait(timeout=10)
        self.assertEqual(file_digest(copy), before, "lf-history-server changed the database")


def canvas_pixel(driver, canvas, point):
    """The top view's RGBA at world point `point` (metres), and its 5x5 neighbourhood's."""
    return driver.execute_script("""
        const canvas = document.getElementById(arguments[0]);
        const [x, y] = transform(canvas, 0, 1).at(arguments[1]);
        return Array.from(canvas.getContext('2d').getImageData(Math.round(x) - 2, Math.round(y) - 2, 5, 5).data);
        """, canvas, point)


class MapAndPeople(WebViewTest):
    """examples/arena_map.json: its OctoMap sliced at a chosen height, and a person's prediction."""
    DOMAIN = 143
    FLEET = "arena_map.json"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.api = cls.fleet.api()

    @classmethod
    def tearDownClass(cls):
        cls.api.close()
        super().tearDownClass()

    def page_cells(self):
        return self.driver.execute_script("return view.mapCells;")

    def test_the_map_is_drawn_as_a_slice_at_the_chosen_height(self):
        self.open_page()
        wait_until("the slider shown", lambda: self.driver.find_element(By.ID, "slice").is_displayed(), 5)
        z = float(self.driver.find_element(By.ID, "slice-z").get_attribute("value"))
        expected = self.api.request("get_map_slice", z=z)["result"]["cells"]
        self.assertGreater(len(expected), 10)
        wait_until("the slice on the page", lambda: sorted(map(tuple, self.page_cells() or [])) ==
                   sorted(map(tuple, expected)), 5)
        # A cell is drawn in the map's colour (#455a64) where nothing else is drawn over it.
        robots = [r["position"] for r in self.api.robots().values() if r["position"]]
        free = [c for c in expected if all(math.dist(c[:2], p[:2]) > 0.5 for p in robots)]
        pixels = canvas_pixel(self.driver, "top", free[0][:2])
        self.assertIn((0x45, 0x5a, 0x64), [tuple(pixels[i:i + 3]) for i in range(0, len(pixels), 4)])
        # Another height: the page asks again and draws what the server cuts there.
        slider = self.driver.find_element(By.ID, "slice-z")
        low = float(slider.get_attribute("min"))
        self.driver.execute_script("arguments[0].value = arguments[1];"
                                   "arguments[0].dispatchEvent(new Event('input'));", slider, low)
        z = float(slider.get_attribute("value"))
        expected = self.api.request("get_map_slice", z=z)["result"]["cells"]
        wait_until("the new slice on the page", lambda: sorted(map(tuple, self.page_cells() or [])) ==
                   sorted(map(tuple, expected)), 5)
        self.assertIn(f"{z:.2f}", self.driver.find_element(By.ID, "slice-z-value").text)
        self.assert_no_error_shown()

    def test_a_walking_person_is_drawn_with_the_planners_prediction(self):
        person = {"id": "walker", "shape": {"type": "cylinder", "center": [3.6, 0.6], "radius": 0.25,
                                            "z": [0, 2]}, "velocity": [0.5, 0.0, 0.0], "ttl_ms": 60000}
        self.assertTrue(self.api.request("report_obstacles", obstacles=[person])["ok"])
        self.open_page()
        prediction = wait_until("the prediction on the page", lambda: self.driver.execute_script(
            "const o = view.obstacles.find((o) => o.id === 'walker'); return o && o.prediction;"), 5)
        served = {g["guess"]: g["path"] for g in [
            o for o in self.api.request("get_state")["result"]["obstacles"] if o["id"] == "walker"][0]["prediction"]}
        self.assertEqual({g["guess"] for g in prediction}, set(served))
        ahead = served["ahead"]
        # It walks on at its speed (the planner's guess grows its radius with time) until the
        # horizon or the wall at x = 6 less its radius.
        self.assertEqual(ahead[0][0], 0)
        self.assertAlmostEqual(ahead[0][1], 3.6, delta=0.01)
        t, x, r = ahead[-1][0], ahead[-1][1], ahead[-1][4]
        self.assertGreater(t, 1.0)
        self.assertAlmostEqual(x, min(3.6 + 0.5 * t, 6 - 0.3), delta=0.05)
        self.assertGreater(r, ahead[0][4])
        self.assertIn("held", served)  # the hedge: still, in case they stop
        # The way ahead is drawn in the prediction's orange, a second along.
        one_second = [s for s in ahead if abs(s[0] - 1.0) < 1e-6][0]
        pixels = canvas_pixel(self.driver, "top", one_second[1:3])
        self.assertTrue(any(pixels[i] > 150 and pixels[i] > pixels[i + 2] + 60 for i in range(0, len(pixels), 4)),
                        pixels)
        # The README's picture (docs/web-view.png): the robots under way to the fleet file's goals.
        with open(os.path.join(ARGS.source, "examples", self.FLEET)) as fleet:
            goals = [{"robot": a["id"], "position": a["goal"]} for a in json.load(fleet)["agents"]]
        self.assertTrue(self.api.request("set_goals", goals=goals)["ok"])
        wait_until("every plan on the page", lambda: self.driver.execute_script(
            "return [...view.plans.values()].filter((p) => p.length > 1).length;") == len(goals), 10)
        time.sleep(1.0)
        os.makedirs(ARGS.out, exist_ok=True)
        self.driver.save_screenshot(os.path.join(ARGS.out, "web-view.png"))
        self.assertTrue(self.api.request("remove_obstacles", ids=["walker"])["ok"])


class ViewerToken(WebViewTest):
    DOMAIN = 141
    TOKENS = [{"name": "wall-screen", "token": "viewer-token-123", "role": "viewer"},
              {"name": "ops", "token": "operator-token-456", "role": "operator"}]

    def test_a_viewer_cannot_set_goals_and_the_page_says_so(self):
        api = self.fleet.api("operator-token-456")
        wait_until("every robot has a state", lambda: all(
            r["position"] is not None for r in api.robots().values()), 30, 0.2)
        self.open_page("viewer-token-123")
        self.assertEqual(self.driver.find_element(By.ID, "role").text, "role: viewer")
        wait_until("cf01 in the table", lambda: "cf01" in self.table_rows(), 5)
        self.select("cf01")
        self.click_at(CENTRE)
        error = wait_until("the page shows the error", lambda: self.driver.find_element(
            By.ID, "error").text, 5)
        self.assertIn("forbidden", error)
        self.assertIsNone(api.robots()["cf01"]["goal"])
        self.assertNotIn("viewer-token-123", self.driver.current_url)
        api.close()


def main():
    global ARGS, webdriver, ChromeService, By, ActionChains
    parser = argparse.ArgumentParser()
    for flag in ("--server", "--history-server", "--agent", "--sim", "--source", "--out"):
        parser.add_argument(flag, required=True)
    parser.add_argument("--chromium", default=shutil.which("chromium") or "")
    parser.add_argument("--chromedriver", default=shutil.which("chromedriver") or "")
    ARGS, rest = parser.parse_known_args()
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service as ChromeService
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.by import By
    except ImportError:
        print("skipped: python3-selenium is missing (scripts/setup.sh installs it)")
        return 77
    for name, path in (("chromium", ARGS.chromium), ("chromedriver", ARGS.chromedriver)):
        if not path:
            print(f"skipped: {name} is missing (scripts/setup.sh installs it)")
            return 77
    result = unittest.main(argv=[sys.argv[0]] + rest, exit=False, verbosity=2).result
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
