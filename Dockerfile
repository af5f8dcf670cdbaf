# The recording server: demoshape serve on 0.0.0.0:8000, as an unprivileged user.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    DEMOSHAPE_DATA_DIR=/data \
    NUMBA_CACHE_DIR=/tmp/numba

WORKDIR /src
COPY pyproject.toml README.md ./
COPY demoshape ./demoshape
COPY server ./server
COPY storage ./storage
COPY web ./web
# A normal install: web/ and the Alembic migrations are package data, so site-packages holds all the server needs
# (tests/hardening/test_deploy.py serves and migrates from such an install). The sources go; nothing shadows it.
RUN pip install . \
 && cd / && rm -rf /src \
 && useradd --system --uid 10001 --home-dir /data --shell /usr/sbin/nologin demoshape \
 && mkdir -p /data && chown demoshape /data

WORKDIR /data
USER demoshape
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=10s --timeout=3s --start-period=20s --retries=3 \
  CMD ["python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=2).status != 200)"]
CMD ["demoshape", "serve", "--host", "0.0.0.0", "--port", "8000"]
