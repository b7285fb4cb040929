#!/usr/bin/env bash
# Build time of the LibTorch translation units with and without a precompiled <torch/torch.h>
# (issue 19, structure 6): compiles each one as the build does (flags from the CMake build
# folder), then builds the precompiled header once and compiles them again with it. Prints each
# time, the totals and the ratio. Needs a configured build (scripts/build.sh).
#   bench/bench_torch_build.sh [BUILD_DIR]    (default catkin_ws/build/cassie_irl)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/catkin_ws/build/cassie_irl}"
flags="$build/CMakeFiles/cassie_irl_learn.dir/flags.make"
[[ -f "$flags" ]] || { echo "bench_torch_build: no $flags: build first (scripts/build.sh)" >&2; exit 1; }
get() { sed -n "s/^$1 = //p" "$flags"; }
eval "cxxflags=($(get CXX_DEFINES) $(get CXX_INCLUDES) $(get CXX_FLAGS))"  # as make passes them to the shell
# the include path of the headers that moved out of include/ (src/)
cxxflags+=("-I$root/src")
tus=(src/nn/networks.cpp src/rl/sac.cpp src/rl/ipmd.cpp src/analysis/value_decomposition.cpp
     src/analysis/integrated_gradients.cpp)
work="$build/bench_torch_build"  # not under /tmp: other jobs clean it
rm -rf "$work" && mkdir -p "$work"
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
compile() {  # file [extra flags...]
  local f="$1"; shift
  local t0; t0=$(now)
  c++ "${cxxflags[@]}" "$@" -c "$root/$f" -o "$work/$(basename "$f").o"
  echo "$(now) - $t0" | bc
}
echo "bench_torch_build: $(nproc --all) CPUs (running on $(nproc)), $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1); $(c++ --version | head -1)"
declare -A plain pch
total_plain=0
for f in "${tus[@]}"; do
  plain[$f]=$(compile "$f")
  total_plain=$(echo "$total_plain + ${plain[$f]}" | bc)
done
printf '%s\n' '#include <torch/torch.h>' > "$work/torch_pch.h"
t0=$(now)
c++ "${cxxflags[@]}" -x c++-header "$work/torch_pch.h" -o "$work/torch_pch.h.gch"
t_pch=$(echo "$(now) - $t0" | bc)
total_pch=$t_pch
for f in "${tus[@]}"; do
  pch[$f]=$(compile "$f" -include "$work/torch_pch.h" -Winvalid-pch)
  total_pch=$(echo "$total_pch + ${pch[$f]}" | bc)
done
printf '%-42s %9s %9s\n' "translation unit" "plain s" "pch s"
for f in "${tus[@]}"; do printf '%-42s %9.1f %9.1f\n' "$f" "${plain[$f]}" "${pch[$f]}"; done
printf '%-42s %9s %9.1f\n' "the precompiled header (once)" "" "$t_pch"
printf '%-42s %9.1f %9.1f\n' "total" "$total_plain" "$total_pch"
printf 'ratio pch / plain: %.2f (a precompiled header of %s MB)\n' "$(echo "$total_pch / $total_plain" | bc -l)" \
  "$(du -m "$work/torch_pch.h.gch" | cut -f1)"
