#!/usr/bin/env bash
# Issue 4's side-by-side benchmark: builds bench/gl_harness (gl_bench against Mesa's OSMesa and
# against libshadegl, the C++ API harness, the image comparer), runs every scene alternately
# (llvmpipe, shade GL, shade C++, llvmpipe, ... so noise hits all alike), compares the frames and
# prints a markdown table of ms/frame, fps, the speed-up over llvmpipe and the image difference.
# llvmpipe: LP_NUM_THREADS=2, glibc malloc trimming off (its best case); shade: 2 threads.
set -euo pipefail

usage() {
  cat <<'EOF'
usage: bench/compare.sh [options]
  --quick            small frames (256x256, HD scene 480x270), 1 warm-up, 3 frames, 1 repetition,
                     1 round (CI)
  --size WxH         frame size of the bunny and sphere scenes (default 1024x1024)
  --hd-size WxH      frame size of the "bunny HD" scene (default 1920x1080)
  --frames N         timed frames per repetition (default 10; each run reports the median of 3)
  --warmup N         untimed frames first (default 3)
  --rounds R         alternating runs per implementation and scene (default 3; the table shows
                     the median over rounds)
  --scenes LIST      comma-separated subset of: bunny1-flat,bunny1-gouraud,bunny1-phong,
                     bunny8-flat,bunny8-gouraud,bunny8-phong,bunnyhd8-phong,sphere8-gouraud,
                     sphere8-phong, and textured (issue 11: 512x512 mipmapped, trilinear,
                     REPEAT, MODULATE) bunny8-gouraud-tex,bunny8-phong-tex,sphere8-gouraud-tex,
                     sphere8-phong-tex, blended (issue 12: alpha 0.5, SRC_ALPHA /
                     ONE_MINUS_SRC_ALPHA) bunny8-gouraud-blend,bunny8-phong-blend, and with LINEAR
                     fog bunny8-gouraud-fog,bunny8-phong-fog (default all)
  --max-off F        largest share of pixels off by more than 2/255 that passes (default 0.001)
  --build-dir DIR    where to build (default build/compare)
  --out DIR          where frames, diffs, the log and table.md go (default <build-dir>/results)
  --no-build         use the programs already in the build directory
  --check-targets    exit 1 when a target is not met (issue 15's, with those of 4, 11, 12; default: report)
  --baseline DIR     also run another build's shade programs (DIR/bin/shade_gl_bench_shade and
                     shade_cpp_bench, e.g. a build of an older commit) alternately with these,
                     and report this build's time against it (before/after comparisons)
Environment: SHADE_ISA=baseline|avx2|avx512 chooses shade's kernels on both sides.
EOF
}

root=$(cd "$(dirname "$0")/.." && pwd)
size=1024x1024 hd_size=1920x1080 frames=10 warmup=3 rounds=3 reps=3
scenes="bunny1-flat,bunny1-gouraud,bunny1-phong,bunny8-flat,bunny8-gouraud,bunny8-phong,bunnyhd8-phong,sphere8-gouraud,sphere8-phong,bunny8-gouraud-tex,bunny8-phong-tex,sphere8-gouraud-tex,sphere8-phong-tex,bunny8-gouraud-blend,bunny8-phong-blend,bunny8-gouraud-fog,bunny8-phong-fog"
max_off=0.001 build_dir="$root/build/compare" out="" build=1 check_targets=0 quick=0 baseline=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 size=256x256 hd_size=480x270 frames=3 warmup=1 reps=1 rounds=1; shift ;;
    --size) size=$2; shift 2 ;;
    --hd-size) hd_size=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --max-off) max_off=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    --check-targets) check_targets=1; shift ;;
    --baseline) baseline=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "compare.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
out=${out:-$build_dir/results}
mkdir -p "$out"
bin="$build_dir/bin"
log="$out/runs.log"
: >"$log"

