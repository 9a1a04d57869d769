#!/usr/bin/env bash
# ctest PackageOwnership: every library the build links or loads at run time must come from a
# package that scripts/deps installs (one it lists, or a dependency of one). A package installed
# by hand on a developer's machine can then no longer hide a missing install step.
#   package_ownership.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build_dir="$1" source_dir="$2"

# The packages scripts/deps installs: its list plus everything they pull in (no recommends).
mapfile -t listed < <(sed -n '/^packages=(/,/^)/p' "$source_dir/scripts/deps" | sed 's/#.*//' \
  | tr ' ' '\n' | grep -E '^[a-z0-9][a-z0-9.+-]+$' | grep -v '^packages')
if ((${#listed[@]} == 0)); then
  echo "PackageOwnership: no package list found in $source_dir/scripts/deps"; exit 1
fi
declare -A provided=()
while read -r p; do provided["${p%%:*}"]=1; done < <(apt-cache depends --recurse --no-recommends \
  --no-suggests --no-conflicts --no-breaks --no-replaces --no-enhances "${listed[@]}" 2>/dev/null \
  | sed -n 's/^ *\(Pre\)\{0,1\}Depends: <\{0,1\}\([^ >]*\)>\{0,1\}$/\2/p; s/^\([a-z0-9][^ ]*\)$/\1/p')

# Link inputs: absolute library paths and -lNAME on every link line; run-time: ldd of each binary.
files=()
while read -r f; do files+=("$f"); done < <(
  find "$build_dir" -name link.txt -path '*CMakeFiles*' -exec cat {} + | tr ' ' '\n' \
    | grep -E '^/.*\.(so|a)(\.[0-9.]+)?$' | grep -v "^$build_dir" | sort -u)
while read -r name; do
  f="$(g++ -print-file-name="lib$name.so")"
  [[ "$f" == /* ]] && files+=("$f")
done < <(find "$build_dir" -name link.txt -path '*CMakeFiles*' -exec cat {} + | tr ' ' '\n' \
  | sed -n 's/^-l\([A-Za-z0-9_+.-]*\)$/\1/p' | sort -u)
while read -r f; do files+=("$f"); done < <(
  find "$build_dir/bin" "$build_dir/lib" -maxdepth 1 -type f -perm -u+x 2>/dev/null \
    | xargs -r ldd 2>/dev/null | sed -n 's/.*=> \(\/[^ ]*\) (.*/\1/p' | grep -v "^$build_dir" | sort -u)

# The owning package of each file, trying the merged-/usr alias and the symlink's target too
# (one dpkg query for all: each query reads the whole package database).
mapfile -t files < <(printf '%s\n' "${files[@]}" | sort -u)
candidates=()
for f in "${files[@]}"; do candidates+=("$f" "${f#/usr}" "/usr$f" "$(readlink -f "$f")"); done
declare -A owner_of=()
while IFS= read -r line; do
  pkg="${line%%: /*}" path="/${line#*: /}"
  owner_of["$path"]="${pkg%%[:,]*}"
done < <(dpkg -S "${candidates[@]}" 2>/dev/null)
owner() {
  local alt
  for alt in "$1" "${1#/usr}" "/usr$1" "$(readlink -f "$1")"; do
    [[ -n "${owner_of[$alt]:-}" ]] && { echo "${owner_of[$alt]}"; return 0; }
  done
}

failures=0 checked=0
for f in "${files[@]}"; do
  checked=$((checked + 1))
  pkg="$(owner "$f")"
  if [[ -z "$pkg" ]]; then
    echo "PackageOwnership: $f belongs to no Debian package (built or copied by hand?)"; failures=$((failures + 1))
  elif [[ -z "${provided[$pkg]:-}" ]]; then
    echo "PackageOwnership: $f is from package $pkg, which scripts/deps does not install"; failures=$((failures + 1))
  fi
done
echo "PackageOwnership: $checked files checked against ${#provided[@]} packages from scripts/deps, $failures not provided"
((checked > 0 && failures == 0))
