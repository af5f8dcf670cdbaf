# The recording server and its PostgreSQL: `docker compose up -d` (see docs/operations.md, "Deploy").
# Required: DEMOSHAPE_RESEARCHER_TOKEN and POSTGRES_PASSWORD (e.g. in a .env file next to this one).
# Build the wheelhouse first (`python -m pip wheel -w build/wheelhouse .`): the image installs from it.
# Ports are published on 127.0.0.1 only: put a TLS proxy on the host in front of them.
name: demoshape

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
    build:
      context: .
      args:
        PYTHON_IMAGE: ${PYTHON_IMAGE:-python:3.11-slim}
    image: ${DEMOSHAPE_IMAGE:-demoshape:latest}
    restart: unless-stopped
    depends_on:
      db:
        condition: service_healthy
    environment:
      DEMOSHAPE_DATABASE_URL: postgresql+psycopg://demoshape:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD (the database password)}@db:5432/demoshape
      DEMOSHAPE_RESEARCHER_TOKEN: ${DEMOSHAPE_RESEARCHER_TOKEN:?set DEMOSHAPE_RESEARCHER_TOKEN (a long random secret)}
      DEMOSHAPE_DASK_SCHEDULER: ${DEMOSHAPE_DASK_SCHEDULER:-}
      DEMOSHAPE_ALLOWED_ORIGINS: ${DEMOSHAPE_ALLOWED_ORIGINS:-}
      DEMOSHAPE_CORS_ORIGINS: ${DEMOSHAPE_CORS_ORIGINS:-}
      DEMOSHAPE_LOG_LEVEL: ${DEMOSHAPE_LOG_LEVEL:-warning}
    ports:
      - "127.0.0.1:${DEMOSHAPE_PORT:-8000}:8000"
    healthcheck:
      test: ["CMD", "python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=2).status != 200)"]
      interval: 10s
      timeout: 3s
      retries: 3
      start_period: 20s

volumes:
  pgdata:
