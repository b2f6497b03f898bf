#!/usr/bin/env bash
# SPDX-License-Identifier: LGPL-3.0-or-later
# Unpacks the benchmark poses data/*.tar.xz into DEST (default: the data/ folder of the
# repository, giving data/lion-poses/01.obj, data/horse-gallop/01.obj, ...) and checks every
# file against data/SHA256SUMS. Files that already match are left alone, so re-running is
# cheap; missing or altered files are unpacked again. Prints the folder holding the poses.
# usage: scripts/unpack_data.sh [DEST]
set -euo pipefail

die() {
  echo "unpack_data.sh: $*" >&2
  exit 1
}

for tool in xz tar; do
  command -v "$tool" >/dev/null 2>&1 ||
    die "'$tool' is needed to unpack the benchmark poses but was not found (Debian/Ubuntu: apt-get install xz-utils tar)"
done
if command -v sha256sum >/dev/null 2>&1; then
  sha256_check=(sha256sum -c)
elif command -v shasum >/dev/null 2>&1; then
  sha256_check=(shasum -a 256 -c)
else
  die "'sha256sum' (or 'shasum') is needed to check the benchmark poses but was not found"
fi

data=$(cd "$(dirname "$0")/../data" && pwd) || die "no data/ folder next to scripts/"
sums="$data/SHA256SUMS"
[ -f "$sums" ] || die "$sums is missing"
dest=${1:-$data}
mkdir -p "$dest" || die "cannot create $dest"
dest=$(cd "$dest" && pwd)

# Succeeds when every file listed in SHA256SUMS is in DEST with its checksum; with an
# argument, prints the files that are missing or differ.
verify() {
  local report
  if report=$(cd "$dest" && "${sha256_check[@]}" "$sums" 2>&1); then
    return 0
  fi
  if [ $# -gt 0 ]; then
    printf '%s\n' "$report" | grep -v ': OK$' >&2 || true
  fi
  return 1
}

if ! verify; then
  shopt -s nullglob
  archives=("$data"/*.tar.xz)
  [ ${#archives[@]} -gt 0 ] || die "no archives data/*.tar.xz in $data"
  for archive in "${archives[@]}"; do
    # -m gives the files the time of unpacking; the archives store mtime 0.
    xz -dc "$archive" | tar -xmf - --no-same-owner -C "$dest" ||
      die "unpacking $archive into $dest failed"
  done
  verify report || die "checksums do not match data/SHA256SUMS in $dest (see above)"
fi

count=$(grep -c . "$sums")
echo "Benchmark poses ($count OBJ files, checksums verified) in $dest: lion-poses/ horse-gallop/ elephant-gallop/"