# ---- build -----------------------------------------------------------------------------------
shade_gl=1 shade_cpp=1 shade_problem=""
if [ $build -eq 1 ]; then
  if [ ! -f "$build_dir/build.ninja" ]; then
    cmake -S "$root/bench/gl_harness" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$out/configure.log" 2>&1 ||
      { cat "$out/configure.log" >&2; echo "compare.sh: configuring $build_dir failed" >&2; exit 2; }
  fi
  cmake --build "$build_dir" --target shade_gl_bench_mesa shade_image_diff -j2 >"$out/build-mesa.log" 2>&1 ||
    { tail -30 "$out/build-mesa.log" >&2; echo "compare.sh: the Mesa side does not build (see $out/build-mesa.log)" >&2; exit 2; }
  if ! cmake --build "$build_dir" --target shade_gl_bench_shade -j2 >"$out/build-shade-gl.log" 2>&1; then
    shade_gl=0
    shade_problem+="compare.sh: the shade GL side does not build: target shadegl (src/gl) or shade_gl_bench_shade failed, see $out/build-shade-gl.log"$'\n'
  fi
  if ! cmake --build "$build_dir" --target shade_cpp_bench -j2 >"$out/build-shade-cpp.log" 2>&1; then
    shade_cpp=0
    shade_problem+="compare.sh: the shade C++ side does not build: target shade or shade_cpp_bench failed, see $out/build-shade-cpp.log"$'\n'
  fi
fi
[ -x "$bin/shade_gl_bench_mesa" ] || { echo "compare.sh: $bin/shade_gl_bench_mesa is missing" >&2; exit 2; }
[ -x "$bin/shade_gl_bench_shade" ] || { shade_gl=0; [[ $shade_problem == *"GL side"* ]] || shade_problem+="compare.sh: $bin/shade_gl_bench_shade is missing"$'\n'; }
[ -x "$bin/shade_cpp_bench" ] || { shade_cpp=0; [[ $shade_problem == *"C++ side"* ]] || shade_problem+="compare.sh: $bin/shade_cpp_bench is missing"$'\n'; }
if [ -n "$shade_problem" ]; then printf '%s' "$shade_problem" >&2; fi
baseline_extras=0  # the baseline textures, blends and fogs (its harness takes --texture, --blend, --fog)
if [ -n "$baseline" ]; then
  for p in shade_gl_bench_shade shade_cpp_bench; do
    [ -x "$baseline/bin/$p" ] || { echo "compare.sh: --baseline $baseline has no bin/$p" >&2; exit 2; }
  done
  baseline_help=$("$baseline/bin/shade_cpp_bench" --help 2>&1 || true)
  if [[ $baseline_help == *--fog* ]]; then baseline_extras=1; fi
fi

# ---- running ---------------------------------------------------------------------------------
# llvmpipe's best case: 2 raster threads, and glibc never hands freed memory back to the kernel
# (trim threshold at its maximum) and serves blocks up to 1 GiB from the heap instead of mmap, so
# buffers allocated and freed per draw are not page-faulted in again every frame.
mesa_env=(env LP_NUM_THREADS=2 "GLIBC_TUNABLES=glibc.malloc.trim_threshold=0xffffffffffffffff:glibc.malloc.mmap_threshold=0x40000000")
shade_env=(env SHADE_THREADS=2)

field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }
# part N TOKEN...: field N (1 = ms, 2 = CPU ms) of each "ms:cpu" token of run(), failures left out.
part() { local n=$1 t; shift; for t in "$@"; do t=$(cut -d: -f"$n" <<<"$t"); [ "$t" = "-" ] || echo "$t"; done; }
median() { tr ' ' '\n' <<<"$*" | awk 'NF' | sort -g | awk '{v[NR]=$1} END {if (NR==0) print "-"; else if (NR%2) print v[(NR+1)/2]; else printf "%.3f\n", (v[NR/2]+v[NR/2+1])/2}'; }
fps() { if [ "$1" = "-" ]; then echo "-"; else awk -v ms="$1" 'BEGIN {printf "%.1f", 1000/ms}'; fi; }
ratio() { { [ "$1" = "-" ] || [ "$2" = "-" ]; } && echo "-" || awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a/b}'; }

# run LABEL PNG COMMAND...: runs one benchmark, logs it, prints "ms:cpu_ms" ("-:-" on failure).
run() {
  local label=$1 png=$2; shift 2
  local output
  if output=$("$@" --out "$png" 2>&1); then
    echo "[$label] $output" >>"$log"
    local result threads
    result=$(grep '^result ' <<<"$output")
    threads=$(field threads "$result")
    [ "$threads" = 2 ] || [[ $label == *"1 thread"* ]] || echo "compare.sh: $label ran with threads=$threads, not 2" >&2
    echo "$(field ms "$result"):$(field cpu_ms "$result")"
  else
    echo "[$label] FAILED: $output" >>"$log"
    echo "compare.sh: $label failed: $(tail -1 <<<"$output")" >&2
    echo "-:-"
  fi
}

declare -A scene_args=(
  [bunny1-flat]="--scene bunny --lights 1 --shading flat"
  [bunny1-gouraud]="--scene bunny --lights 1 --shading gouraud"
  [bunny1-phong]="--scene bunny --lights 1 --shading phong"
  [bunny8-flat]="--scene bunny --lights 8 --shading flat"
  [bunny8-gouraud]="--scene bunny --lights 8 --shading gouraud"
  [bunny8-phong]="--scene bunny --lights 8 --shading phong"
  [bunnyhd8-phong]="--scene bunny --lights 8 --shading phong"
  [sphere8-gouraud]="--scene sphere --lights 8 --shading gouraud"
  [sphere8-phong]="--scene sphere --lights 8 --shading phong"
  [bunny8-gouraud-tex]="--scene bunny --lights 8 --shading gouraud --texture on"
  [bunny8-phong-tex]="--scene bunny --lights 8 --shading phong --texture on"
  [sphere8-gouraud-tex]="--scene sphere --lights 8 --shading gouraud --texture on"
  [sphere8-phong-tex]="--scene sphere --lights 8 --shading phong --texture on"
  [bunny8-gouraud-blend]="--scene bunny --lights 8 --shading gouraud --blend on"
  [bunny8-phong-blend]="--scene bunny --lights 8 --shading phong --blend on"
  [bunny8-gouraud-fog]="--scene bunny --lights 8 --shading gouraud --fog on"
  [bunny8-phong-fog]="--scene bunny --lights 8 --shading phong --fog on"
)
declare -A mesa_ms gl_ms cpp_ms mesa_cpu gl_cpu cpp_cpu gl_off gl_max cpp_off cpp_max image_ok scene_size base_gl_ms base_cpp_ms

