# One jellyfishbot lappet driven by the jellyfish stroke in vacuum (structural side only):
# eigenfrequencies against the cantilever closed form and the paper's f_n, tip time series.
ephyra_add_example(magnetic_lappet main.cpp VALIDATE --validate)
