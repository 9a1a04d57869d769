#!/usr/bin/env bash
# ctest RepositoryHygiene: no scratch output is committed (logs, temp files, Python caches), and
# no file over 10 MB outside data/ and docs/results/ (where shipped data sets and reports live).
#   repository_hygiene.sh SOURCE_DIR
set -uo pipefail
cd "$1" || exit 1
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "RepositoryHygiene: $1 is not a git checkout; nothing to check"; exit 77
fi
failures=0
while IFS= read -r f; do
  case "$f" in
    *.log | *.tmp | *.tmp.* | *.pyc | __pycache__/* | */__pycache__/* | *.db-wal | *.db-shm | core | core.[0-9]*)
      echo "RepositoryHygiene: scratch file committed: $f"; failures=$((failures + 1)) ;;
  esac
  case "$f" in data/* | docs/results/*) continue ;; esac
  if [[ -f "$f" ]] && (($(stat -c %s "$f") > 10 * 1024 * 1024)); then
    echo "RepositoryHygiene: $f is over 10 MB (large files belong in data/ or docs/results/)"
    failures=$((failures + 1))
  fi
done < <(git ls-files)
echo "RepositoryHygiene: $(git ls-files | wc -l) tracked files, $failures problems"
((failures == 0))
