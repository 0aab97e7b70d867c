#!/bin/bash
# make paper: the paper's Figures 1-9 on the reference and on the machine,
# its claims in numbers, and exact-persp, into OUT (labelled panels and
# figures, EXRs, data, plots) and RESULTS (every number there comes from
# this run, with the command that produced it).
#
#   bash docs/paper/paper.sh PNSIM OUT RESULTS.md IMGDIR [--quick] [--jobs N] [--only PARTS]
#
# IMGDIR receives the small copies of the figures RESULTS.md shows (make
# paper: docs/img/paper).  --quick: tiny images and few tessellations;
# --only: a comma list of the parts fig12 fig3 fig4 fig5 fig6 fig79 err
# where highlight table1 adds persp (default all), each with the renders
# it needs, and RESULTS.md with those sections only.  The test that keeps
# this script working (tests/cli/t_paper.sh) runs --quick --only fig12,fig3.
set -u -o pipefail
here=$(cd "$(dirname "$0")" && pwd)
PN=$(realpath "$1"); OUT=$2; RES=$3; IMG=$4; shift 4
QUICK=0; J=$(nproc 2>/dev/null || echo 2); ONLY=""
PARTS=",fig12,fig3,fig4,fig5,fig6,fig79,err,where,highlight,table1,adds,persp,"
while [ $# -gt 0 ]; do
    case $1 in
        --quick) QUICK=1 ;;
        --jobs) J=$2; shift ;;
        --only) ONLY=$2; shift
                for x in ${ONLY//,/ }; do
                    [[ $PARTS == *",$x,"* ]] || { echo "paper.sh: --only: unknown part '$x' (${PARTS:1:-1})" >&2; exit 2; }
                done ;;
        *) echo "paper.sh: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
want() { local x; for x in "$@"; do [ -z "$ONLY" ] || [[ ",$ONLY," == *",$x,"* ]] && return 0; done; return 1; }
command -v gnuplot >/dev/null || { echo "paper.sh: gnuplot is missing (make deps)" >&2; exit 2; }

if [ $QUICK = 1 ]; then
    S=64; TT=16; TEA_G="2 3"; BLOB_N="6 8"; FIG_BLOB="8 6"; SHRINK=1
else
    S=512; TT=64; TEA_G="2 3 4 5 6 7 8"; BLOB_N="6 7 8 9 10 11 12 13 14 15 16"; FIG_BLOB="8 7 6"; SHRINK=2
