#!/usr/bin/env bash
# node --test over the given files, failing the run when a test skipped or was left as a
# todo (node's runner counts both as passing): `make test` runs every test.
set -euo pipefail
tap=$(mktemp)
trap 'rm -f "$tap"' EXIT
node --test --test-reporter=spec --test-reporter-destination=stdout \
    --test-reporter=tap --test-reporter-destination="$tap" "$@"
for kind in skipped todo; do
    n=$(sed -n "s/^# $kind \([0-9]*\)$/\1/p" "$tap" | tail -1)
    if [ "${n:-missing}" != 0 ]; then
        echo "massprop: node --test $*: $kind ${n:-(no count in the TAP summary)}, and every test must run" >&2
        grep -E "# (SKIP|TODO)" "$tap" >&2 || true
        exit 1
    fi
done
