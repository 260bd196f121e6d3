# dfg_cylinder: the DFG benchmark 2D-1 of Schaefer & Turek (1996), steady flow at Re = 20 past a
# cylinder in a channel, on a grid that does not fit the body. `--validate` (CTest): D/h = 8 with
# the collocation ring and with the filled inside, Cd within 5 %, the leak through the ring stopped.
ephyra_add_example(dfg_cylinder main.cpp VALIDATE --validate)
