# A stand-in for python:3.11-slim where Docker Hub cannot be reached: Debian 12's Python 3.11 (with venv) on a
# debootstrapped minimal root file system (scripts/deploy-test builds and imports DEBIAN_IMAGE).
ARG DEBIAN_IMAGE=demoshape-base/debian:bookworm
FROM ${DEBIAN_IMAGE}
ENV LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends python3 python3-venv ca-certificates \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin \
 && ln -s /usr/bin/python3 /usr/local/bin/python
CMD ["python3"]
