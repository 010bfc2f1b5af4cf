"""``python -m gcs COMMAND ...``: one sub-command per job, each imported only when used.

Each entry maps a command to ``module:function``; the function takes ``argv`` and returns the
exit code.
"""

from __future__ import annotations

import importlib
import logging
import sys

COMMANDS: dict[str, tuple[str, str]] = {
    "serve": ("gcs.app:serve_main", "run the ground station (UDP ingest, detection, alerts, REST, dashboard)"),
    "ingest": ("gcs.ingest.cli:ingest_main", "receive a UDP stream and print link statistics"),
    "detect": ("gcs.detect.cli:detect_main", "third-party interference detection over a recorded flight"),
    "evaluate": ("gcs.detect.cli:evaluate_main", "score interference detections against labels.jsonl"),
    "train-cascade": ("gcs.classify.cli:train_main", "train a Haar cascade (OpenCV XML)"),
    "eval-cascade": ("gcs.classify.cli:eval_main", "evaluate a Haar cascade on a test set"),
    "replay": ("gcs.replay:replay_main", "stream a recorded flight into a ground station"),
    "users": ("gcs.auth.cli:users_main", "operator accounts: add | list | remove | passwd | set-role | disable | enable"),
    "tokens": ("gcs.auth.cli:tokens_main", "API tokens: create | list | revoke"),
    "keys": ("gcs.auth.cli:keys_main", "vehicle link keys: issue | rotate | retire | list"),
    "routes": ("gcs.geo.cli:routes_main", "pipeline routes from GIS files: import | list | delete"),
    "report": ("gcs.geo.cli:report_main", "patrol report of a flight: FLIGHT_ID --out FILE.html|FILE.pdf"),
    "demo": ("gcs.demo:demo_main", "the whole system: ground station + simulated aircraft with intruders, until Ctrl-C"),
}


def _usage() -> str:
    lines = ["usage: python -m gcs COMMAND [options]", "", "commands:"]
    lines += [f"  {name:<14} {help_}" for name, (_, help_) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage())
        return 0 if argv else 2
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"gcs: unknown command {name!r}\n\n{_usage()}", file=sys.stderr)
        return 2
    module, _, func = COMMANDS[name][0].partition(":")
    return int(getattr(importlib.import_module(module), func)(rest) or 0)
