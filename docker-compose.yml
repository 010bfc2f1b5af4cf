# Ground station + PostgreSQL + one simulated aircraft (docs/deploy.md).
#
#   echo "POSTGRES_PASSWORD=$(openssl rand -hex 24)" > .env
#   docker compose up -d && docker compose logs -f gcs
#   docker compose exec gcs cat /var/lib/gcs/initial-admin-password   # first login: user admin
#
# Volumes: pgdata (database), gcsdata (snapshots, write journal, issued vehicle keys), keys (the
# pre-shared link key shared by the ground station and the simulated aircraft).
# The 3D view (viser) has no authentication of its own, so it is off here; see docs/deploy.md.

x-image: &image
  image: pipewatch:latest
  build:
    context: .

services:
  postgres:
    image: postgres:15-bookworm
    environment:
      POSTGRES_DB: gcs
      POSTGRES_USER: gcs
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?put POSTGRES_PASSWORD=... in .env}
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U gcs -d gcs"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 10s
    restart: unless-stopped

  keys:
    # one-shot: the aircraft's link key, made once and kept in the keys volume
    <<: *image
    user: "0"
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        test -s /keys/uav1.key || python -m onboard.link keygen --vehicle uav1 --out /keys/uav1.key;
        chown -R gcs:gcs /keys && chmod 600 /keys/uav1.key
    volumes:
      - keys:/keys
    restart: "no"

  gcs:
    <<: *image
    command: ["gcs", "serve", "--http", "0.0.0.0:8000", "--udp", "0.0.0.0:14600",
              "--data-dir", "/var/lib/gcs", "--key-file", "/keys"]
    environment:
      GCS_DATABASE_URL: postgresql+psycopg://gcs:${POSTGRES_PASSWORD:?put POSTGRES_PASSWORD=... in .env}@postgres:5432/gcs
      GCS_VIZ3D: "off"
      GCS_RETENTION__SNAPSHOT_DAYS: "30"
      GCS_RETENTION__MAX_SNAPSHOT_MB: "20000"
    ports:
      - "8000:8000/tcp"
      - "14600:14600/udp"
    volumes:
      - gcsdata:/var/lib/gcs
      - keys:/keys:ro
    depends_on:
      postgres:
        condition: service_healthy
      keys:
        condition: service_completed_successfully
    healthcheck:
      test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=3).status == 200 else 1)"]
      interval: 10s
      timeout: 4s
      retries: 3
      start_period: 60s
    stop_grace_period: 30s
    restart: unless-stopped

  aircraft:
    # the simulated autopilot + the onboard agent flying the thesis scenario with intruders
    <<: *image
    command: ["onboard", "fly", "--sim", "--scenario", "flight5", "--gcs", "gcs:14600",
              "--key-file", "/keys/uav1.key", "--max-duration", "600"]
    volumes:
      - keys:/keys:ro
    depends_on:
      gcs:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import os; os.kill(1, 0)"]
      interval: 10s
      timeout: 3s
      retries: 3
    restart: on-failure

volumes:
  pgdata:
  gcsdata:
  keys:
