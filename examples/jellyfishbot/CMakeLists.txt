# The jellyfishbot of Pramanik et al. (2023) swimming in its reference fluid: the full
# Swimmer (preset), per-cycle kinematics, history CSV, SVG plots, optional VTK frames.
ephyra_add_example(jellyfishbot main.cpp VALIDATE --validate)
