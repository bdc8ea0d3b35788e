# Sourced by .ci/run: a throw-away PostgreSQL server for the store tests.
#
# Installs the Debian package when no server binaries are present, starts a cluster in a
# temporary folder on a free local port (as the unprivileged "postgres" user when run as root),
# creates a database and exports
#   UPSETLAB_TEST_POSTGRES_URL  postgresql+psycopg://postgres@127.0.0.1:PORT/upsetlab_test
#   UPSETLAB_REQUIRE_POSTGRES=1 (the PostgreSQL tests fail instead of skipping without it)
# and defines upsetlab_pg_stop (stops the server, removes the folder; .ci/run traps it).

upsetlab_pg_bin() {
    ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1
}

if [ -z "$(upsetlab_pg_bin)" ]; then
    echo "postgres.sh: installing PostgreSQL (Debian package)" >&2
    export DEBIAN_FRONTEND=noninteractive
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq >/dev/null
    $SUDO apt-get install -y -qq postgresql >/dev/null
fi
UPSETLAB_PG_BIN="$(upsetlab_pg_bin)"
UPSETLAB_PG_DIR="$(mktemp -d /tmp/upsetlab-pg.XXXXXX)"
UPSETLAB_PG_PORT="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"

upsetlab_pg_as() {  # run a server command as a non-root user
    if [ "$(id -u)" -eq 0 ]; then
        runuser -u postgres -- "$@"
    else
        "$@"
    fi
}

if [ "$(id -u)" -eq 0 ]; then chown postgres "$UPSETLAB_PG_DIR"; fi
upsetlab_pg_as "$UPSETLAB_PG_BIN/initdb" -D "$UPSETLAB_PG_DIR/data" -U postgres -A trust \
    --no-sync -E UTF8 >"$UPSETLAB_PG_DIR/initdb.log" 2>&1
upsetlab_pg_as "$UPSETLAB_PG_BIN/pg_ctl" -D "$UPSETLAB_PG_DIR/data" -w -l "$UPSETLAB_PG_DIR/server.log" \
    -o "-p $UPSETLAB_PG_PORT -k $UPSETLAB_PG_DIR -c listen_addresses=127.0.0.1 -c fsync=off" \
    start >/dev/null
upsetlab_pg_as "$UPSETLAB_PG_BIN/createdb" -h 127.0.0.1 -p "$UPSETLAB_PG_PORT" -U postgres upsetlab_test

upsetlab_pg_stop() {
    upsetlab_pg_as "$UPSETLAB_PG_BIN/pg_ctl" -D "$UPSETLAB_PG_DIR/data" -m fast stop >/dev/null 2>&1 || true
    rm -rf "$UPSETLAB_PG_DIR"
}

export UPSETLAB_TEST_POSTGRES_URL="postgresql+psycopg://postgres@127.0.0.1:${UPSETLAB_PG_PORT}/upsetlab_test"
export UPSETLAB_REQUIRE_POSTGRES=1
echo "$UPSETLAB_TEST_POSTGRES_URL"
