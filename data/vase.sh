#!/bin/sh
# Writes data/vase.bpt: a vase, y-up, 12 bicubic patches (BPT, docs/geometry.md).
# A surface of revolution: three cubic Bezier profile segments (r, h)
# joined with collinear tangents, times four cubic quarter-circle arcs
# (k = 4/3 tan(pi/8)); u runs around the axis, v up the profile, so
# Su x Sv points out of the vase.  Run: sh data/vase.sh > data/vase.bpt
awk 'BEGIN {
    split("0 0.5 0.8 0.9 0.9 1.02 1.0 0.6 0.6 0.35 0.35 0.5", r, " ")
    split("0 0 0.05 0.3 0.3 0.6 1.0 1.3 1.3 1.4875 1.7 1.95", h, " ")
    k = 4 / 3 * (sqrt(2) - 1)
    c[1] = 1; c[2] = 1; c[3] = k; c[4] = 0; s[1] = 0; s[2] = k; s[3] = 1; s[4] = 1
    print 12
    for (seg = 0; seg < 3; seg++)
        for (q = 0; q < 4; q++) {
            print "3 3"
            for (j = 1; j <= 4; j++)
                for (i = 1; i <= 4; i++) {
                    # quarter arc q: (c, s) turned by q * 90 degrees
                    x = c[i]; z = s[i]
                    for (t = 0; t < q; t++) { w = x; x = -z; z = w }
                    rr = r[seg * 4 + j]
                    px = rr * x; py = h[seg * 4 + j]; pz = -rr * z
                    printf "%.17g %.17g %.17g\n", px == 0 ? 0 : px, py, pz == 0 ? 0 : pz
                }
        }
}'