start_load=$(cut -d' ' -f1-3 /proc/loadavg)
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git -C "$root" status --porcelain 2>/dev/null | head -1)" ]; then commit+=" + uncommitted changes"; fi
{
  echo "# compare.sh $(date -u +%Y-%m-%dT%H:%MZ) on $(nproc) cores, commit $commit; load average: $start_load"
  echo "# frames=$frames warmup=$warmup reps=$reps rounds=$rounds size=$size hd=$hd_size"
} | tee -a "$log"
images_pass=1
IFS=',' read -r -a scene_list <<<"$scenes"
for scene in "${scene_list[@]}"; do
  [ -n "${scene_args[$scene]:-}" ] || { echo "compare.sh: unknown scene $scene" >&2; exit 2; }
  s=$size
  if [ "$scene" = bunnyhd8-phong ]; then s=$hd_size; fi
  scene_size[$scene]=$s
  read -r -a args <<<"${scene_args[$scene]} --size $s --frames $frames --warmup $warmup --reps $reps"
  m="" g="" c="" bg="" bc=""
  rm -f "$out/$scene".*.png  # a side that fails this time must not be judged on an old frame
  for ((r = 1; r <= rounds; ++r)); do
    echo "  $scene round $r/$rounds" >&2
    m+=" $(run "$scene llvmpipe" "$out/$scene.llvmpipe.png" "${mesa_env[@]}" "$bin/shade_gl_bench_mesa" "${args[@]}")"
    if [ $shade_gl -eq 1 ]; then
      g+=" $(run "$scene shade-gl" "$out/$scene.shade-gl.png" "${shade_env[@]}" "$bin/shade_gl_bench_shade" "${args[@]}")"
    fi
    if [ $shade_cpp -eq 1 ]; then
      c+=" $(run "$scene shade-cpp" "$out/$scene.shade-cpp.png" "$bin/shade_cpp_bench" "${args[@]}" --threads 2)"
    fi
    if [ -n "$baseline" ] && { [ $baseline_extras -eq 1 ] || [[ $scene != *-tex && $scene != *-blend && $scene != *-fog ]]; }; then  # an older build may not texture, blend or fog
      bg+=" $(run "$scene baseline shade-gl" "$out/$scene.baseline-gl.png" "${shade_env[@]}" "$baseline/bin/shade_gl_bench_shade" "${args[@]}")"
      bc+=" $(run "$scene baseline shade-cpp" "$out/$scene.baseline-cpp.png" "$baseline/bin/shade_cpp_bench" "${args[@]}" --threads 2)"
    fi
  done
  base_gl_ms[$scene]=$(median $(part 1 $bg)) base_cpp_ms[$scene]=$(median $(part 1 $bc))
  mesa_ms[$scene]=$(median $(part 1 $m)) mesa_cpu[$scene]=$(median $(part 2 $m))
  gl_ms[$scene]=$(median $(part 1 $g)) gl_cpu[$scene]=$(median $(part 2 $g))
  cpp_ms[$scene]=$(median $(part 1 $c)) cpp_cpu[$scene]=$(median $(part 2 $c))
  ok=yes compared=0
  # The frames are judged against llvmpipe's, but textured ones against softpipe's (one untimed
  # frame of the same program): llvmpipe approximates the level of detail (its frame differs from
  # softpipe's on 1.5 % of the bunny's pixels, by up to 52/255, at the texture's grid lines),
  # softpipe computes GL's.
  reference=llvmpipe
  if [[ $scene == *-tex ]]; then
    reference=softpipe
    read -r -a one <<<"${scene_args[$scene]} --size $s --frames 1 --warmup 0 --reps 1"
    run "$scene softpipe (the reference frame, 1 thread)" "$out/$scene.softpipe.png" env GALLIUM_DRIVER=softpipe "$bin/shade_gl_bench_mesa" "${one[@]}" >/dev/null
    if [ -f "$out/$scene.llvmpipe.png" ] && [ -f "$out/$scene.softpipe.png" ]; then
      echo "[$scene llvmpipe vs softpipe] $("$bin/shade_image_diff" "$out/$scene.softpipe.png" "$out/$scene.llvmpipe.png" --max-off 1)" >>"$log"
    fi
  fi
  for side in gl cpp; do
    png="$out/$scene.shade-$side.png"
    off="-" max="-"
    built=$shade_gl
    if [ $side = cpp ]; then built=$shade_cpp; fi
    if [ -f "$out/$scene.$reference.png" ] && [ -f "$png" ]; then
      d=$("$bin/shade_image_diff" "$out/$scene.$reference.png" "$png" --diff "$out/$scene.diff-$side.png" --max-off "$max_off") || ok=NO
      echo "[$scene $side vs $reference] $d" >>"$log"
      off=$(awk -v f="$(field off " $d")" 'BEGIN {printf "%.3f%%", 100*f}')
      max=$(field max " $d")
      compared=1
    elif [ "$built" -eq 1 ]; then
      ok=NO  # a side that built but left no frame (it failed)
    fi
    if [ $side = gl ]; then gl_off[$scene]=$off gl_max[$scene]=$max; else cpp_off[$scene]=$off cpp_max[$scene]=$max; fi
  done
  if [ $ok = yes ] && [ $compared -eq 0 ]; then ok="-"; fi  # no shade side to compare
  image_ok[$scene]=$ok
  [ $ok != NO ] || images_pass=0
done

