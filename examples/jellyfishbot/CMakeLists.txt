# The jellyfishbot of Pramanik et al. (2023) swimming in its reference fluid: the full
# Swimmer (preset), per-cycle kinematics, history CSV, SVG plots, optional VTK frames.
ephyra_add_example(jellyfishbot main.cpp VALIDATE --validate)

if(EPHYRA_BUILD_TESTS)
  # kill and restart, SIGINT, the run record read back: run_control_test.cmake
  add_test(NAME example_jellyfishbot_run_control
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:jellyfishbot> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_control
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_control_test.cmake)
  set_tests_properties(example_jellyfishbot_run_control PROPERTIES LABELS example TIMEOUT 600)
  # every bad input is refused before any work, naming the option (exit 2)
  set(refusals
      "elements_huge|--elements 1e9|--elements = '1e9': must be an integer in \\[2, 20000\\]"
      "fine_size_tiny|--fine-size 1e-7|--fine-size \\(jellyfishbot.fluid_fine_size\\) = 1e-07 m"
      "dt_tiny|--coarse --dt 1e-12|--dt 1e-12 s is 2e\\+12 steps"
      "dt_overflow|--dt 1e-300|--dt 1e-300 s is 2e\\+300 steps"
      "frequency_tiny|--frequency 1e-6|--frequency 1e-06 Hz and --dt 0.0001 s is 1e\\+11 steps"
      "cycles_tiny|--cycles 0.0001|is 0.2 steps \\(cycles / \\(f_m dt\\)\\): the run must have at least one"
      "table2_then_frequency|--table2 16 --frequency 10|--frequency conflicts with --table2 = 16"
      "frequency_then_table2|--frequency 10 --table2 16|--frequency conflicts with --table2 = 16"
      "variant_and_fraction|--glide-fraction 0.3 --variant S3|--glide-fraction conflicts with --variant = S3"
      "given_twice|--dt 1e-4 --dt 2e-4|--dt given twice"
      "vtk_output|--vtk-interval 1 --cycles 100|more than the cap of 20 GB: raise --vtk-interval"
      "dt_zero|--dt 0|--dt \\(jellyfishbot.time_step\\) = 0 s: must be finite and > 0"
      "fast_and_coarse|--coarse --fast|--fast conflicts with --coarse"
      "integrator_unknown|--integrator euler|--integrator = 'euler': must be newmark, trapezoidal or generalized-alpha"
      "rho_infinity_range|--fast --rho-infinity 1.5|--rho-infinity \\(generalized_alpha.rho_infinity\\) = 1.5: must be in \\[0, 1\\]")
  foreach(case IN LISTS refusals)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 arguments)
    list(GET parts 2 expected)
    separate_arguments(arguments)
    add_test(NAME example_jellyfishbot_refuses_${name} COMMAND jellyfishbot ${arguments})
    set_tests_properties(example_jellyfishbot_refuses_${name} PROPERTIES LABELS example WILL_FAIL FALSE
                         PASS_REGULAR_EXPRESSION "${expected}" TIMEOUT 60)
  endforeach()
endif()
