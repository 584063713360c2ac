#!/usr/bin/env bash
# CI step: every C++ file of the repository is formatted as the committed .clang-format says (clang-format 14,
# Debian 12's). Prints the files that are not, with the command that formats them.
set -euo pipefail
cd "$(dirname "$0")/../.."

export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends clang-format >/dev/null

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cxx' '*.hxx' '*.cpp' '*.hpp' '*.h')
else
  mapfile -t files < <(find . -path './build*' -prune -o -type f \( -name '*.cxx' -o -name '*.hxx' -o -name '*.cpp' \
                         -o -name '*.hpp' -o -name '*.h' \) -print | sort)
fi
unformatted=()
for file in "${files[@]}"; do
  clang-format --dry-run -Werror "$file" >/dev/null 2>&1 || unformatted+=("$file")
done
if [ "${#unformatted[@]}" -ne 0 ]; then
  printf 'not formatted: %s\n' "${unformatted[@]}" >&2
  echo "format them with: clang-format -i ${unformatted[*]}" >&2
  exit 1
fi
echo "clang-format: ${#files[@]} files formatted as .clang-format says"
