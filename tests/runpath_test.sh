#!/usr/bin/env bash
# Every executable and shared library of the build tree searches for its libraries only in
# absolute or $ORIGIN-relative directories. The dynamic loader resolves an empty RPATH or
# RUNPATH element ("/x/build:") and a relative one against the current directory, so a
# libm.so.6 planted where someone runs build/bench/ctrlbench would run its code before main.
set -euo pipefail
build_dir=$1

bad=0
checked=0
seen_ctrlbench=0
# Every ELF executable or shared library but the probes CMake compiles when it configures.
while IFS= read -r -d '' file; do
  [ "$(head -c 4 "$file" | od -An -c | tr -d ' ')" = '177ELF' ] || continue
  dynamic=$(LC_ALL=C readelf -d "$file" 2>/dev/null) || continue
  checked=$((checked + 1))
  [ "$file" = "$build_dir/bench/ctrlbench" ] && seen_ctrlbench=1
  while IFS= read -r line; do
    # " 0x...1d (RUNPATH)            Library runpath: [/x/build:]"
    [[ $line =~ \((RPATH|RUNPATH)\).*\[(.*)\] ]] || continue
    kind=${BASH_REMATCH[1]}
    path=${BASH_REMATCH[2]}
    IFS=: read -r -a elements <<< "$path:"  # read drops one trailing empty field: this one
    for e in "${elements[@]}"; do
      case $e in
        /* | '$ORIGIN' | '$ORIGIN/'* | '${ORIGIN}' | '${ORIGIN}/'*) ;;
        *)
          echo "$file: $kind [$path] has the element '$e', resolved against the current directory" >&2
          bad=$((bad + 1))
          ;;
      esac
    done
  done <<< "$dynamic"
done < <(find "$build_dir" -type f \( -perm -u+x -o -name '*.so*' \) -not -path '*/CMakeFiles/*' -print0)

echo "checked the dynamic sections of $checked ELF files"
if [ "$seen_ctrlbench" != 1 ]; then
  echo "$build_dir/bench/ctrlbench was not among them: is this the build directory?" >&2
  exit 1
fi
if [ "$bad" -gt 0 ]; then
  echo "$bad empty or relative RPATH/RUNPATH elements" >&2
  exit 1
fi
echo "no empty or relative RPATH/RUNPATH element"
