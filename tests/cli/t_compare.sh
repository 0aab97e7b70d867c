# pnsim compare, end to end.  The input EXRs are written here by a small
# independent OpenEXR writer (Perl, always present on Debian: uncompressed
# scanline files straight from the OpenEXR file layout), so this also
# checks that pnsim reads EXRs it did not write itself.
. "$(dirname "$0")/lib.sh"

# mkexr FILE: stdin is "W H", then the channel names, then one line of
# floats per pixel (row-major, top row first) in the order of the names.
mkexr() {
    perl -e '
        use strict; use warnings;
        my ($w, $h) = split " ", scalar <STDIN>;
        my @names = split " ", scalar <STDIN>;
        my @px = map { [split " "] } <STDIN>;
        die "pixel count\n" unless @px == $w * $h;
        my @order = sort { $names[$a] cmp $names[$b] } 0 .. $#names;
        my $attr = sub { my ($n, $t, $v) = @_; "$n\0$t\0" . pack("l<", length $v) . $v };
        my $ch = join("", map { "$names[$_]\0" . pack("l<CCCCl<l<", 2, 0, 0, 0, 0, 1, 1) } @order) . "\0";
        my $box = pack("l<4", 0, 0, $w - 1, $h - 1);
        my $hdr = pack("l<l<", 20000630, 2)
            . $attr->("channels", "chlist", $ch) . $attr->("compression", "compression", "\0")
            . $attr->("dataWindow", "box2i", $box) . $attr->("displayWindow", "box2i", $box)
            . $attr->("lineOrder", "lineOrder", "\0") . $attr->("pixelAspectRatio", "float", pack("f<", 1))
            . $attr->("screenWindowCenter", "v2f", pack("f<2", 0, 0))
            . $attr->("screenWindowWidth", "float", pack("f<", 1)) . "\0";
        my ($lines, $off) = ("", length($hdr) + 8 * $h);
        my @table;
        for my $y (0 .. $h - 1) {
            my $data = "";
            for my $c (@order) { $data .= pack("f<", $px[$y * $w + $_][$c]) for 0 .. $w - 1 }
            push @table, $off + length $lines;
            $lines .= pack("l<l<", $y, length $data) . $data;
        }
        open my $f, ">:raw", $ARGV[0] or die "$ARGV[0]: $!\n";
        print $f $hdr, pack("Q<*", @table), $lines;
        close $f or die;
    ' "$1"
}

# Image A: 8x6, all covered, N = (0,0,1), grey 100/255.  B as A but:
# pixel (2,1) N turned 3 degrees about x, pixel (5,4) red 4 steps higher,
# pixel (0,0) uncovered (A = 0).
img() { # img KIND W H [no-a|no-ny]
    local kind=$1 w=$2 h=$3 drop=${4:-}
    awk -v kind="$kind" -v w="$w" -v h="$h" -v drop="$drop" 'BEGIN {
        names = "R G B A N.X N.Y N.Z"
        if (drop == "no-a") names = "R G B N.X N.Y N.Z"
        if (drop == "no-ny") names = "R G B A N.X N.Z"
        print w, h; print names
        g = 100 / 255; d = 3 * atan2(0, -1) / 180
        for (y = 0; y < h; y++) for (x = 0; x < w; x++) {
            r = g; a = 1; ny = 0; nz = 1
            if (kind == "b" && x == 2 && y == 1) { ny = sin(d); nz = cos(d) }
            if (kind == "b" && x == 5 && y == 4) r = 104 / 255
            if (kind == "b" && x == 0 && y == 0) a = 0
            if (drop == "no-a") printf "%.9g %.9g %.9g 0 %.9g %.9g\n", r, g, g, ny, nz
            else if (drop == "no-ny") printf "%.9g %.9g %.9g %d 0 %.9g\n", r, g, g, a, nz
            else printf "%.9g %.9g %.9g %d 0 %.9g %.9g\n", r, g, g, a, ny, nz
        }
    }' | mkexr "$5"
}
img a 8 6 "" a.exr
img b 8 6 "" b.exr
img a 8 5 "" c.exr
img a 8 6 no-ny m.exr
img b 8 6 no-a n.exr
assert inputs [ -s a.exr -a -s b.exr -a -s c.exr -a -s m.exr -a -s n.exr ]

