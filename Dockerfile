# The ground station (and, with another command, the simulated aircraft) as one image.
#   docker build -t pipewatch .            # needs a Docker engine
#   docker compose up                      # see docker-compose.yml and docs/deploy.md
# The HTTP port 8000 is plain HTTP: publish it only behind a TLS reverse proxy (the compose file's
# Caddy). Secrets (database password, vehicle keys) come as files (compose secrets, volumes), not
# environment variables: GCS_DATABASE_PASSWORD_FILE, --key-file.
FROM python:3.11-slim-bookworm

ENV PYTHONUNBUFFERED=1 PYTHONDONTWRITEBYTECODE=1 PIP_NO_CACHE_DIR=1 PIP_DISABLE_PIP_VERSION_CHECK=1
# libgomp1: OpenCV's parallel loops; tini: PID 1 that forwards SIGTERM (graceful shutdown) and reaps
RUN apt-get update \
 && apt-get install -y --no-install-recommends libgomp1 tini \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /opt/pipewatch
COPY pyproject.toml setup.py constraints.txt README.md alembic.ini ./
COPY onboard ./onboard
COPY gcs ./gcs
COPY migrations ./migrations
# a regular install: the wheel ships the migrations as gcs.migrations (setup.py)
RUN pip install -c constraints.txt ".[gcs]" \
 && useradd --system --create-home --home-dir /var/lib/gcs --shell /usr/sbin/nologin gcs \
 && mkdir -p /var/lib/gcs /keys && chown gcs:gcs /var/lib/gcs /keys && chmod 0700 /var/lib/gcs /keys

USER gcs
VOLUME ["/var/lib/gcs"]
EXPOSE 8000/tcp 14600/udp
HEALTHCHECK --interval=10s --timeout=4s --start-period=60s --retries=3 \
  CMD ["python", "-c", "import sys, urllib.request; sys.exit(0 if urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=3).status == 200 else 1)"]
ENTRYPOINT ["/usr/bin/tini", "--", "python", "-m"]
CMD ["gcs", "serve", "--http", "0.0.0.0:8000", "--udp", "0.0.0.0:14600", "--data-dir", "/var/lib/gcs"]
