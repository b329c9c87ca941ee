#!/usr/bin/env bash
# `make format` and `make format-check`: clang-format (Debian's version 14) with the
# repository's .clang-format over every C++ file the project owns: *.cpp, *.hpp and *.inl
# under the source folders, never a build folder or node_modules.
# Usage: scripts/format.sh [--check]
#   without --check  rewrites every file that differs, in place;
#   --check          rewrites nothing, prints each file that differs and exits 1 if any does.
# CLANG_FORMAT names the binary (default clang-format-14, else clang-format).
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
case "${1:-}" in
  "") ;;
  --check) check=1 ;;
  *) echo "format.sh: unknown option '$1' (expected --check or nothing)" >&2; exit 2 ;;
esac

cf="${CLANG_FORMAT:-}"
if [ -z "$cf" ]; then
  if command -v clang-format-14 >/dev/null; then cf=clang-format-14; else cf=clang-format; fi
fi
command -v "$cf" >/dev/null || { echo "format.sh: $cf not found (scripts/install-deps.sh format installs it)" >&2; exit 2; }

folders=(base record sim tune image render golden reports pipeline cli python bench fuzz tests)
mapfile -d '' files < <(find "${folders[@]}" -name node_modules -prune -o -type f \
                          \( -name '*.cpp' -o -name '*.hpp' -o -name '*.inl' \) -print0 | sort -z)

differ=0
for f in "${files[@]}"; do
  if [ "$check" -eq 1 ]; then
    if ! "$cf" --style=file "$f" | cmp -s - "$f"; then
      echo "$f"
      differ=$((differ + 1))
    fi
  else
    "$cf" --style=file -i "$f"
  fi
done

if [ "$check" -eq 1 ] && [ "$differ" -gt 0 ]; then
  echo "format-check: $differ of ${#files[@]} files differ from .clang-format ($("$cf" --version | head -1)); make format rewrites them" >&2
  exit 1
fi
[ "$check" -eq 1 ] && echo "format-check: ${#files[@]} files formatted"
exit 0