val() { awk -v n="$1" '$1 == n { print $2 }' "$OUT"; }
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; exit !(a != "" && (d < 0 ? -d : d) <= t) }'; }

check plain 0 "$PNSIM" compare a.exr b.exr
assert compared [ "$(val pixels.compared)" = 47 ]
assert covered_a [ "$(val pixels.covered_a)" = 48 ]
assert mismatch [ "$(val coverage.mismatch)" = 1 -a "$(val coverage.only_a)" = 1 ]
assert angle_max near "$(val angle.max)" 3 1e-4
assert angle_where [ "$(val angle.max_x)" = 2 -a "$(val angle.max_y)" = 1 ]
assert angle_mean near "$(val angle.mean)" "$(awk 'BEGIN { print 3 / 47 }')" 1e-5
assert angle_rms near "$(val angle.rms)" "$(awk 'BEGIN { print sqrt(9 / 47) }')" 1e-5
assert angle_p99 near "$(val angle.p99)" 3 1e-4 # nearest rank: ceil(0.99 * 47) = 47th of 47
assert angle_over [ "$(val angle.over_1)" = 1 -a "$(val angle.over_0.01)" = 1 ]
assert color_max [ "$(val color.max)" = 4 -a "$(val color.over_1)" = 1 ]
assert color_mean near "$(val color.mean)" "$(awk 'BEGIN { print 4 / 47 }')" 1e-5
assert psnr near "$(val color.psnr_db)" "$(awk 'BEGIN { print 10 * log(255 * 255 * 3 * 47 / 16) / log(10) }')" 1e-3
assert stderr_quiet [ ! -s "$ERR" ]
assert format awk 'NF < 4 || $3 != "#" { bad = 1 } END { exit bad || NR < 20 }' "$OUT"
cp "$OUT" first.txt
check again 0 "$PNSIM" compare a.exr b.exr
assert deterministic cmp -s first.txt "$OUT"
rm -f first.txt

check self 0 "$PNSIM" compare a.exr a.exr
assert self_zero [ "$(val angle.max)" = 0 -a "$(val color.max)" = 0 -a "$(val color.psnr_db)" = inf ]

# thresholds: exit 1 names the limit; equal to the limit passes
check lim_angle 1 "$PNSIM" compare a.exr b.exr --max-angle 2.5
assert lim_angle_msg grep -q -- '--max-angle 2.5' "$ERR"
check lim_pass 0 "$PNSIM" compare a.exr b.exr --max-angle 3.1 --max-color 4 --max-mismatch 1
check lim_color 1 "$PNSIM" compare a.exr b.exr --max-color 3
assert lim_color_msg grep -q -- '--max-color 3' "$ERR"
check lim_mismatch 1 "$PNSIM" compare a.exr b.exr --max-mismatch=0
assert lim_mismatch_msg grep -q -- '--max-mismatch 0' "$ERR"

# no A channel: coverage where N is nonzero (all of n.exr)
check no_alpha 0 "$PNSIM" compare a.exr n.exr
assert no_alpha_cov [ "$(val coverage.mismatch)" = 0 -a "$(val pixels.compared)" = 48 ]

# the difference image: the 8x6 heat map with its legend below (wider, as
# the legend needs room)
check diff 0 "$PNSIM" compare a.exr b.exr --diff d.png
png_dims() { od -An -tu1 -j16 -N8 "$1" | awk '{ print $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8 }'; }
assert diff_png [ "$(od -An -c -j1 -N3 d.png | tr -d ' ')" = PNG ]
read -r dw dh <<<"$(png_dims d.png)"
assert diff_legend [ "$dw" -gt 8 -a "$dh" -gt 30 ]
check diff_scales 0 "$PNSIM" compare a.exr b.exr --diff d2.png --diff-scale log:0.01:100
assert diff_scale_changes not cmp -s d.png d2.png
check diff_linear 0 "$PNSIM" compare a.exr b.exr --diff d3.png --diff-scale 5
rm -f d.png d2.png d3.png
check diff_on_fail 1 "$PNSIM" compare a.exr b.exr --diff d.png --max-angle 1
assert diff_on_fail_written [ -s d.png ]
rm -f d.png

