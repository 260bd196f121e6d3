# bench_swimmer: cost of the reference jellyfishbot run (set-up, per-step breakdown, projected
# 10-cycle time) against a naive monolithic refactorisation per step. Prints figures; `--validate`
# is a coarse smoke run checking solve counts, constraint residual and naive == Schur.
ephyra_add_example(bench_swimmer main.cpp VALIDATE --validate)
