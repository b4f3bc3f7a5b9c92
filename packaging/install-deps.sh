#!/usr/bin/env bash
# Installs the Debian 12 packages RBPF Studio builds against (run as root).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
export DEBIAN_FRONTEND=noninteractive
apt-get update
# shellcheck disable=SC2046
apt-get install -y --no-install-recommends $(grep -v '^#' "$here/debian-packages.txt")
