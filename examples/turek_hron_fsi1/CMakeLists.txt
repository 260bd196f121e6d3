# turek_hron_fsi1: the FSI1 test of Turek & Hron (2006), steady flow at Re = 20 past a rigid
# cylinder with an elastic flag (a clamped beam held to the fluid by its outline). `--validate`
# (CTest): the coarse grid steady, the constraint held, the tip's lift-off and the drag near the
# published values; the steady Newton (coupling::solve_steady_fsi) at the march's end state.
ephyra_add_example(turek_hron_fsi1 main.cpp VALIDATE --validate)
