#!/usr/bin/env bash
# Side by side: `headscan compare` and meshlabserver's "Hausdorff Distance"
# filter on the same pairs with the same sampling, and the time each took.
#
#   bench/compare/vs_meshlab.sh [BUILD_DIR] [WORK_DIR]
#
# BUILD_DIR holds app/headscan and bench/compare/compare_make_pairs (default
# build). WORK_DIR receives the derived meshes (default: a fresh temp dir);
# none of them is committed. Real data comes from HEADSCAN_DATA_DIR (default
# ../shared/data beside the checkout). Runs itself under xvfb-run when there
# is no display (meshlabserver needs one). Env: REPEAT (runs of each tool per
# pair, alternating MeshLab and ours back to back; the medians are kept;
# default 3), BIG_SAMPLES (the 1M face-sampling run's count, default 1000000),
# BIG_VOXEL (voxel of the fine bust for the 1M vertex-sampling run, metres,
# default 0.00075: about a million vertices; "" skips that pair).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
if [[ -z "${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
build="$(cd "${1:-$root/build}" && pwd)"
work="${2:-$(mktemp -d /tmp/headscan-vs-meshlab.XXXXXX)}"
mkdir -p "$work"
data="${HEADSCAN_DATA_DIR:-$root/../shared/data}"
headscan="$build/app/headscan"
pairs="$build/bench/compare/compare_make_pairs"
for tool in "$headscan" "$pairs"; do
  [[ -x "$tool" ]] || { echo "vs_meshlab: $tool is not built (ninja -C $build headscan compare_make_pairs)" >&2; exit 1; }
done
command -v meshlabserver >/dev/null || { echo "vs_meshlab: meshlabserver not found (apt install meshlab)" >&2; exit 1; }
nefertiti="$data/heads/nefertiti-nefertitihack-lowres.obj"
[[ -f "$nefertiti" ]] || { echo "vs_meshlab: $nefertiti is missing (HEADSCAN_DATA_DIR?)" >&2; exit 1; }

echo "# derived meshes in $work" >&2
cd "$work"
"$pairs" convert "$nefertiti" nefertiti.ply                        # MeshLab reads PLY (it asserts on some OBJ)
"$pairs" noisy nefertiti.ply nefertiti_noisy.ply 0.5 1              # sigma 0.5 mm along the normals
"$pairs" decimate nefertiti.ply nefertiti_decimated.ply 8           # vertex clustering, 8 mm cells
"$pairs" sphere sphere_r100.ply 100 6                               # radius 100 mm, 40,962 vertices
"$pairs" sphere sphere_r102.ply 102 6
list=(
  "nefertiti noisy vs nefertiti|nefertiti_noisy.ply|nefertiti.ply"
  "nefertiti decimated vs nefertiti|nefertiti_decimated.ply|nefertiti.ply"
  "nefertiti vs decimated|nefertiti.ply|nefertiti_decimated.ply"
  "sphere r100 vs r102|sphere_r100.ply|sphere_r102.ply"
  "sphere r102 vs r100|sphere_r102.ply|sphere_r100.ply"
)
big_voxel="${BIG_VOXEL-0.00075}"
if "$headscan" make-head -q --mm --out bust.ply >/dev/null 2>&1; then
  "$pairs" smooth bust.ply bust_smoothed.ply 10
  list+=("bust smoothed vs bust|bust_smoothed.ply|bust.ply" "bust vs smoothed|bust.ply|bust_smoothed.ply")
  if [[ -n "$big_voxel" ]]; then
    # About a million vertices: the 1M-sample run with vertex sampling.
    [[ -f bust_fine.ply ]] || "$headscan" make-head -q --mm --voxel "$big_voxel" --out bust_fine.ply >/dev/null
    [[ -f bust_fine_smoothed.ply ]] || "$pairs" smooth bust_fine.ply bust_fine_smoothed.ply 10
    list+=("fine bust smoothed vs fine bust|bust_fine_smoothed.ply|bust_fine.ply")
  fi
else
  echo "# headscan make-head is not available in this build: the procedural bust pairs are skipped" >&2
fi

# The MeshLab filter script: SampledMesh = layer 0 (A), TargetMesh = layer 1 (B).
mlx() {  # vert|face COUNT FILE
  local vert=false face=false
  [[ "$1" == vert ]] && vert=true
  [[ "$1" == face ]] && face=true
  cat >"$3" <<MLX
<!DOCTYPE FilterScript>
<FilterScript>
 <filter name="Hausdorff Distance">
  <Param type="RichMesh" value="0" name="SampledMesh"/>
  <Param type="RichMesh" value="1" name="TargetMesh"/>
  <Param type="RichBool" value="false" name="SaveSample"/>
  <Param type="RichBool" value="$vert" name="SampleVert"/>
  <Param type="RichBool" value="false" name="SampleEdge"/>
  <Param type="RichBool" value="false" name="SampleFauxEdge"/>
  <Param type="RichBool" value="$face" name="SampleFace"/>
  <Param type="RichInt" value="$2" name="SampleNum"/>
  <Param type="RichAbsPerc" value="1e+09" min="0" max="1e+09" name="MaxDist"/>
 </filter>
</FilterScript>
MLX
}

repeat="${REPEAT:-3}"
big="${BIG_SAMPLES:-1000000}"
results="$work/results.tsv"
: >"$results"

run_pair() {  # LABEL A B SAMPLING COUNT
  local label="$1" a="$2" b="$3" sampling="$4" count="$5"
  local ml="meshlab_${sampling}_${count}.mlx" hs_sampling=vertex
  [[ "$sampling" == face ]] && hs_sampling=face
  mlx "$sampling" "$count" "$ml"
  # Both tools back to back, REPEAT times, so that both see the same load;
  # wall clock and CPU (user + system, all threads) of each whole command.
  python3 - "$label" "$sampling" "$repeat" "$results" \
      meshlabserver -i "$a" "$b" -s "$ml" -- \
      "$headscan" compare "$a" "$b" --one-way --sampling "$hs_sampling" --samples "$count" \
      --units mm --json -q <<'PY'
import json, os, re, statistics, subprocess, sys, time
label, sampling, reps, results = sys.argv[1:5]
rest = sys.argv[5:]
cut = rest.index("--")
ml_cmd, hs_cmd = rest[:cut], rest[cut + 1:]
def run(cmd, merge):
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT if merge else subprocess.PIPE)
    return p.stdout.decode(errors="replace"), time.monotonic() - t0, p.returncode
ml_wall, hs_wall, ml_cpu, hs_cpu = [], [], [], []
for _ in range(int(reps)):
    for cmd, walls, cpus in ((ml_cmd, ml_wall, ml_cpu), (hs_cmd, hs_wall, hs_cpu)):
        before = os.times()
        out, wall, rc = run(cmd, cmd is ml_cmd)
        after = os.times()
        if rc != 0:
            sys.exit(f"{cmd[0]} failed ({rc}):\n{out[-2000:]}")
        walls.append(wall)
        cpus.append((after.children_user - before.children_user) + (after.children_system - before.children_system))
        if cmd is ml_cmd:
            ml = out
        else:
            hs = out
m = re.search(r"Sampled (\d+) pts.*?min : ([-\d.e+]+)\s+max ([-\d.e+]+)\s+mean : ([-\d.e+]+)\s+RMS : ([-\d.e+]+)", ml, re.S)
if not m:
    sys.exit("meshlabserver printed no Hausdorff figures:\n" + ml[-2000:])
n_ml, mn, mx, mean, rms = int(m.group(1)), *map(float, m.groups()[1:])
d = re.search(r"Values w.r.t. BBox Diag \(([\d.e+]+)\)", ml)
j = json.loads(hs)
a = j["a_to_b"]
# Once more, untimed, with the farthest point searched exactly: how far
# both tools' sampled maxima fall short of it.
out, _, rc = run(hs_cmd + ["--exact-max"], False)
if rc != 0:
    sys.exit(f"{hs_cmd[0]} --exact-max failed ({rc}):\n{out[-2000:]}")
exact = json.loads(out)["exact_max"]["a_to_b"]
med = statistics.median
with open(results, "a") as f:
    print("\t".join(map(str, [label, sampling, n_ml, mean, rms, mx, a["samples"], a["mean"], a["rms"], a["max"],
                              float(d.group(1)) if d else 0.0, j["bbox_diagonal"],
                              med(ml_wall), med(hs_wall), med(ml_cpu), med(hs_cpu), exact])), file=f)
PY
}

for entry in "${list[@]}"; do
  IFS='|' read -r label a b <<<"$entry"
  n=$(python3 -c "import sys; print(open(sys.argv[1],'rb').read(400).split(b'element vertex ')[1].split(b'\n')[0].decode())" "$a")
  echo "# $label: vertex sampling, $n samples" >&2
  run_pair "$label" "$a" "$b" vert "$n"
done
echo "# face sampling, $big samples" >&2
run_pair "nefertiti noisy vs nefertiti" nefertiti_noisy.ply nefertiti.ply face "$big"

python3 - "$results" "$repeat" <<'PY'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
def rel(a, b):
    a, b = float(a), float(b)
    return 0.0 if a == b else 100.0 * abs(a - b) / max(abs(a), abs(b))
print("| pair | sampling | samples (MeshLab / ours) | mean MeshLab / ours (mm) | RMS MeshLab / ours (mm) | max MeshLab / ours (mm) | largest difference | farthest point, exact (mm) | diagonal MeshLab / ours (mm) | wall MeshLab / ours (s) | speed-up (wall) | CPU MeshLab / ours (s) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
worst = 0.0
for r in rows:
    label, sampling, n_ml, mean_ml, rms_ml, max_ml, n_hs, mean_hs, rms_hs, max_hs, diag_ml, diag_hs, t_ml, t_hs, c_ml, c_hs, exact = r
    diff = max(rel(mean_ml, mean_hs), rel(rms_ml, rms_hs), rel(max_ml, max_hs))
    if sampling == "vert":
        worst = max(worst, diff)
    f = lambda x: f"{float(x):.6f}"
    print(f"| {label} | {sampling} | {n_ml} / {n_hs} | {f(mean_ml)} / {f(mean_hs)} | {f(rms_ml)} / {f(rms_hs)} | "
          f"{f(max_ml)} / {f(max_hs)} | {diff:.4f}% | {f(exact)} | {float(diag_ml):.3f} / {float(diag_hs):.3f} | "
          f"{float(t_ml):.2f} / {float(t_hs):.2f} | {float(t_ml) / float(t_hs):.1f}x | {float(c_ml):.2f} / {float(c_hs):.2f} |")
print(f"\nlargest difference with vertex sampling: {worst:.4f}% (target: under 1%)")
print(f"times: medians of {sys.argv[2]} runs of each whole command (start, reading both meshes, sampling, distances),")
print("MeshLab and ours back to back; CPU = user + system of all threads; the exact farthest point")
print("(headscan compare --exact-max, to 0.01 mm) is searched in a separate, untimed run")
PY