# Thread scaling on the bunny Phong scene (8 lights): 1 and 2 threads alternately, through GL
# (SHADE_THREADS) and through the C++ API (--threads).
read -r -a args <<<"--scene bunny --lights 8 --shading phong --size $size --frames $frames --warmup $warmup --reps $reps"
gl_one="" gl_two="" cpp_one="" cpp_two=""
for ((r = 1; r <= rounds; ++r)); do
  echo "  bunny8-phong threads 1 vs 2, round $r/$rounds" >&2
  if [ $shade_gl -eq 1 ]; then
    gl_one+=" $(run "bunny8-phong shade-gl 1 thread" "$out/threads1.shade-gl.png" env SHADE_THREADS=1 "$bin/shade_gl_bench_shade" "${args[@]}")"
    gl_two+=" $(run "bunny8-phong shade-gl 2 threads" "$out/threads2.shade-gl.png" env SHADE_THREADS=2 "$bin/shade_gl_bench_shade" "${args[@]}")"
  fi
  if [ $shade_cpp -eq 1 ]; then
    cpp_one+=" $(run "bunny8-phong shade-cpp 1 thread" "$out/threads1.shade-cpp.png" "$bin/shade_cpp_bench" "${args[@]}" --threads 1)"
    cpp_two+=" $(run "bunny8-phong shade-cpp 2 threads" "$out/threads2.shade-cpp.png" "$bin/shade_cpp_bench" "${args[@]}" --threads 2)"
  fi
done
gl_one_ms=$(median $(part 1 $gl_one)) gl_two_ms=$(median $(part 1 $gl_two))
cpp_one_ms=$(median $(part 1 $cpp_one)) cpp_two_ms=$(median $(part 1 $cpp_two))
scaling_gl=$(ratio "$gl_one_ms" "$gl_two_ms") scaling_cpp=$(ratio "$cpp_one_ms" "$cpp_two_ms")

# ---- the table -------------------------------------------------------------------------------
table="$out/table.md"
{
  echo "| scene | size | llvmpipe ms | llvmpipe fps | shade GL ms | shade GL fps | GL speed-up | shade C++ ms | shade C++ fps | C++ speed-up | GL image: off > 2/255, max | C++ image: off > 2/255, max | images |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for scene in "${scene_list[@]}"; do
    mm=${mesa_ms[$scene]} gm=${gl_ms[$scene]} cm=${cpp_ms[$scene]}
    echo "| $scene | ${scene_size[$scene]} | $mm | $(fps "$mm") | $gm | $(fps "$gm") | $(ratio "$mm" "$gm") | $cm | $(fps "$cm") | $(ratio "$mm" "$cm") | ${gl_off[$scene]}, ${gl_max[$scene]} | ${cpp_off[$scene]}, ${cpp_max[$scene]} | ${image_ok[$scene]} |"
  done
  echo
  echo "Speed-up = llvmpipe ms / shade ms (the fps ratio). Images: shade's frame against llvmpipe's (textured scenes: softpipe's, whose level of detail is GL's where llvmpipe's is approximate), share of pixels with a channel off by more than 2/255 (pass: at most $(awk -v f="$max_off" 'BEGIN {printf "%.2f%%", 100*f}')) and the largest difference in 1/255."
  echo "CPU time per frame (user + system, all threads; less sensitive to other load on the machine than wall time):"
  echo
  echo "| scene | llvmpipe CPU ms | shade GL CPU ms | shade C++ CPU ms | llvmpipe / shade GL |"
  echo "|---|---|---|---|---|"
  for scene in "${scene_list[@]}"; do
    echo "| $scene | ${mesa_cpu[$scene]} | ${gl_cpu[$scene]} | ${cpp_cpu[$scene]} | $(ratio "${mesa_cpu[$scene]}" "${gl_cpu[$scene]}") |"
  done
  if [ -n "$baseline" ]; then
    echo
    echo "Against the baseline ($baseline, run alternately with this build): time of this build / the baseline's (below 1: faster)."
    echo
    echo "| scene | baseline GL ms | shade GL ms | GL ratio | baseline C++ ms | shade C++ ms | C++ ratio |"
    echo "|---|---|---|---|---|---|---|"
    for scene in "${scene_list[@]}"; do
      echo "| $scene | ${base_gl_ms[$scene]} | ${gl_ms[$scene]} | $(ratio "${gl_ms[$scene]}" "${base_gl_ms[$scene]}") | ${base_cpp_ms[$scene]} | ${cpp_ms[$scene]} | $(ratio "${cpp_ms[$scene]}" "${base_cpp_ms[$scene]}") |"
    done
  fi
  echo
  echo "Thread scaling (bunny, 8 lights, Phong): GL 1 thread $gl_one_ms ms, 2 threads $gl_two_ms ms, speed-up $scaling_gl; C++ API 1 thread $cpp_one_ms ms, 2 threads $cpp_two_ms ms, speed-up $scaling_cpp."
  echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //'); kernels: ${SHADE_ISA:-chosen by CPU detection}."
  echo "Run: $(date -u +%Y-%m-%dT%H:%MZ), commit $commit, $frames frames x $reps repetitions (median) x $rounds rounds (median); load average (1, 5, 15 min) $start_load at the start, $(cut -d' ' -f1-3 /proc/loadavg) at the end."
} >"$table"
echo
cat "$table"

