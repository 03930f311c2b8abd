#!/usr/bin/env bash
# Checks that every C++ file is as clang-format (.clang-format) writes it;
# with --fix, rewrites them so. CI runs the check.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$root"
need clang-format clang-format
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  echo "check-format: formatted ${#files[@]} files"
else
  clang-format --dry-run --Werror "${files[@]}"
  echo "check-format: ${#files[@]} files as .clang-format writes them"
fi
