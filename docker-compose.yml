# Ground station + PostgreSQL + one simulated aircraft behind a TLS reverse proxy (docs/deploy.md).
#
#   mkdir -p secrets && (umask 077; openssl rand -hex 24 > secrets/postgres_password)
#   docker compose up -d && docker compose logs -f gcs
#   docker compose exec gcs cat /var/lib/gcs/initial-admin-password   # first login: user admin
#   open https://localhost/  (Caddy's local CA: trust it, see docs/deploy.md)
#
# Only the proxy (Caddy, HTTPS on 443; 80 redirects to it) and the link (UDP 14600, every
# datagram authenticated) are published. The ground station's HTTP port is reachable inside the
# compose network only, from the proxy. The database password is a compose secret (a file mounted
# at /run/secrets/postgres_password), never an environment variable.
# Volumes: pgdata (database), gcsdata (snapshots, write journal, issued vehicle keys), keys (the
# pre-shared link key shared by the ground station and the simulated aircraft), caddydata (the
# proxy's local CA and certificates). The 3D view (viser) has no authentication of its own, so it
# is off here; see docs/deploy.md.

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
      POSTGRES_PASSWORD_FILE: /run/secrets/postgres_password
    secrets:
      - postgres_password
    volumes:
      - pgdata:/var/lib/postgresql/data
    networks:
      - backend
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U gcs -d gcs"]
      interval: 5s
      timeout: 3s
      retries: 20
      start_period: 10s
    restart: unless-stopped

  mosquitto:
    # MQTT broker for alerts (pipewatch/alerts), vehicle state and availability (docs/integrations.md).
    # Reachable inside the compose network only (anonymous there); to publish 1883/8883 to a control
    # room, give it TLS and passwords first (docs/integrations.md "Broker") and set GCS_MQTT__USERNAME,
    # GCS_MQTT__PASSWORD_FILE and GCS_MQTT__TLS on the gcs service.
    image: eclipse-mosquitto:2
    command: ["mosquitto", "-c", "/mosquitto-no-auth.conf"]
    expose:
      - "1883"
    networks:
      - backend
    healthcheck:
      test: ["CMD", "mosquitto_sub", "-t", "$$SYS/broker/uptime", "-C", "1", "-W", "3"]
      interval: 10s
      timeout: 5s
      retries: 5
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
    network_mode: none
    restart: "no"

  gcs:
    <<: *image
    command: ["gcs", "serve", "--http", "0.0.0.0:8000", "--udp", "0.0.0.0:14600",
              "--data-dir", "/var/lib/gcs", "--key-file", "/keys"]
    environment:
      GCS_DATABASE_URL: postgresql+psycopg://gcs@postgres:5432/gcs
      GCS_DATABASE_PASSWORD_FILE: /run/secrets/postgres_password
      GCS_VIZ3D: "off"
      GCS_RETENTION__SNAPSHOT_DAYS: "30"
      GCS_RETENTION__MAX_SNAPSHOT_MB: "20000"
      # behind the TLS proxy: its X-Forwarded-For/-Proto are believed (and only its), cookies Secure
      GCS_TRUSTED_PROXIES: 172.30.80.10
      GCS_AUTH__COOKIE_SECURE: always
      # alerts and vehicle state to the broker (the station keeps working, queueing, while it is down)
      GCS_MQTT__HOST: mosquitto
      GCS_MQTT__PORT: "1883"
    secrets:
      - postgres_password
    expose:
      - "8000"
    ports:
      - "14600:14600/udp"
    volumes:
      - gcsdata:/var/lib/gcs
      - keys:/keys:ro
    networks:
      - backend
    depends_on:
      postgres:
        condition: service_healthy
      keys:
        condition: service_completed_successfully
      mosquitto:
        condition: service_started
    healthcheck:
      test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=3).status == 200 else 1)"]
      interval: 10s
      timeout: 4s
      retries: 3
      start_period: 60s
    stop_grace_period: 30s
    restart: unless-stopped

  proxy:
    # TLS in front of the ground station: Caddy (Docker Hub "caddy"; Debian package "caddy"),
    # certificates from its own local CA (the Caddyfile equivalent is "tls internal", docs/deploy.md).
    # Set GCS_HOSTNAME to the name operators use (default localhost).
    image: caddy:2
    command: ["caddy", "reverse-proxy", "--from", "https://${GCS_HOSTNAME:-localhost}", "--to", "gcs:8000",
              "--internal-certs"]
    ports:
      - "443:443/tcp"
      - "80:80/tcp"
    volumes:
      - caddydata:/data
    networks:
      backend:
        ipv4_address: 172.30.80.10
    depends_on:
      gcs:
        condition: service_healthy
    # no health check: the certificate is for GCS_HOSTNAME, which may not resolve inside the container
    restart: unless-stopped

  aircraft:
    # the simulated autopilot + the onboard agent flying the thesis scenario with intruders
    <<: *image
    command: ["onboard", "fly", "--sim", "--scenario", "flight5", "--gcs", "gcs:14600",
              "--key-file", "/keys/uav1.key", "--max-duration", "600"]
    volumes:
      - keys:/keys:ro
    networks:
      - backend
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
  caddydata:

secrets:
  postgres_password:
    file: ./secrets/postgres_password

networks:
  backend:
    ipam:
      config:
        - subnet: 172.30.80.0/24
