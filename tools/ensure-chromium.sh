#!/usr/bin/env bash
# The HTML report test opens the report in Debian's headless Chromium. Install it when
# it is missing and this machine can (root with apt-get); otherwise say that the
# browser test will be skipped. Never fails the build.
set -u
if command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1; then
    exit 0
fi
if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    export DEBIAN_FRONTEND=noninteractive
    if apt-get install -y -q chromium >/dev/null 2>&1 \
        || { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q chromium >/dev/null 2>&1; }; then
        echo "installed chromium for the HTML report test"
        exit 0
    fi
fi
echo "massprop: chromium is not available; the HTML report browser test will be skipped" >&2
exit 0
