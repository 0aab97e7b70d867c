# Command-stream files: render --dump-stream, then pnsim machine on the file
# alone gives the render's every pixel, EXR channel and stats line, for
# several scenes and configurations; damaged files and bad options are
# refused (exit 2, one line naming the word, no file left).
. "$(dirname "$0")/lib.sh"

check help 0 "$PNSIM" machine --help
assert help-text grep -q -- '--dump-stream' "$OUT"
check top-help 0 "$PNSIM" --help
assert top-help-machine grep -q '^  machine ' "$OUT"

# replay: the same files as the render
same() { # NAME render-args...
    local name=$1; shift
    rm -f r.* m.* s.pnc
    check "$name-render" 0 "$PNSIM" render "$@" -o r.png --exr r.exr --stats r.txt --dump-stream s.pnc || return
    check "$name-machine" 0 "$PNSIM" machine s.pnc -o m.png --exr m.exr --stats m.txt || return
    # the same pixels and channels (the metadata name each command line)
    assert "$name-png" same_pixels r.png m.png
    assert "$name-exr" same_pixels r.exr m.exr
    # the same stats lines; the stream carries no scene, so the render's
    # resolved scene (the section that redraws it) is the replay's only lack
    assert "$name-stats" [ "$(sed '/^# resolved scene$/,/^# resolved configuration$/{/^# resolved configuration$/!d}' r.txt)" = "$(cat m.txt)" ]
    # the JSON too, but for the line naming the command and the scene object
    assert "$name-json" [ "$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); [d.pop(k,None) for k in ("command","scene")]; print(json.dumps(d,sort_keys=True))' r.txt.json)" = "$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d.pop("command",None); print(json.dumps(d,sort_keys=True))' m.txt.json)" ]
    assert "$name-json-command" grep -q '^  "command": "pnsim machine s.pnc ' m.txt.json
}
same teapot --scene teapot --size 72x56 --set machine.region=32 --tess 2
same blob-env --scene blob --size 48x40 --tess 6 --set machine.region=16 --set shade.env_size=8
same square-poly --scene square --variant both --size 40x40 --normals poly:3 --set renorm.mode=reciprocal \
    --set machine.region=16 --set machine.clock_mhz=33.3333333
same teapot-linear-spout --scene teapot --view spout --size 64x64 --normals linear --set normal.bits=18
# the machine's options change nothing but the time taken
check clocked 0 "$PNSIM" machine s.pnc -o c.png --exr c.exr --stats c.txt --clocked --threads 1
assert clocked-same cmp -s c.exr m.exr
assert clocked-stats cmp -s c.txt m.txt
assert summary grep -q '^render: .* cycles: coverage' "$OUT"
assert stream-file-bytes [ "$(( $(stat -c %s s.pnc) % 8 ))" = 0 ]
assert stream-file-magic [ "$(head -c 8 s.pnc)" = PNSIMCMD ]

# damaged files: the word at fault
words=$(( $(stat -c %s s.pnc) / 8 ))
head -c $((8 * (words / 2))) s.pnc > trunc.pnc
head -c $((8 * words - 3)) s.pnc > part.pnc
cp s.pnc flip.pnc; printf '\x55' | dd of=flip.pnc bs=1 seek=$((8 * 200 + 3)) conv=notrunc 2>/dev/null
cp s.pnc ver.pnc; printf '\x02' | dd of=ver.pnc bs=1 seek=8 conv=notrunc 2>/dev/null
echo 'not a stream' > text.pnc
rm -f r.* m.* c.*
bad truncated "$PNSIM" machine trunc.pnc -o m.png
assert truncated-says grep -q 'truncated' "$ERR"
bad part-word "$PNSIM" machine part.pnc -o m.png
assert part-word-says grep -q "word $((words - 1)): the file ends inside a word" "$ERR"
bad corrupted "$PNSIM" machine flip.pnc -o m.png --exr m.exr --stats m.txt
assert corrupted-says grep -q 'word 192: the block of words 192..255 fails its checksum' "$ERR"
bad version "$PNSIM" machine ver.pnc -o m.png
assert version-says grep -q 'word 1: file version 2; this pnsim reads version 1' "$ERR"
bad not-stream "$PNSIM" machine text.pnc -o m.png
assert not-stream-says grep -q 'word 0: not a pnsim command-stream file' "$ERR"
bad missing "$PNSIM" machine nosuch.pnc -o m.png
bad folder "$PNSIM" machine . -o m.png
bad no-file "$PNSIM" machine -o m.png
bad no-output "$PNSIM" machine s.pnc
bad two-files "$PNSIM" machine s.pnc s.pnc -o m.png
bad png-suffix "$PNSIM" machine s.pnc -o m.tif
bad exr-suffix "$PNSIM" machine s.pnc -o m.png --exr m.tif
bad no-config "$PNSIM" machine s.pnc -o m.png --set normal.bits=18
bad out-folder "$PNSIM" machine s.pnc -o no/such/m.png
bad dump-suffix "$PNSIM" render --scene teapot --size 32x32 -o r.png --dump-stream s.bin
bad dump-folder "$PNSIM" render --scene teapot --size 32x32 -o r.png --dump-stream no/such/s.pnc
