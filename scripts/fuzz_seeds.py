#!/usr/bin/env python3
"""Seeds each fuzz target's corpus from the docs' examples and the example files.

    scripts/fuzz_seeds.py OUT_DIR

Writes OUT_DIR/TARGET/NAME, one input per file. Targets whose input starts with a selector
byte (pedestrian_file: planar or not; octomap_file: binary or full) get it prepended.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def json_blocks(doc):
    """The ```json code blocks of a Markdown file."""
    text = (ROOT / "docs" / doc).read_text()
    return re.findall(r"```json\n(.*?)```", text, flags=re.S)


def api_lines():
    """Every request line of docs/api.md, alone and all together as one connection."""
    lines = [l for l in (ROOT / "docs/api.md").read_text().splitlines() if l.startswith('{"type"')]
    seeds = [l.encode() for l in lines]
    seeds.append(("\n".join(lines) + "\n").encode())
    return seeds


def seeds():
    examples = sorted((ROOT / "examples").glob("*.json"))
    fleets = [p.read_bytes() for p in examples]
    instance_docs = [b.encode() for b in json_blocks("instance-format.md")]
    tokens = [b.encode() for doc in ("api.md", "deployment.md") for b in json_blocks(doc)
              if '"tokens"' in b]
    pedestrians = [b.encode() for b in json_blocks("fleet-sim.md") if '"pedestrians"' in b]
    maps = [p.read_bytes() for p in sorted((ROOT / "examples/maps").glob("*.bt"))]
    return {
        "api_lines": api_lines(),
        "token_file": tokens,
        "instance_file": instance_docs + fleets,
        "fleet_file": fleets + instance_docs,
        "pedestrian_file": [prefix + p for p in pedestrians for prefix in (b"\x00", b"\x01")],
        "wire_plan": [],  # binary samples: the fuzzer builds them from nothing
        "octomap_file": [b"\x01" + m for m in maps],
    }


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: fuzz_seeds.py OUT_DIR")
    out = pathlib.Path(sys.argv[1])
    for target, inputs in seeds().items():
        folder = out / target
        folder.mkdir(parents=True, exist_ok=True)
        for k, data in enumerate(inputs):
            (folder / f"seed{k:03d}").write_bytes(data)
        print(f"fuzz-seeds: {target}: {len(inputs)} seeds")


if __name__ == "__main__":
    main()
