#!/usr/bin/env bash
# A throwaway PostgreSQL server for the test suite, on 127.0.0.1 only.
#
#   bash scripts/postgres.sh [start]   install (Debian packages) if missing, start, print the URL
#   bash scripts/postgres.sh stop      stop it
#   bash scripts/postgres.sh url       print the URL of the running server (exit 1 if none)
#
# Idempotent: a server already running in the state directory is reused (its URL printed).
# State directory: $PGTEST_DIR (default /tmp/pipewatch-pg-$UID). The cluster runs as a
# non-root user (PostgreSQL refuses root): the current user, or when root, the `postgres`
# user of the Debian package (created by it). Authentication is `trust`, which is why it only
# listens on 127.0.0.1 and a private socket directory, and why it holds nothing but test data.
# The URL (SQLAlchemy, psycopg 3) goes to stdout and to $PGTEST_DIR/url; logs to stderr.
set -euo pipefail

DIR="${PGTEST_DIR:-/tmp/pipewatch-pg-$(id -u)}"
DATA="$DIR/data"
SOCK="$DIR/sock"
LOG="$DIR/server.log"
DB=gcs
ROLE=gcs
cmd="${1:-start}"

say() { echo "postgres.sh: $*" >&2; }

find_bindir() {
  local d
  if command -v pg_config >/dev/null 2>&1; then
    d="$(pg_config --bindir 2>/dev/null || true)"
    if [[ -x "$d/initdb" && -x "$d/pg_ctl" ]]; then echo "$d"; return 0; fi
  fi
  for d in $(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V -r); do
    if [[ -x "$d/initdb" && -x "$d/pg_ctl" ]]; then echo "$d"; return 0; fi
  done
  return 1
}

install_pg() {
  if [[ "$(id -u)" != 0 ]]; then
    say "PostgreSQL server binaries not found and not root: install the Debian package 'postgresql'"
    return 1
  fi
  if ! command -v apt-get >/dev/null 2>&1; then
    say "PostgreSQL server binaries not found and no apt-get to install them"
    return 1
  fi
  say "installing PostgreSQL from Debian packages (apt-get install postgresql)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2 || true
  apt-get install -y -qq --no-install-recommends postgresql >&2
}

as_owner() {
  # run "$@" as the cluster's owner
  if [[ "$(id -u)" == 0 ]]; then
    runuser -u "$OWNER" -- "$@"
  else
    "$@"
  fi
}

pick_owner() {
  if [[ "$(id -u)" != 0 ]]; then OWNER="$(id -un)"; return 0; fi
  if ! id postgres >/dev/null 2>&1; then
    say "creating system user 'postgres' to own the test cluster"
    useradd --system --home-dir /var/lib/postgresql --shell /usr/sbin/nologin postgres >&2
  fi
  OWNER=postgres
}

free_port() {
  python3 - <<'EOF'
import socket
s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()
EOF
}

running_url() {
  [[ -f "$DIR/url" && -f "$DATA/postmaster.pid" ]] || return 1
  local pid
  pid="$(head -1 "$DATA/postmaster.pid" 2>/dev/null || true)"
  [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null || return 1
  cat "$DIR/url"
}

case "$cmd" in
  url)
    running_url || { say "no test server running in $DIR"; exit 1; }
    exit 0 ;;
  stop)
    BIN="$(find_bindir)" || { say "no PostgreSQL binaries"; exit 0; }
    pick_owner
    if [[ -f "$DATA/postmaster.pid" ]]; then
      as_owner "$BIN/pg_ctl" -D "$DATA" -m fast -w stop >&2 || true
    fi
    rm -f "$DIR/url"
    exit 0 ;;
  start) ;;
  *) say "usage: $0 [start|stop|url]"; exit 2 ;;
esac

if url="$(running_url)"; then
  echo "$url"
  exit 0
fi

BIN="$(find_bindir)" || { install_pg && BIN="$(find_bindir)"; } || { say "PostgreSQL cannot be installed"; exit 3; }
pick_owner
mkdir -p "$DIR"
chmod 0755 "$DIR"
[[ "$(id -u)" == 0 ]] && chown "$OWNER" "$DIR"

if [[ ! -f "$DATA/PG_VERSION" ]]; then
  rm -rf "$DATA"
  as_owner mkdir -p "$DATA" "$SOCK"
  as_owner "$BIN/initdb" -D "$DATA" -U "$ROLE" -A trust -E UTF8 --no-locale --no-sync >"$DIR/initdb.log" 2>&1 \
    || { say "initdb failed: $(tail -3 "$DIR/initdb.log")"; exit 3; }
fi
as_owner mkdir -p "$SOCK"

port="$(free_port)"
# fsync off: a throwaway test cluster; max_connections for several GCS processes + the tests
as_owner "$BIN/pg_ctl" -D "$DATA" -l "$LOG" -w -t 60 \
  -o "-p $port -k $SOCK -c listen_addresses=127.0.0.1 -c fsync=off -c synchronous_commit=off -c full_page_writes=off -c max_connections=200" \
  start >&2 || { say "server did not start: $(tail -5 "$LOG" 2>/dev/null)"; exit 3; }

if ! as_owner "$BIN/psql" -h "$SOCK" -p "$port" -U "$ROLE" -d postgres -Atqc "SELECT 1 FROM pg_database WHERE datname='$DB'" | grep -q 1; then
  as_owner "$BIN/createdb" -h "$SOCK" -p "$port" -U "$ROLE" "$DB"
fi
url="postgresql+psycopg://$ROLE@127.0.0.1:$port/$DB"
echo "$url" > "$DIR/url"
chmod 0644 "$DIR/url"
say "PostgreSQL $("$BIN/postgres" --version | awk '{print $3}') on 127.0.0.1:$port (data $DATA)"
echo "$url"