# ---- the targets (issues 4, 11, 12 and 15; judged at 1024x1024 on the GL numbers) -------------
targets_met=1
target() {  # target DESCRIPTION VALUE OP LIMIT
  local verdict
  if [ "$2" = "-" ]; then verdict="not measured"; targets_met=0
  elif awk -v v="$2" -v l="$4" -v op="$3" 'BEGIN {exit !(op == ">=" ? v >= l : v <= l)}'; then verdict="met"
  else verdict="NOT met"; targets_met=0; fi
  echo "- $1: $2 (target $3 $4): $verdict"
}
echo
if [ "$size" = 1024x1024 ] && [ "$hd_size" = 1920x1080 ] && [ $quick -eq 0 ]; then
  echo "Targets (shade through GL, this run; issue 15's speed-ups include the >= 3x of issues 4, 11 and 12):"
  for scene in "${scene_list[@]}"; do
    limit=5
    case $scene in *phong*) limit=8 ;; esac
    target "$scene speed-up over llvmpipe (issue 15)" "$(ratio "${mesa_ms[$scene]}" "${gl_ms[$scene]}")" ">=" "$limit"
  done
  target "2 threads over 1 thread, bunny8-phong, GL (issue 15)" "$scaling_gl" ">=" 1.9
  target "2 threads over 1 thread, bunny8-phong, C++ API (issue 15)" "$scaling_cpp" ">=" 1.9
  # The frame rates are stated for a Zen 5 with AVX-512 (issues 4, 11 and 15; issue 15's are the
  # higher where both name a scene), judged with the AVX-512 kernels only.
  if grep -qw avx512f /proc/cpuinfo && [ "${SHADE_ISA:-avx512}" = avx512 ]; then
    for pair in "bunny8-phong 200" "bunny8-gouraud 300" "bunny8-flat 300" "sphere8-gouraud 60" "sphere8-phong 40" \
                "bunny8-gouraud-tex 100" "bunny8-phong-tex 70"; do
      read -r scene limit <<<"$pair"
      if [ -n "${gl_ms[$scene]:-}" ]; then target "$scene fps (AVX-512)" "$(fps "${gl_ms[$scene]}")" ">=" "$limit"; fi
    done
  else
    echo "- the frame rates of issues 4, 11 and 15: not judged (stated for a Zen 5 with the AVX-512 kernels)"
  fi
  if [ $images_pass -eq 1 ]; then echo "- images match llvmpipe's: met"; else echo "- images match llvmpipe's: NOT met"; targets_met=0; fi
else
  echo "Targets: not judged (they are stated for 1024x1024 and 1920x1080, full runs)."
fi
echo "Frames, diff images, the raw result lines: $out"

[ -z "$shade_problem" ] || { printf '%s' "$shade_problem" >&2; exit 1; }
[ $images_pass -eq 1 ] || { echo "compare.sh: an image differs from llvmpipe's beyond the tolerance" >&2; exit 1; }
[ $check_targets -eq 0 ] || [ $targets_met -eq 1 ] || exit 1
exit 0
