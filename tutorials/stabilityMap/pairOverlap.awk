# pairOverlap.awk FILE: the largest particle-particle overlap over the smaller radius in a
# softgrain particles file (its three header lines skipped); 0 when none touch.
NR > 3 { n++; r[n] = $3; x[n] = $5; y[n] = $6; z[n] = $7 }
END {
    m = 0
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) {
        dx = x[i] - x[j]; dy = y[i] - y[j]; dz = z[i] - z[j]; s = r[i] + r[j]
        if (dx > s || -dx > s || dy > s || -dy > s) continue
        o = s - sqrt(dx * dx + dy * dy + dz * dz)
        if (o > 0) { f = o / (r[i] < r[j] ? r[i] : r[j]); if (f > m) m = f }
    }
    printf "%.3g\n", m
}
