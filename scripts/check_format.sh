#!/usr/bin/env bash
# The house style: every C++ file git tracks follows the root .clang-format (clang-format 14,
# Debian's clang-format package). Exit status 1 with the files that do not, and the fix:
#   scripts/check_format.sh          check (what .ci/run does)
#   scripts/check_format.sh --fix    format them in place
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
if ! command -v clang-format >/dev/null; then
  echo "check_format: clang-format is missing: apt-get install clang-format (scripts/install_deps.sh installs it)" >&2
  exit 1
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp' '*.cc')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  echo "check_format: formatted ${#files[@]} files"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "check_format: ${#bad[@]} of ${#files[@]} files do not follow .clang-format ($(clang-format --version | head -1)):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix: scripts/check_format.sh --fix (then review and commit the diff)" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files follow .clang-format"
