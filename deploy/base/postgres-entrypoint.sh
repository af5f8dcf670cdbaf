#!/bin/bash
# The upstream postgres image's contract, the part docker-compose.yml relies on: on the first start (an empty
# PGDATA) make a cluster whose superuser is POSTGRES_USER with POSTGRES_PASSWORD and a database POSTGRES_DB;
# then run the server as the postgres user, listening on every interface of the container, password required.
set -euo pipefail
if [ "${1:-}" != postgres ]; then exec "$@"; fi
shift
if [ "$(id -u)" = 0 ]; then
  mkdir -p "$PGDATA" /var/run/postgresql
  chown -R postgres:postgres "$PGDATA" /var/run/postgresql
  chmod 700 "$PGDATA"
  exec setpriv --reuid=postgres --regid=postgres --init-groups "$0" postgres "$@"
fi
: "${POSTGRES_PASSWORD:?POSTGRES_PASSWORD is required (the superuser password)}"
user=${POSTGRES_USER:-postgres}
db=${POSTGRES_DB:-$user}
if [ ! -s "$PGDATA/PG_VERSION" ]; then
  pwfile=$(mktemp)
  printf '%s\n' "$POSTGRES_PASSWORD" >"$pwfile"
  initdb -D "$PGDATA" -U "$user" --pwfile="$pwfile" --auth-host=scram-sha-256 --auth-local=trust >/dev/null
  rm -f "$pwfile"
  echo "host all all all scram-sha-256" >>"$PGDATA/pg_hba.conf"
  # The set-up server listens on a private socket only, so no health check reports it ready.
  init_socket=$(mktemp -d)
  pg_ctl -D "$PGDATA" -w -s start -o "-c listen_addresses='' -c unix_socket_directories=$init_socket"
  if [ "$db" != postgres ]; then createdb -h "$init_socket" -U "$user" "$db"; fi
  pg_ctl -D "$PGDATA" -w -s -m fast stop
  rmdir "$init_socket"
  echo "database $db of user $user created in $PGDATA"
fi
exec postgres -D "$PGDATA" -c listen_addresses='*' "$@"
