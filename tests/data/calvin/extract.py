#!/usr/bin/env python3
"""Build calvin.tsv from CALVIN's language-annotation YAML files.

Usage: python extract.py DIR [OUT]

DIR holds new_playtable.yaml and new_playtable_validation.yaml (CALVIN,
calvin_models/conf/annotations/). Every instruction of every task in both
files is kept; rows are deduplicated on (task, text) and sorted, so the
output is deterministic. OUT defaults to standard output.

Columns: task, text, action, colour, cls, in_domain (see README.md).
"""

import re
import sys
from pathlib import Path

import yaml

FILES = ("new_playtable.yaml", "new_playtable_validation.yaml")
HEADER = ("task", "text", "action", "colour", "cls", "in_domain")


def label(task):
    """(action, colour, cls, in_domain) for a CALVIN task name."""
    m = re.fullmatch(r"lift_(red|blue|pink)_block_table", task)
    if m:
        return "pick-up", m.group(1), "box", "yes"
    m = re.fullmatch(r"push_(red|blue|pink)_block_(left|right)", task)
    if m:
        return "slide", m.group(1), "box", "yes"
    if task == "stack_block":
        return "place", "-", "box", "yes"
    # Out of domain: the block lifted from / placed into the sliding cabinet
    # (lift_*_block_slider, place_in_slider) or the drawer (lift_*_block_drawer,
    # place_in_drawer, push_into_drawer), the sliding door (move_slider_*),
    # the drawer itself (open_/close_drawer), rotation (rotate_*),
    # unstacking (unstack_block), the light bulb and its switch, the LED and
    # its button (turn_on/off_lightbulb, turn_on/off_led).
    known_out = re.fullmatch(
        r"lift_(red|blue|pink)_block_(slider|drawer)|place_in_(slider|drawer)"
        r"|push_into_drawer|move_slider_(left|right)|(open|close)_drawer"
        r"|rotate_(red|blue|pink)_block_(left|right)|unstack_block"
        r"|turn_(on|off)_(lightbulb|led)",
        task,
    )
    if not known_out:
        raise SystemExit(f"unclassified CALVIN task: {task}")
    return "-", "-", "-", "no"


def clean(text):
    return " ".join(str(text).split())


def main(argv):
    if len(argv) not in (2, 3):
        raise SystemExit(__doc__)
    src = Path(argv[1])
    rows = set()
    for name in FILES:
        data = yaml.safe_load((src / name).read_text(encoding="utf-8"))
        for task, texts in data.items():
            for text in texts:
                text = clean(text)
                if text:
                    rows.add((task, text) + label(task))
    lines = ["\t".join(HEADER)] + ["\t".join(r) for r in sorted(rows)]
    out = "\n".join(lines) + "\n"
    if len(argv) == 3:
        Path(argv[2]).write_text(out, encoding="utf-8")
    else:
        sys.stdout.write(out)


if __name__ == "__main__":
    main(sys.argv)
