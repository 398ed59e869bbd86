#!/bin/sh
# The seeded command-line fuzzer (tests/cli/cli_fuzz.py): a small budget here,
# FOILX_TEST_MULTIPLIER for the long mode.
exec python3 "$(dirname "$0")/cli_fuzz.py" "$1"
