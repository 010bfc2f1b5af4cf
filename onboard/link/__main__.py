"""``python -m onboard.link keygen --vehicle ID --out FILE [--key-id N] [--force]``."""

from __future__ import annotations

import argparse
import sys

from onboard.link.auth import KeyFileError, generate_key, write_key_file


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m onboard.link", description="link utilities")
    sub = p.add_subparsers(dest="cmd", required=True)
    k = sub.add_parser("keygen", help="write a new pre-shared key file for a vehicle (mode 0600)")
    k.add_argument("--vehicle", required=True, help="vehicle id (1..32 printable ASCII)")
    k.add_argument("--out", required=True, help="key file to create")
    k.add_argument("--key-id", type=int, default=None, help="key id (default: random)")
    k.add_argument("--force", action="store_true", help="overwrite an existing file")
    args = p.parse_args(argv)
    try:
        entry = generate_key(args.vehicle, args.key_id)
        path = write_key_file(entry, args.out, overwrite=args.force)
    except (ValueError, KeyFileError, OSError) as exc:
        print(f"keygen: {exc}", file=sys.stderr)
        return 1
    print(f"wrote key {entry.key_id} for vehicle {entry.vehicle_id} to {path}")
    return 0


def keygen_main(argv: list[str]) -> int:
    """``python -m onboard keygen ...`` (same as ``python -m onboard.link keygen ...``)."""
    return main(["keygen", *argv])


if __name__ == "__main__":
    sys.exit(main())
