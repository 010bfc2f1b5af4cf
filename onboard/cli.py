"""``python -m onboard COMMAND ...``: one sub-command per job, each imported only when used.

Each entry maps a command to ``module:function``; the function takes ``argv`` (the words after
the command) and returns the exit code, so that commands stay independent and the agent never
imports what it does not run.
"""

from __future__ import annotations

import importlib
import logging
import sys

COMMANDS: dict[str, tuple[str, str]] = {
    "detect": ("onboard.perception.cli:detect_main", "run pipeline detection over a recorded flight"),
    "evaluate": ("onboard.navigation.cli:evaluate_main",
                 "score detections against labels.jsonl (Tables 7-2/7-3, vision state 7-5/7-6/7-7)"),
    "stream": ("onboard.link.cli:stream_main", "stream frames and detections to the ground station"),
    "fly": ("onboard.navigation.cli:fly_main", "follow the pipeline (closed loop with --sim)"),
    "fixed-wing": ("onboard.navigation.cli:fixed_wing_main", "thesis 6.5 fixed-wing navigator check"),
    "keygen": ("onboard.link.__main__:keygen_main", "write a pre-shared link key file for a vehicle"),
}


def _usage() -> str:
    lines = ["usage: python -m onboard COMMAND [options]", "", "commands:"]
    lines += [f"  {name:<10} {help_}" for name, (_, help_) in COMMANDS.items()]
    lines += ["", "python -m onboard.sim record|preview ... for the simulator"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"onboard: unknown command {name!r}\n\n{_usage()}", file=sys.stderr)
        return 2
    module, _, func = COMMANDS[name][0].partition(":")
    return int(getattr(importlib.import_module(module), func)(rest) or 0)
