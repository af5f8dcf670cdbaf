# The recording server and its PostgreSQL: `docker compose up -d` (see docs/operations.md, "Deploy").
# Required: DEMOSHAPE_RESEARCHER_TOKEN and POSTGRES_PASSWORD (e.g. in a .env file next to this one).
# Build the wheelhouse first (scripts/wheelhouse: pip wheel on the host): the image installs from it.
# Ports are published on 127.0.0.1 only: put a TLS proxy on the host in front of them.
# `docker compose --profile scale up -d` adds two more app processes (app1, app2) behind HAProxy (proxy, on
# DEMOSHAPE_SCALE_PORT, deploy/haproxy.cfg); all share the database, and only `app` runs the embedded job worker.
name: demoshape

x-app: &app
  build:
    context: .
    args:
      PYTHON_IMAGE: ${PYTHON_IMAGE:-python:3.11-slim}
  image: ${DEMOSHAPE_IMAGE:-demoshape:latest}
  restart: unless-stopped
  depends_on:
    db:
      condition: service_healthy
  volumes:
    - appdata:/data  # exports and caches; named, so that down keeps it and down -v removes it
  environment: &app-env
    DEMOSHAPE_DATABASE_URL: postgresql+psycopg://demoshape:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD (the database password)}@db:5432/demoshape
    DEMOSHAPE_RESEARCHER_TOKEN: ${DEMOSHAPE_RESEARCHER_TOKEN:?set DEMOSHAPE_RESEARCHER_TOKEN (a long random secret)}
    DEMOSHAPE_DASK_SCHEDULER: ${DEMOSHAPE_DASK_SCHEDULER:-}
    DEMOSHAPE_ALLOWED_ORIGINS: ${DEMOSHAPE_ALLOWED_ORIGINS:-}
    DEMOSHAPE_CORS_ORIGINS: ${DEMOSHAPE_CORS_ORIGINS:-}
    DEMOSHAPE_LOG_LEVEL: ${DEMOSHAPE_LOG_LEVEL:-warning}
  healthcheck:
    test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=2).status != 200)"]
    interval: 10s
    timeout: 3s
    retries: 3
    start_period: 20s

x-replica: &replica
  <<: *app
  profiles: ["scale"]
  depends_on:  # after app is healthy (migrations run under a lock, but one process migrates while two wait)
    db:
      condition: service_healthy
    app:
      condition: service_healthy
  environment: &replica-env
    <<: *app-env
    DEMOSHAPE_EMBEDDED_WORKER: "false"  # one job worker in all: app's

services:
  db:
    image: ${POSTGRES_IMAGE:-postgres:15}
    restart: unless-stopped
    environment:
      POSTGRES_USER: demoshape
      POSTGRES_DB: demoshape
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD (the database password)}
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U demoshape -d demoshape"]
      interval: 5s
      timeout: 3s
      retries: 10
      start_period: 10s

  app:
    <<: *app
    environment:
      <<: *app-env
      DEMOSHAPE_INSTANCE: app  # each process's name in /api/health and on the games it plays (a stable one:
      # a recreated container keeps it, so its own games left playing are marked at once, not after 30 s)
    ports:
      - "127.0.0.1:${DEMOSHAPE_PORT:-8000}:8000"

  app1:
    <<: *replica
    environment:
      <<: *replica-env
      DEMOSHAPE_INSTANCE: app1

  app2:
    <<: *replica
    environment:
      <<: *replica-env
      DEMOSHAPE_INSTANCE: app2

  proxy:
    image: ${HAPROXY_IMAGE:-haproxy:2.6}
    profiles: ["scale"]
    restart: unless-stopped
    # -n caps the connections below deploy/haproxy.cfg's maxconn 20000, which needs ~40,000 file descriptors: more
    # than a container may open on a host whose limit is 20,000 (HAProxy then exits at start)
    command: ["haproxy", "-W", "-db", "-n", "9000", "-f", "/usr/local/etc/haproxy/haproxy.cfg"]
    depends_on:
      app1:
        condition: service_healthy
      app2:
        condition: service_healthy
    volumes:
      - ./deploy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    ports:
      - "127.0.0.1:${DEMOSHAPE_SCALE_PORT:-8080}:8000"

volumes:
  pgdata:
  appdata:
