#!/usr/bin/env bash
# Formats every C++ source of the project with the repository's .clang-format.
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files '*.h' '*.cc' | xargs clang-format -i
