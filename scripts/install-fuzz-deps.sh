#!/usr/bin/env bash
# Installs what the fuzz and sanitizer builds need: the build dependencies plus Debian's clang
# and its compiler-rt (libFuzzer, ASan, UBSan runtimes). Only those missing.
set -euo pipefail
exec bash "$(dirname "$0")/install-deps.sh" clang libclang-rt-dev
