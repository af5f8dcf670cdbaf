# A stand-in for haproxy:2.6 where Docker Hub cannot be reached: Debian 12's HAProxy 2.6, reading its
# configuration where the upstream image does (/usr/local/etc/haproxy/haproxy.cfg), as the haproxy user.
ARG DEBIAN_IMAGE=demoshape-base/debian:bookworm
FROM ${DEBIAN_IMAGE}
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends haproxy \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin \
 && mkdir -p /usr/local/etc/haproxy
USER haproxy
STOPSIGNAL SIGUSR1
CMD ["haproxy", "-W", "-db", "-f", "/usr/local/etc/haproxy/haproxy.cfg"]
