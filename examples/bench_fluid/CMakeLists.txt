# bench_fluid: assembly, factorisation, back-solve, factor memory and full-step cost of
# the Taylor-Hood fluid for the direct solvers, on grids of about 9 k, 36 k and 140 k
# unknowns. A program that prints figures; `--validate` is a small accuracy smoke run.
ephyra_add_example(bench_fluid main.cpp VALIDATE --validate)
