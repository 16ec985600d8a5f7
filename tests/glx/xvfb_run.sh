#!/usr/bin/env bash
# Runs a command under a private Xvfb (scripts/lib.sh start_xvfb) unless a
# DISPLAY is already given, and ends the server afterwards.
source "$(dirname "$0")/../../scripts/lib.sh"
trap stop_xvfb EXIT
start_xvfb
"$@"
