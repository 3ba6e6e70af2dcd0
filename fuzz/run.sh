#!/usr/bin/env bash
# Runs each fuzz target of the fuzz preset for SECONDS (default 60) from a copy of its seed
# corpus plus its regression inputs, JOBS targets at a time (default 2), and fails if any finds
# a crash, a leak, a time-out, an out-of-memory or a broken invariant in shade; the input is
# left in build/fuzz/findings/<target>/ with the log. Usage: fuzz/run.sh [SECONDS] [TARGET...]
# (after `cmake --preset fuzz && cmake --build --preset fuzz`).
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene import gl pipeline)
jobs=${JOBS:-2}
bin=build/fuzz/bin
out=build/fuzz/findings
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

# libc's frames when its debugging information is installed name its sources, not libc.so
# (e.g. "in __vfprintf_internal stdio-common/./stdio-common/vfprintf-internal.c:1111:3").
glibc_sources=' (stdio-common|libio|io|string|stdlib|malloc|nptl|sysdeps|wcsmbs|locale|misc|posix|csu|elf)/'

# True when the report in $1 is a crash inside libassimp itself: its first frame outside the
# sanitizer runtime and its interceptors (frames of the fuzz binary without a source line, e.g.
# an overread in strncmp called by Assimp), libc and the C++ library is Assimp's. Assimp's own
# bugs, which `shade render` contains in its worker process ("crashed ... while importing");
# fuzz/assimp-crashes/ keeps those that crash a release build too, and the test
# robustness.assimp_crashes holds the CLI to that.
assimp_crash() {
  grep -q -E 'ERROR: AddressSanitizer: (SEGV|heap-buffer-overflow|stack-overflow|global-buffer-overflow|heap-use-after-free|FPE|ILL|BUS)|deadly signal' "$1" || return 1
  local frame
  frame=$(grep -E '^ +#[0-9]+ ' "$1" |
    grep -v -E 'libclang_rt|asan_|__interceptor_|libc\.so|libstdc\+\+|compiler-rt|sanitizer_common|shade_fuzz_[a-z]+\+0x' |
    grep -v -E "$glibc_sources" | head -1)
  [[ "$frame" == *libassimp.so* ]]
}

# True when the report in $1 is a time-out inside libassimp (the first frame below the alarm that
# is not the sanitizer runtime, libFuzzer, libc, the C++ library, the import target's own
# operator new and delete, which hold allocations to its budget, or import.cpp's LogCollector,
# which keeps 20 of Assimp's messages and drops the rest, is Assimp's): a reader that
# loops, which `shade render` stops with its import watchdog (--import-timeout);
# fuzz/assimp-hangs/ keeps such inputs and robustness.assimp_hangs holds the CLI to that.
assimp_hang() {
  grep -q 'ERROR: libFuzzer: timeout' "$1" || return 1
  local frame
  frame=$(sed -n '/ERROR: libFuzzer: timeout/,$p' "$1" | grep -E '^ +#[0-9]+ ' |
    grep -v -E 'libclang_rt|asan_|__interceptor_|__sanitizer|sanitizer_|fuzzer::|libc\.so|libstdc\+\+|compiler-rt|include/c\+\+/|shade_fuzz_[a-z]+\+0x' |
    grep -v -E 'in ((\(anonymous namespace\)::)?budgeted_(new|delete)|operator (new|delete)).*fuzz/import_fuzz\.cpp' |
    grep -v -E 'in shade::io::\(anonymous namespace\)::LogCollector::write' |
    grep -v -E "$glibc_sources" | head -1)
  [[ "$frame" == *libassimp.so* ]]
}

run_one() {
  local t=$1 work=build/fuzz/work/$1
  rm -rf "$work" "$out/$t"
  mkdir -p "$work/corpus" "$out/$t/assimp"
  cp fuzz/corpus/"$t"/* "$work/corpus/" 2>/dev/null
  cp fuzz/regression/"$t"/* "$work/corpus/" 2>/dev/null
  local start=$SECONDS runs=0 rounds=0
  # A crash inside Assimp stops libFuzzer; the run goes on from the grown corpus until its time
  # is spent (at most 20 restarts).
  while :; do
    local left=$((seconds - (SECONDS - start)))
    [ $left -lt 5 ] || [ $rounds -ge 20 ] && break
    rounds=$((rounds + 1))
    local log="$out/$t/log.$rounds" artifacts="$out/$t/round$rounds/"
    mkdir -p "$artifacts"
    # -rss_limit_mb: the import target's own budget is 1 GiB of live allocation (import_fuzz.cpp);
    # -timeout: no single input may take 60 s (a hang; a legitimate AC3D file subdivided 6 times
    # takes 20 s under the sanitizers on a busy machine, 0.5 s in a release build).
    "$bin/shade_fuzz_$t" -max_total_time="$left" -rss_limit_mb=3072 -timeout=60 -print_final_stats=1 \
      -artifact_prefix="$artifacts" "$work/corpus" > "$log" 2>&1
    local rc=$?
    local n
    n=$(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
    runs=$((runs + ${n:-0}))
    # (slow-unit-* files are inputs that took over 10 s: noted, not failures.)
    if [ $rc -eq 0 ] && ! ls "$artifacts"{crash,leak,timeout,oom}-* > /dev/null 2>&1; then break; fi
    if [ "$t" = import ] && ls "$artifacts"timeout-* > /dev/null 2>&1 && assimp_hang "$log"; then
      mv "$artifacts"timeout-* "$out/$t/assimp/"
      echo "fuzz: $t: an input makes libassimp loop (kept in $out/$t/assimp/); going on"
      continue
    fi
    if [ "$t" = import ] && ls "$artifacts"crash-* > /dev/null 2>&1 && assimp_crash "$log"; then
      mv "$artifacts"crash-* "$out/$t/assimp/"
      echo "fuzz: $t: an input crashes inside libassimp (kept in $out/$t/assimp/); going on"
      continue
    fi
    echo "fuzz: $t FAILED (exit $rc); input and log in $artifacts and $log:"
    grep -E -m1 -A24 'ERROR|runtime error|invariant failed' "$log" | head -40
    return 1
  done
  echo "fuzz: $t ran $runs inputs in $((SECONDS - start)) s, no finding in shade"
}

status=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
exit $status
