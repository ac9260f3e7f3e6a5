"""The soak's plot (bench/soak.py): one panel per measure over the run's minutes, as a plain SVG
(no plotting library: Debian's python3 here has none, and an SVG diffs and renders anywhere)."""

PANELS = [  # title, [(label, colour, value of a sample)]
    ("lf-server resident memory, MB", [("lf-server", "#1565c0", lambda s: s["lf-server"]["rss_mb"])]),
    ("other processes' resident memory, MB", [
        ("lf-agent", "#2e7d32", lambda s: s["lf-agent"]["rss_mb"]),
        ("lf-sim", "#ef6c00", lambda s: s["lf-sim"]["rss_mb"]),
        ("lf-missiond", "#6a1b9a", lambda s: s["lf-missiond"]["rss_mb"])]),
    ("lf-server file descriptors and threads", [
        ("fds", "#1565c0", lambda s: s["lf-server"]["fds"]),
        ("threads", "#c62828", lambda s: s["lf-server"]["threads"])]),
    ("database with its WAL, MB", [("db", "#455a64", lambda s: s["db_mb"])]),
    ("replan solve time per sample, ms", [
        ("p50", "#1565c0", lambda s: s["solve_p50_ms"]),
        ("p99", "#ef6c00", lambda s: s["solve_p99_ms"])]),
]
WIDTH, PANEL_HEIGHT, LEFT, RIGHT, TOP, GAP = 900, 150, 70, 20, 40, 50


def _panel(out, index, title, series, samples, t_max):
    top = TOP + index * (PANEL_HEIGHT + GAP)
    width = WIDTH - LEFT - RIGHT
    values = [f(s) for _, _, f in series for s in samples if f(s) is not None]
    y_max = max(values) * 1.1 if values and max(values) > 0 else 1
    out.append(f'<text x="{LEFT}" y="{top - 8}" font-size="13">{title}</text>')
    out.append(f'<rect x="{LEFT}" y="{top}" width="{width}" height="{PANEL_HEIGHT}" fill="none" stroke="#263238"/>')
    out.append(f'<text x="{LEFT - 6}" y="{top + 10}" font-size="11" text-anchor="end">{y_max:.1f}</text>')
    out.append(f'<text x="{LEFT - 6}" y="{top + PANEL_HEIGHT}" font-size="11" text-anchor="end">0</text>')
    for minute in range(0, int(t_max / 60) + 1, 10):
        x = LEFT + width * minute * 60 / t_max
        out.append(f'<text x="{x:.1f}" y="{top + PANEL_HEIGHT + 14}" font-size="11" text-anchor="middle">{minute}</text>')
    for n, (label, colour, value) in enumerate(series):
        points = " ".join(f"{LEFT + width * s['t_s'] / t_max:.1f},{top + PANEL_HEIGHT * (1 - value(s) / y_max):.1f}"
                          for s in samples if value(s) is not None)
        out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="1.5"/>')
        out.append(f'<text x="{LEFT + width - 5}" y="{top + 14 + 14 * n}" font-size="11" fill="{colour}" '
                   f'text-anchor="end">{label}</text>')


def write_svg(path, samples, title):
    t_max = max(s["t_s"] for s in samples) if samples else 1
    height = TOP + len(PANELS) * (PANEL_HEIGHT + GAP)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" font-family="sans-serif">',
           f'<rect width="{WIDTH}" height="{height}" fill="#fff"/>',
           f'<text x="{LEFT}" y="18" font-size="15">{title} (minutes along x)</text>']
    for index, (panel_title, series) in enumerate(PANELS):
        _panel(out, index, panel_title, series, samples, t_max)
    out.append("</svg>")
    with open(path, "w") as svg:
        svg.write("\n".join(out) + "\n")
