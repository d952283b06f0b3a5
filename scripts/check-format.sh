#!/usr/bin/env bash
# Fails when a C++ source of the repository is not formatted as .clang-format says (clang-format
# 14, Debian's clang-format-14). Prints the first differences; fix them with
#   git ls-files '*.cpp' '*.h' '*.c' | xargs clang-format-14 -i
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh >/dev/null
if git ls-files -z '*.cpp' '*.h' '*.c' | xargs -0 clang-format-14 --dry-run --Werror 2>/tmp/diaphane-format.$$; then
  rm -f /tmp/diaphane-format.$$
  echo "check-format: every C++ source is formatted"
  exit 0
fi
head -40 /tmp/diaphane-format.$$ >&2
count=$(grep -c "error:" /tmp/diaphane-format.$$ || true)
rm -f /tmp/diaphane-format.$$
echo "check-format: $count places differ from .clang-format" >&2
exit 1
