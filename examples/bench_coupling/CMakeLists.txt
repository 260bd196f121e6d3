ephyra_add_example(bench_coupling main.cpp VALIDATE --validate)
