# turek_hron_fsi2: the FSI2 test of Turek & Hron (2006), Re = 100 past a rigid cylinder with a
# heavy elastic flag that flutters by itself into a periodic swing of large amplitude. `--validate`
# (CTest): the coarse grid, the flutter's onset from rest, its frequency and kinematics.
ephyra_add_example(turek_hron_fsi2 main.cpp VALIDATE --validate)