fi
SZ="--size ${S}x${S} --threads 1"
POLY=poly:9          # the machine's closest mode where there are no patches: the bicubic evaluator's degree
sqpoly() { [ "$1" = true ] && echo poly:4 || echo $POLY; }  # 8192 triangles: poly:9's exact setup takes minutes
mkdir -p "$OUT"/{exr,panels,data,plots,log,scratch,curve} "$IMG" "$(dirname "$RES")" || exit 2
rm -f "$OUT"/log/*
t_start=$(date +%s)

# ---- the job runner: jobs of a phase run J at a time, with progress ------
JD=(); JC=(); JO=(); NDONE=0; NTOTAL=0
declare -A CMD=()   # every job's command by its description, for RESULTS.md
job() { JD+=("$1"); JO+=("$2"); JC+=("$3"); CMD["$1"]="pnsim $3"; }   # description, stdout file, pnsim's arguments
run_phase() {
    local name=$1 n=${#JC[@]} i=0 running=0 p k rc
    declare -A idx=() t0=()
    NTOTAL=$((NTOTAL + n))
    while [ $i -lt $n ] || [ $running -gt 0 ]; do
        while [ $running -lt "$J" ] && [ $i -lt $n ]; do
            ( cd "$OUT/.." && eval "\"$PN\" ${JC[$i]}" ) >"${JO[$i]}" 2>"$OUT/log/$name.$i.err" &
            idx[$!]=$i; t0[$i]=$EPOCHREALTIME; running=$((running + 1)); i=$((i + 1))
        done
        wait -n -p p; rc=$?
        k=${idx[$p]}; unset "idx[$p]"; running=$((running - 1)); NDONE=$((NDONE + 1))
        printf 'paper: [%3d] %-9s %6.1f s  %s\n' "$NDONE" "$name" "$(awk -v a="${t0[$k]}" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')" "${JD[$k]}"
        if [ $rc -ne 0 ]; then
            echo "paper: failed (exit $rc): pnsim ${JC[$k]}" >&2
            cat "$OUT/log/$name.$k.err" >&2
            wait; exit 1
        fi
    done
    JD=(); JC=(); JO=()
}
o=$(basename "$OUT")         # paths in commands are relative to OUT's parent
N=/dev/null
val() { awk -v k="$2" '$1 == k { print $2; exit }' "$1"; }        # a statistic from a pnsim output
cval() { awk -v k="compare.$2" '$1 == k { print $2; exit }' "$1"; } # one from render --ref
r3() { awk -v x="$1" 'BEGIN { if (x == "") print "?"; else if (x + 0 >= 100) printf "%.0f", x; else if (x + 0 >= 1) printf "%.3g", x; else printf "%.2g", x }'; }

# ---- phase 1: renders ----------------------------------------------------
ref() {  # name, options: the reference, PNG into panels/, EXR into exr/
    local n=$1; shift
    job "ref $n" $N "ref $* $SZ -o $o/panels/ref_$n.png --exr $o/exr/ref_$n.exr"
}
mach() { # name, options: the machine against the reference in its mode
    local n=$1; shift
    job "machine $n" "$OUT/data/mach_$n.txt" "render $* $SZ -o $o/panels/mach_$n.png --exr $o/exr/mach_$n.exr --ref"
}
# Each render is made when a part that uses it is wanted.
want fig12 && job "curve (Figures 1-2)" "$OUT/data/curve.txt" "paper curve --outdir $o/curve"
want table1 && job "table1" "$OUT/data/table1.txt" "table1"
want err where persp && ref teapot_true --scene teapot --normals true --true-tess $TT --aov curvature
want fig4 persp && ref spout_true --scene teapot --view spout --normals true --true-tess $TT --aov curvature
want fig79 err where highlight && ref blob_true --scene blob --normals true --true-tess $TT --aov curvature
if want fig3 where persp; then
    for m in flat linear exact; do ref teapot_t3_$m --scene teapot --tess 3 --normals $m --aov curvature; done
fi
if want fig79 where highlight; then
    for n in $FIG_BLOB; do
        for m in linear exact; do ref blob_t${n}_$m --scene blob --tess $n --normals $m --aov curvature; done
    done
fi
want fig3 persp && for m in flat linear exact; do mach teapot_$m --scene teapot --tess 3 --normals $m; done
if want fig4 persp; then
    for m in linear exact; do ref spout_$m --scene teapot --view spout --tess 3 --normals $m; done
    for m in linear exact exact-persp; do mach spout_$m --scene teapot --view spout --tess 3 --normals $m; done
fi
if want persp; then
    mach teapot_exact-persp --scene teapot --tess 3 --normals exact-persp
    ref spout_persp --scene teapot --view spout --tess 3 --normals exact --persp-uv
    ref teapot_persp --scene teapot --tess 3 --normals exact --persp-uv
fi
if want fig5; then
    for v in true displace bump both; do
        ref square_$v --scene square --variant $v --normals exact
        mach square_$v --scene square --variant $v --normals "$(sqpoly $v)"
    done
fi
if want fig6; then
    job "ref blob in its box" $N "ref --scene blob --tess 8 --normals exact --box 2 $SZ -o $o/panels/ref_blob_box.png"
    job "cube map" $N "paper cubemap --scene blob --face-size $((S / 2)) --labels '+X side,-X side,+Y far,-Y facing,+Z ceiling,-Z floor' -o $o/panels/cubemap.png"
fi
if want fig6 fig79 highlight; then
    for n in $FIG_BLOB; do
        for m in linear $POLY; do mach blob_t${n}_${m%%:*} --scene blob --tess $n --normals $m; done
    done
fi
if want adds; then
    for d in 1 3 9; do   # the evaluator for degree d at the default width: its guard bits
        m=$([ $d = 1 ] && echo linear || { [ $d = 3 ] && echo poly:3 || echo exact; })
        job "evaluator degree $d" $N "render --scene teapot --tess 3 --size 64x64 --normals $m --set normal.max_degree=$d -o $o/scratch/adds$d.png --stats $o/data/adds${d}_w96.txt"
    done
fi
run_phase render

# ---- phase 2: comparisons and analyses -----------------------------------
cmpj() {  # out name, A, B, extra: pnsim compare
    job "compare $1" "$OUT/data/cmp_$1.txt" "compare $o/exr/$2.exr $o/exr/$3.exr ${4:-}"
}
if want err; then
    job "error table, teapot" "$OUT/data/err_teapot.txt" "paper errtable --scene teapot --truth $o/exr/ref_teapot_true.exr --tess $(echo $TEA_G | tr ' ' ,) $SZ"
    job "error table, blob" "$OUT/data/err_blob.txt" "paper errtable --scene blob --truth $o/exr/ref_blob_true.exr --tess $(echo $BLOB_N | tr ' ' ,) $SZ"
fi
if want fig3; then
    cmpj f3_ref ref_teapot_t3_linear ref_teapot_t3_exact "--diff $o/panels/f3_ref_diff.png --diff-scale 10"
    cmpj f3_mach mach_teapot_linear mach_teapot_exact "--diff $o/panels/f3_mach_diff.png --diff-scale 10"
fi
if want persp; then
    for w in teapot spout; do
        for x in mach_${w}_exact mach_${w}_exact-persp ref_${w}_persp; do cmpj "persp_$x" "$x" "ref_${w}_true"; done
    done
    cmpj persp_ref_teapot_exact ref_teapot_t3_exact ref_teapot_true
fi
want fig4 persp && cmpj persp_ref_spout_exact ref_spout_exact ref_spout_true
if want fig79; then
    for n in $FIG_BLOB; do
        cmpj "blob_t${n}_mach_poly_true" "mach_blob_t${n}_poly" ref_blob_true
        cmpj "blob_t${n}_diff" "ref_blob_t${n}_linear" "ref_blob_t${n}_exact" "--diff $o/panels/blob_t${n}_diff.png --diff-scale 20"
    done
fi
near() { job "nearcurve $1" "$OUT/data/near_$1.txt" "paper nearcurve $o/exr/$2.exr $o/exr/$3.exr --k 1,2,4,8 --map $o/panels/near_$1.png --diff-scale 20"; }
n6=$(echo $FIG_BLOB | awk '{ print $NF }')
if want where; then
    near teapot_true ref_teapot_t3_linear ref_teapot_true
    near teapot_param ref_teapot_t3_linear ref_teapot_t3_exact
    near blob_true ref_blob_t${n6}_linear ref_blob_true
    near blob_param ref_blob_t${n6}_linear ref_blob_t${n6}_exact
fi
if want highlight; then
    hl=""
    for n in $FIG_BLOB; do
        for x in ref_blob_t${n}_linear ref_blob_t${n}_exact mach_blob_t${n}_linear mach_blob_t${n}_poly; do hl="$hl $o/exr/$x.exr"; done
    done
    job "highlights" "$OUT/data/highlight.txt" "paper highlight --scene blob --reflect $o/exr/ref_blob_true.exr$hl"
fi
if want adds; then
    for d in 1 3 9; do  # the width that holds the drift below one stored LSB
        gn=$(val "$OUT/data/adds${d}_w96.txt" normal.guard_needed); bits=$((96 - $(val "$OUT/data/adds${d}_w96.txt" normal.guard_bits)))
        m=$([ $d = 1 ] && echo linear || { [ $d = 3 ] && echo poly:3 || echo exact; })
        job "evaluator degree $d, width $((bits + gn))" $N "render --scene teapot --tess 3 --size 64x64 --normals $m --set normal.max_degree=$d --set normal.width=$((bits + gn)) -o $o/scratch/adds$d.png --stats $o/data/adds$d.txt"
    done
fi
run_phase analyse

# ---- phase 3: figures and plots ------------------------------------------
P=$o/panels
fig() { # name, title, cols, then label/image pairs: the figure in OUT and its small copy in IMGDIR
    local n=$1 t=$2 c=$3; shift 3
    local a=()
    while [ $# -gt 0 ]; do a+=(--label "$1" "$2"); shift 2; done
    job "figure $n" $N "paper panels -o $o/$n.png --small $(realpath --relative-to="$OUT/.." "$IMG")/$n.png --shrink $SHRINK --title $(printf %q "$t") --cols $c $(printf '%q ' "${a[@]}")"
}
want fig3 && fig fig3 "Figure 3. Teapot, 504 triangles: reference (top), machine (bottom)" 4 \
    "flat (facets)" $P/ref_teapot_t3_flat.png "linear" $P/ref_teapot_t3_linear.png \
    "parametric" $P/ref_teapot_t3_exact.png "normal difference" $P/f3_ref_diff.png \
    "machine flat" $P/mach_teapot_flat.png "machine linear" $P/mach_teapot_linear.png \
    "machine exact" $P/mach_teapot_exact.png "machine difference" $P/f3_mach_diff.png
want fig4 && fig fig4 "Figure 4. Spout close-up, 504 triangles: reference (top), machine (bottom)" 3 \
    "linear" $P/ref_spout_linear.png "parametric" $P/ref_spout_exact.png "true surface (ray cast)" $P/ref_spout_true.png \
    "machine linear" $P/mach_spout_linear.png "machine exact" $P/mach_spout_exact.png "machine exact-persp" $P/mach_spout_exact-persp.png
want fig5 && fig fig5 "Figure 5. Band-limited noise displacement on a square: reference (top), machine (bottom)" 4 \
    "true geometry" $P/ref_square_true.png "displaced vertices" $P/ref_square_displace.png \
    "bump map" $P/ref_square_bump.png "both" $P/ref_square_both.png \
    "machine $(sqpoly true)" $P/mach_square_true.png "machine $(sqpoly displace)" $P/mach_square_displace.png \
    "machine $(sqpoly bump)" $P/mach_square_bump.png "machine $(sqpoly both)" $P/mach_square_both.png
want fig6 && fig fig6 "Figure 6. The test object in its coloured box (facing wall removed), its cube map, the machine's mirror" 3 \
    "reference: the box as geometry" $P/ref_blob_box.png "the cube map" $P/cubemap.png "machine $POLY, envmap" $P/mach_blob_t8_poly.png
want fig79 && for n in $FIG_BLOB; do
    case $n in 8) k=7 ;; 7) k=8 ;; *) k=9 ;; esac
    fig fig$k "Figure $k. The test object, $((2 * n * n)) triangles, environment-mapped: reference (top), machine (bottom)" 3 \
        "linear" $P/ref_blob_t${n}_linear.png "parametric" $P/ref_blob_t${n}_exact.png "true surface (ray cast)" $P/ref_blob_true.png \
        "machine linear" $P/mach_blob_t${n}_linear.png "machine $POLY" $P/mach_blob_t${n}_poly.png \
        "normal difference" $P/blob_t${n}_diff.png
done
want where && fig where "Where the error is: linear's normal error, parabolic curves in cyan" 2 \
    "teapot: linear against parametric" $P/near_teapot_param.png "blob: linear against parametric" $P/near_blob_param.png
run_phase figures

# the data files of the plots, then gnuplot
gp() { gnuplot -e "dir='$1'; out='$2'" "$here/$3" || { echo "paper: gnuplot $3 failed" >&2; exit 1; }; }
if want fig12; then
    gp "$OUT/curve" "$OUT/fig1.png" fig1.gp; gp "$OUT/curve" "$OUT/fig2.png" fig2.gp
    cp "$OUT/fig1.png" "$OUT/fig2.png" "$IMG/" || exit 1
    echo "paper: [  -] plots     Figures 1-2"
fi
if want err; then
    for sc in teapot blob; do
        for m in flat linear exact; do
            f="$OUT/data/err_${sc}_$m.dat"; echo "# triangles mean p99 max (degrees, against the true surface)" >"$f"
            awk -v m=$m '$1 == "errtable" && $7 == m { print $5, $9, $11, $13 }' "$OUT/data/err_$sc.txt" >>"$f"
        done
    done
    gp "$OUT/data" "$OUT/plots/err.png" err.gp
    cp "$OUT/plots/err.png" "$IMG/err.png" || exit 1
    echo "paper: [  -] plots     error against triangle count"
fi

# ---- phase 4: RESULTS.md --------------------------------------------------
. "$here/results.sh" >"$RES.tmp" && mv "$RES.tmp" "$RES" || { rm -f "$RES.tmp"; echo "paper: writing $RES failed" >&2; exit 1; }
echo "paper: wrote $RES and $OUT/ ($NTOTAL jobs, $(( $(date +%s) - t_start )) s)"
