#!/bin/bash
# Regenerates the seed corpus, tests/fuzz/corpus/T/seed-*: valid files
# (pnsim's own outputs, shipped files) and near misses (one thing wrong).
# Regression files (regress-*: inputs fuzzing found) are never touched.
#   bash tests/fuzz/seeds.sh PNSIM MKSTREAM      (make fuzz-seeds)
set -eu
pnsim=$(realpath "$1") mkstream=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
c=$here/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for t in bpt ini set vec verify pins cmd pnc; do mkdir -p "$c/$t"; rm -f "$c/$t"/seed-*; done

# ---- bpt: BPT patch files
b=$c/bpt
P4='0 0 0\n1 0 0\n0 1 0\n1 1 1\n'
printf "1\n1 1\n$P4" > $b/seed-bilinear.bpt
head -n 35 "$top/data/teapot.bpt" | sed '1s/.*/2/' > $b/seed-teapot2.bpt
printf "2\n1 1\n$P4\n\n1 1\r\n$P4" > $b/seed-blank-crlf.bpt
printf '1\n7 1\n' > $b/seed-deg7.bpt; for i in $(seq 16); do echo "$i 0.5e1 -$i" >> $b/seed-deg7.bpt; done
printf "1\n2 1\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 1e300\n2 1 -1e300\n" > $b/seed-huge.bpt
printf "1\n1 1\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n" > $b/seed-degenerate.bpt
printf "0\n" > $b/seed-count0.bpt
printf "1000001\n" > $b/seed-count-big.bpt
printf "3\n1 1\n$P4" > $b/seed-short.bpt
printf "1\n8 1\n" > $b/seed-deg8.bpt
printf "1\n1 1\n0 0 0\n1 0 nan\n0 1 0\n1 1 1\n" > $b/seed-nan.bpt
printf "1\n1 1\n0 0 0\n1 0 1e400\n0 1 0\n1 1 1\n" > $b/seed-overflow.bpt
printf "1\n1 1\n0 0 0\n1 0 0x1p3\n0 1 0\n1 1 1 4\n" > $b/seed-extra.bpt
printf "1\n1 1\n$P4 junk\n" > $b/seed-trailing.bpt
printf "1\n3\f3\n" > $b/seed-formfeed.bpt
printf '\x1b[31m1\n' > $b/seed-ansi.bpt
: > $b/seed-empty.bpt

# ---- ini: machine configuration files
i=$c/ini
"$pnsim" config --defaults > $i/seed-defaults.ini
cp "$top/docs/machine.ini" $i/seed-machine.ini
printf '[machine]\nregion = 32\n[normal]\nbits = 18 ; comment\nwidth=64\nqmode = RND_CONV\n[renorm]\nmode = reciprocal\nsqrt_radix = 4\n' > $i/seed-mixed.ini
printf '[machine]\nregion = 32\nbogus = 1\n' > $i/seed-unknown-key.ini
printf '[nosuch]\n' > $i/seed-unknown-section.ini
printf 'region = 32\n' > $i/seed-outside.ini
printf '[machine\n' > $i/seed-bad-header.ini
printf '[machine]\nregion =\n' > $i/seed-no-value.ini
printf '[machine]\nregion = 1024\n' > $i/seed-range.ini
printf '[normal]\nbits = 32\nwidth = 16\n' > $i/seed-constraint.ini
printf '[shade]\nfrac = 30\n' > $i/seed-memory.ini
printf '[renorm]\nsqrt_radix = 3\n' > $i/seed-radix.ini
printf '[machine]\nclock_mhz = 1e999\n' > $i/seed-double.ini
{ printf '[machine]\nregion = '; head -c 1100 /dev/zero | tr '\0' 1; echo; } > $i/seed-long.ini

# ---- set: one --set argument per line
s=$c/set
printf 'normal.bits=18\nnormal.width=64\n' > $s/seed-bits.set
printf 'machine.region=32\nrenorm.mode=reciprocal\nrenorm.div_radix=4\n' > $s/seed-mode.set
printf 'shade.frac=16\n' > $s/seed-memory.set
printf 'normal.qmode=RND_CONV\nnormal.omode=WRAP\nmachine.clock_mhz=100.5\n' > $s/seed-enum.set
printf 'machine.bogus=1\n' > $s/seed-unknown.set
printf 'normal.bits\n' > $s/seed-no-eq.set
printf 'normal.bits=0x10\n' > $s/seed-hex.set
printf 'normal.max_degree=12\nnormal.width=128\n' > $s/seed-max.set

# ---- vec and verify: vector files, every unit and format
for u in "sqrt --width 8" "div --width 6 --frac 3" "mul --width 8 --signed" "fx" "pee --part cell --deg 2 --width 16 --r 8" \
         "pee --part array --deg 1 --width 12 --r 4" "renorm --nb 8 --frac 4" "light --frac 8 --env-size 2" "envmap --frac 8 --env-size 2"; do
    n=$(echo "$u" | tr -s ' -' _ | tr -d '\n')
    for f in v2 v1 readmemh; do
        ext=vec; [ $f = readmemh ] && ext=hex
        "$pnsim" vectors gen --unit $u --set random --count 3 --seed 7 --format $f -o "$tmp/$n.$f.$ext" >/dev/null
        cp "$tmp/$n.$f.$ext" "$c/vec/seed-$n.$f.$ext"
        cp "$tmp/$n.$f.$ext" "$c/verify/seed-$n.$f.$ext"
    done
done
"$pnsim" vectors gen --unit sqrt --width 4 --set exhaustive -o "$tmp/e.vec" >/dev/null
cp "$tmp/e.vec" "$c/vec/seed-sqrt4-exhaustive.vec"; cp "$tmp/e.vec" "$c/verify/seed-sqrt4-exhaustive.vec"
v=$tmp/sqrt_8.v2.vec
[ -f "$v" ] || v=$(ls "$tmp"/sqrt*.v2.vec | head -1)
for t in vec verify; do
    d=$c/$t
    head -c -1 "$v" > $d/seed-no-newline.vec
    sed '$d' "$v" > $d/seed-count-short.vec
    sed 's/$/\r/' "$v" > $d/seed-crlf.vec
    sed 's/^\/\/ count: .*/\/\/ count: x/' "$v" > $d/seed-bad-count.vec
    sed 's/^\/\/ unit: .*/\/\/ unit: cbrt/' "$v" > $d/seed-bad-unit.vec
    sed 's/width=8/width=200/' "$v" > $d/seed-bad-width.vec
    sed '$s/^./g/' "$v" > $d/seed-bad-digit.vec
    sed '$s/ .*//' "$v" > $d/seed-few-fields.vec
    sed '$s/$/ 0/' "$v" > $d/seed-many-fields.vec
    sed '1s/2/1/' "$v" > $d/seed-version-mix.vec
    sed '$s/^../ff/' "$v" > $d/seed-mismatch.vec
    grep -v '^// inputs' "$v" > $d/seed-no-inputs.vec
    printf '// pnsim-vectors 2\n' > $d/seed-header-only.vec
    printf 'not a vector file\n' > $d/seed-junk.vec
done

# ---- pins: hil pin maps
p=$c/pins
cp "$top/docs/hil-pins.ini" $p/seed-example.ini
printf '[pins]\nclk = 130\nrst = 131\nstart = 132\ndone = 133\ndin = 0-63\ndout = 64-127\n' > $p/seed-wide.ini
printf '[pins]\nclk=0\nrst=1\nstart=2\ndone=3\ndin=8-15\ndout=16-25\n[flags]\ndz=26\n[line]\nactive_low = rst done dz din\n[mode]\nreset = each\n' > $p/seed-low.ini
printf '[pins]\nclk=0\nrst=1\nstart=2\nload=3\ndin=4\ndout=5\ndone=6\n[mode]\ndin=serial\ndout=serial\n' > $p/seed-serial.ini
printf '[pins]\nclk = 0\n[wires]\n' > $p/seed-junk.ini
printf '[pins]\nclk = 0\nrst = 0\n' > $p/seed-twice.ini
printf '[pins]\nclk=0\nrst=1\nstart=2\nload=3\ndin=4, 9-7\ndout=65536\ndone=6\n' > $p/seed-ranges.ini

# ---- cmd: command streams (little-endian 64-bit words) on fuzz_cmd's machine
m=$c/cmd
"$mkstream" square linear 1 16x12 $m/seed-square-linear.pnc
"$mkstream" square poly:2 1 12x12 $m/seed-square-poly2.pnc
"$mkstream" blob poly:1 2 16x16 $m/seed-blob.pnc
"$mkstream" bpt:$b/seed-bilinear.bpt exact 1 8x8 $m/seed-bilinear-exact.pnc
head -c 64 $m/seed-square-linear.pnc > $m/seed-truncated.pnc
# ---- pnc: command-stream files (render --dump-stream) and near misses
n=$c/pnc
"$pnsim" render --scene square --tess 1 --size 8x8 --normals linear --set machine.region=8 --set shade.env_size=4 \
    --dump-stream $n/seed-square8.pnc -o "$tmp/sq.png" > /dev/null
"$pnsim" render --scene square --variant bump --tess 1 --size 8x8 --normals poly:2 --set machine.region=8 \
    --set shade.env_size=4 --dump-stream $n/seed-square-poly2.pnc -o "$tmp/sq.png" > /dev/null
"$pnsim" render --scene teapot --tess 1 --size 8x8 --set machine.region=8 --set shade.env_size=4 \
    --dump-stream $n/seed-teapot-exact.pnc -o "$tmp/sq.png" > /dev/null
head -c 2000 $n/seed-square8.pnc > $n/seed-truncated.pnc
head -c 8 $n/seed-square8.pnc > $n/seed-header.pnc
: > $n/seed-empty.pnc
python3 -c "import sys; b=bytearray(open(sys.argv[1],'rb').read()); b[1500]^=0x10; open(sys.argv[2],'wb').write(b)" \
    $n/seed-square8.pnc $n/seed-flip.pnc
for f in "$c"/*/; do echo "$(basename "$f"): $(ls "$f" | wc -l) files"; done
