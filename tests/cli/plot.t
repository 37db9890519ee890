# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# --plot: the usage errors, found before gnuplot is looked for (tests/plot_test.py draws the plots).
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 5 --plot cy_a
2> aeroframe: --plot needs an x axis: a swept input (--beta -20:20:0.5) or --plot-x NAME
[2]

$ aeroframe fin --cy-beta -1.5:-1:0.5 --cx0 0.3 --k 0.2 --beta -5:5:1 --plot cy_a
2> aeroframe: --plot: cy_beta and beta are swept; say which is the x axis with --plot-x
[2]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -5:5:1 --plot cy_a --plot-output x.pdf
2> aeroframe: --plot-output: a FILE.svg or FILE.png, not "x.pdf"
[2]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -5:5:1 --plot cy_a --fields beta
2> aeroframe: --plot chooses the fields: leave out --fields
[2]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -5:5:1 --plot-x beta
2> aeroframe: --plot-x and --plot-output go with --plot FIELDS
[2]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -5:5:1 --plot cy_a -f csv
2> aeroframe: --plot draws the records: leave out --format (--plot-output FILE.svg|FILE.png)
[2]
