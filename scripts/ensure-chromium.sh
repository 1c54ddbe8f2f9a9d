#!/usr/bin/env bash
# The browser tests drive Debian's Chromium; Playwright cannot download a browser on these
# machines. Installs it with apt-get when it is missing (as root), or says what to do.
set -euo pipefail
CHROMIUM_PATH="${CHROMIUM_PATH:-/usr/lib/chromium/chromium}"
if [ -x "$CHROMIUM_PATH" ]; then exit 0; fi
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null; then
  echo "Chromium is missing: installing Debian's chromium package (about 30 s)..."
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
  exit 0
fi
echo "Chromium was not found at $CHROMIUM_PATH." >&2
echo "Install it (sudo apt-get install chromium) or set CHROMIUM_PATH to a Chromium binary." >&2
exit 1
