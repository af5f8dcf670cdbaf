# The recording server: demoshape serve on 0.0.0.0:8000, as an unprivileged user, from a normal (non-editable)
# install. The Python packages come from a wheelhouse built beside this file (no package index is asked):
#   scripts/wheelhouse              # pip wheel: build/wheelhouse/deps (the dependencies) and build/wheelhouse/app
#   docker build -t demoshape .     # or: docker compose build
# PYTHON_IMAGE is the base (python:3.11-slim from Docker Hub; scripts/deploy-test passes a stand-in built from
# Debian packages where the Hub cannot be reached). See docs/operations.md, "Deploy".
ARG PYTHON_IMAGE=python:3.11-slim

FROM ${PYTHON_IMAGE} AS install
ENV PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1
# A virtual environment that the final stage copies whole: no wheel, no source and no pip stay behind (the
# bytecode pip compiled does: it saves every start compiling numpy, scipy and the server). The dependencies are a
# layer of their own, cached while their wheels do not change; the package's wheel goes on top (pip checks there
# that every dependency is present).
COPY build/wheelhouse/deps /wheelhouse/deps
RUN python -m venv /opt/demoshape \
 && /opt/demoshape/bin/pip install --no-index --no-deps /wheelhouse/deps/*.whl
COPY build/wheelhouse/app /wheelhouse/app
RUN /opt/demoshape/bin/pip install --no-index --find-links /wheelhouse/deps /wheelhouse/app/demoshape-*.whl \
 && /opt/demoshape/bin/pip check \
 && /opt/demoshape/bin/pip uninstall -y pip

FROM ${PYTHON_IMAGE}
ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PATH=/opt/demoshape/bin:$PATH \
    DEMOSHAPE_DATA_DIR=/data \
    NUMBA_CACHE_DIR=/tmp/numba
COPY --from=install /opt/demoshape /opt/demoshape
RUN useradd --system --uid 10001 --home-dir /data --shell /usr/sbin/nologin demoshape \
 && mkdir -p /data && chown demoshape /data

WORKDIR /data
USER demoshape
VOLUME ["/data"]
EXPOSE 8000
HEALTHCHECK --interval=10s --timeout=3s --start-period=20s --retries=3 \
  CMD ["python", "-c", "import sys, urllib.request; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/api/health', timeout=2).status != 200)"]
CMD ["demoshape", "serve", "--host", "0.0.0.0", "--port", "8000"]