check help 0 "$PNSIM" compare --help
assert help_text grep -q 'usage: pnsim compare' "$OUT"

# bad input: exit 2, one line, no file left
bad size "$PNSIM" compare a.exr c.exr --diff d.png
assert size_msg grep -q 'a.exr is 8x6 but c.exr is 8x5' "$ERR"
bad channel "$PNSIM" compare a.exr m.exr --diff d.png
assert channel_msg grep -q 'm.exr has no channel N.Y' "$ERR"
bad missing "$PNSIM" compare nosuch.exr a.exr --diff d.png
assert missing_msg grep -q 'cannot read nosuch.exr' "$ERR"
echo "not an image" > junk.exr
bad junk "$PNSIM" compare a.exr junk.exr --diff d.png
assert junk_msg grep -q 'cannot read junk.exr' "$ERR"
rm -f junk.exr
bad one_arg "$PNSIM" compare a.exr
bad three_args "$PNSIM" compare a.exr b.exr c.exr
bad angle_neg "$PNSIM" compare a.exr b.exr --max-angle -1
bad angle_text "$PNSIM" compare a.exr b.exr --max-angle x
bad color_frac "$PNSIM" compare a.exr b.exr --max-color 1.5
bad scale_zero "$PNSIM" compare a.exr b.exr --diff d.png --diff-scale 0
bad scale_log "$PNSIM" compare a.exr b.exr --diff d.png --diff-scale log:1:0.5
bad unknown "$PNSIM" compare a.exr b.exr --bogus
bad diff_dir "$PNSIM" compare a.exr b.exr --diff nosuch/d.png
assert diff_dir_msg grep -q 'cannot write nosuch/d.png' "$ERR"

# with the reference renderer, once it exists: a render against itself is
# exact, linear against parametric normals is not
if "$PNSIM" ref --help >/dev/null 2>&1; then
    check ref_lin 0 "$PNSIM" ref --scene teapot --size 64x64 --normals linear -o l.png --exr l.exr
    check ref_par 0 "$PNSIM" ref --scene teapot --size 64x64 --normals exact -o p.png --exr p.exr
    check ref_self 0 "$PNSIM" compare p.exr p.exr --max-angle 0 --max-color 0 --max-mismatch 0
    check ref_lin_par 0 "$PNSIM" compare l.exr p.exr --max-mismatch 0
    assert ref_lin_par_differs awk '$1 == "angle.mean" { exit !($2 > 0) }' "$OUT"
    # --exact: the pixels, whatever the metadata (the command line differs)
    check ref_par2 0 "$PNSIM" ref --scene teapot --size 64x64 --threads 1 -o p2.png --exr p2.exr
    check exact_exr 0 "$PNSIM" compare --exact p.exr p2.exr
    check exact_png 0 "$PNSIM" compare --exact p.png p2.png
    check exact_differs 1 "$PNSIM" compare --exact l.exr p.exr
    assert exact_names_pixel grep -q '^compare: pixel (.*) channel .* differs' "$OUT"
    check exact_png_differs 1 "$PNSIM" compare --exact l.png p.png
    check exact_shape 1 "$PNSIM" compare --exact p.png p.exr
    bad exact_with_limits "$PNSIM" compare --exact p.exr p2.exr --max-angle 1
    rm -f l.png l.exr p.png p.exr p2.png p2.exr
else
    echo "skip ref: pnsim ref is not built yet"
fi
rm -f a.exr b.exr c.exr m.exr n.exr
