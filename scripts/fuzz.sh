#!/usr/bin/env bash
# Builds the `fuzz` preset (clang 14, ASan + UBSan, libFuzzer) and runs every harness of
# tests/fuzz for SECONDS each (default 5), seeded from tests/fuzz/corpus/<harness>/ with its
# dictionary. Fails when any harness finds a crash, a sanitizer report, a leak, a timeout
# (-timeout, per input) or an out-of-memory (-rss_limit_mb); the input is kept under
# build/fuzz/runs/artifacts/ and reproduces with `build/fuzz/tests/fuzz/<harness> <file>`.
# Usage: scripts/fuzz.sh [SECONDS [HARNESS...]]; FUZZ_FLAGS adds libFuzzer flags (e.g.
# FUZZ_FLAGS=-runs=1000000 scripts/fuzz.sh 3600 mesh_obj_fuzz). New inputs go to
# build/fuzz/runs/corpus/<harness>/, never into the repository's seeds. FUZZ_NO_BUILD=1 runs
# the harnesses already built.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-5}"
shift || true
if [ -z "${FUZZ_NO_BUILD:-}" ]; then scripts/build.sh fuzz >/dev/null; fi

bin=build/fuzz/tests/fuzz
runs=build/fuzz/runs
mkdir -p "$runs/artifacts" "$runs/dict" "$runs/logs"

# The dictionary of each harness (libFuzzer takes one: shared JSON syntax is prepended).
dictionary() {
  local parts=()
  case "$1" in
    mesh_obj_fuzz) parts=(obj) ;;
    mesh_off_fuzz) parts=(off) ;;
    mesh_ply_fuzz) parts=(ply) ;;
    mesh_stl_fuzz) parts=(stl) ;;
    mesh_gltf_fuzz | mesh_glb_fuzz) parts=(json gltf) ;;
    light_fuzz) parts=(json lights) ;;
    preset_fuzz) parts=(json parameters) ;;
    set_fuzz) parts=(parameters) ;;
    manifest_fuzz) parts=(json manifest) ;;
    batch_fuzz) parts=(json) ;;
    *) return 0 ;;
  esac
  local out="$runs/dict/$1.dict"
  : >"$out"
  for part in "${parts[@]}"; do cat "tests/fuzz/dict/$part.dict" >>"$out"; done
  echo "-dict=$out"
}

# Per-harness flags: OpenImageIO keeps process-wide caches (ustrings, image cache entries)
# that LeakSanitizer reports as leaks, so the image and environment-map harnesses run
# without leak detection.
extra_flags() {
  case "$1" in
    image_* | environment_*) echo "-detect_leaks=0" ;;
  esac
}

# By default every harness but the image and environment-map ones: libpng and OpenEXR (under
# OpenImageIO; not ours, not instrumented) spend longer than -timeout on some tiny malformed
# headers within seconds of fuzzing, so those run only when named (see docs/reliability.md).
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for exe in "$bin"/*_fuzz; do
    case "$(basename "$exe")" in
      image_* | environment_*) ;;
      *) harnesses+=("$(basename "$exe")") ;;
    esac
  done
fi

failed=()
printf '%-16s %10s %8s %8s  %s\n' harness executions cov ft result
for name in "${harnesses[@]}"; do
  mkdir -p "$runs/corpus/$name"
  log="$runs/logs/$name.log"
  dict="$(dictionary "$name")"
  status=0
  # -max_len 1 MiB: room for binary meshes and for inputs large enough to show superlinear
  # reading; -timeout 10 s per input; -rss_limit_mb also caps single allocations.
  "$bin/$name" "$runs/corpus/$name" "tests/fuzz/corpus/$name" ${dict:+"$dict"} \
    -max_total_time="$seconds" -max_len=1048576 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$runs/artifacts/$name-" $(extra_flags "$name") \
    ${FUZZ_FLAGS:-} \
    >"$log" 2>&1 || status=$?
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")"
  if [ "$status" -eq 0 ]; then
    result=ok
  else
    result="FAILED (exit $status; see $log)"
    failed+=("$name")
  fi
  printf '%-16s %10s %8s %8s  %s\n' "$name" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$result"
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}; inputs in $runs/artifacts/" >&2
  for name in "${failed[@]}"; do grep -m3 -E 'ERROR|SUMMARY|runtime error|uncaught' \
    "$runs/logs/$name.log" >&2 || true; done
  exit 1
fi
