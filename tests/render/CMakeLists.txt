# Tests of render/ (headless: OSMesa needs no display).  One executable, one ctest per case; lsan.supp:
# Mesa's own per-context leak (see the file), ignored without ASan.
mmc_test(render LIBS mmc_render Threads::Threads TIMEOUT 120 LSAN LABELS render
         CASES png masses state camera errors clock video threads size vehicle)
