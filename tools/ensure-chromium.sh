#!/usr/bin/env bash
# The HTML report test and the page tests open massprop in Debian's headless Chromium.
# Install it when it is missing and this machine can (root with apt-get); otherwise fail,
# saying what is missing: `make test` runs every test, and a test without its browser
# would otherwise pass by skipping.
#
# Chromium is the one test dependency without an exact pin: Debian's archive keeps only
# the current build of a package (security updates replace it), so a pinned version would
# stop installing at the next update. The version used is printed here, and the page
# tests check numbers computed by the WebAssembly core, not anything a Chromium release
# changes.
set -u
found() { command -v chromium || command -v chromium-browser; }
if ! found >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        export DEBIAN_FRONTEND=noninteractive
        apt-get install -y -q chromium >/dev/null 2>&1 \
            || { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q chromium >/dev/null 2>&1; }
    fi
fi
if ! found >/dev/null 2>&1; then
    echo "massprop: Chromium is missing and could not be installed (it needs root and apt-get):" \
        "the HTML report and page tests need it; install Debian's chromium package" >&2
    exit 1
fi
echo "massprop: the browser tests use $("$(found)" --version 2>/dev/null | head -1)"
